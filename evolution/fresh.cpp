#include "evolution/fresh.hpp"

#include "io/json_fields.hpp"
#include "io/random.hpp"
#include "mazes/maze_cache.hpp"
#include "mazes/maze_list.hpp"
#include "mazes/maze_set.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <tbb/parallel_for.h>

#include <algorithm>
#include <exception>

namespace evonav::evolution {

using io::InputError;

namespace {

constexpr std::uint64_t kMaxSeed = ~std::uint64_t{0};

FreshSource source_from(const io::JsonFields& f) {
  f.only({"family", "params", "seeds", "exclude", "comment"});
  FreshSource s;
  auto spec = mazes::read_family_spec(f);
  if (spec.family.empty()) f.fail("family", "a fresh source needs a generator family");
  s.family = std::move(spec.family);
  s.params = std::move(spec.params);
  const auto& seeds = f.require("seeds");
  const auto whole = [](const nlohmann::json& v) {
    return v.is_number_unsigned() || (v.is_number_integer() && v.get<long long>() >= 0);
  };
  if (!seeds.is_array() || seeds.size() != 2 || !whole(seeds[0]) || !whole(seeds[1]) ||
      seeds[0].get<std::uint64_t>() > seeds[1].get<std::uint64_t>()) {
    f.fail("seeds", "expected [LO, HI], whole numbers with 0 <= LO <= HI");
  }
  s.lo = seeds[0].get<std::uint64_t>();
  s.hi = seeds[1].get<std::uint64_t>();
  if (s.lo == 0 && s.hi == kMaxSeed) f.fail("seeds", "the range may not hold every seed");
  if (f.has("exclude")) {
    const auto& ex = f.require("exclude");
    if (!ex.is_array()) f.fail("exclude", "expected an array of \"SETFILE:SPLIT\"");
    for (const auto& e : ex) {
      if (!e.is_string()) f.fail("exclude", "expected an array of \"SETFILE:SPLIT\"");
      mazes::parse_set_spec(e.get<std::string>(), f.field("exclude"));
      s.exclude.push_back(e.get<std::string>());
    }
  }
  return s;
}

// Whether a generated maze of `m`'s provenance comes out of source `s`.
bool gives(const FreshSource& s, const std::string& family, std::uint64_t seed, const mazes::MazeParams& params) {
  if (family != s.family || seed < s.lo || seed > s.hi) return false;
  for (const auto& [name, value] : params) {
    const auto it = s.params.find(name);
    if (it == s.params.end() || it->second != value) return false;
  }
  return true;
}

}  // namespace

std::vector<FreshSource> fresh_sources_from(const io::JsonFields& f, const std::string& key) {
  const auto& v = f.require(key);
  std::vector<FreshSource> out;
  if (v.is_object()) {
    out.push_back(source_from(f.object(key)));
  } else if (v.is_array() && !v.empty()) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_object()) f.fail(key, fmt::format("item {} is not a source object", i));
      out.push_back(source_from(io::JsonFields(v[i], f.file(), fmt::format("{}[{}]", key, i))));
    }
  } else {
    f.fail(key, "expected {\"family\", \"params\", \"seeds\": [LO, HI], \"exclude\"} or a non-empty array of them");
  }
  return out;
}

nlohmann::json to_json(const std::vector<FreshSource>& sources) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& s : sources) {
    nlohmann::json o = {{"family", s.family}, {"params", s.params}, {"seeds", {s.lo, s.hi}}};
    if (!s.exclude.empty()) o["exclude"] = s.exclude;
    j.push_back(o);
  }
  return j;
}

std::set<std::string> fresh_exclusions(const std::vector<FreshSource>& sources,
                                       const std::vector<mazes::Maze>& validation, double radius,
                                       const std::string& where) {
  std::set<std::string> out;
  // A maze of `of` (its walls' hash, and its family, seed and params when generated) is kept out of training.
  const auto refuse_overlap = [&](const std::string& hash, const std::string& label, const std::string& family,
                                  std::uint64_t seed, const mazes::MazeParams& params, const std::string& of) {
    out.insert(hash);
    for (std::size_t i = 0; i < sources.size(); ++i) {
      if (!family.empty() && gives(sources[i], family, seed, params)) {
        throw InputError(
            fmt::format("{}[{}]: seeds {}..{} of {} give {}'s maze '{}' (seed {}); a fresh range must "
                        "leave out every maze it is kept apart from",
                        where, i, sources[i].lo, sources[i].hi, sources[i].family, of, label, seed));
      }
    }
  };
  for (const auto& m : validation) {
    if (m.generator) {
      const mazes::MazeParams params(m.generator->params.begin(), m.generator->params.end());
      refuse_overlap(mazes::geometry_hash(m), m.name, m.generator->family, m.generator->seed, params,
                     "validation_mazes");
    } else {
      refuse_overlap(mazes::geometry_hash(m), m.name, "", 0, {}, "validation_mazes");
    }
  }
  std::set<std::string> seen;  // a split excluded by several sources is read once
  for (const auto& s : sources) {
    for (const auto& spec : s.exclude) {
      if (!seen.insert(spec).second) continue;
      for (const auto& [entry, hash] : mazes::load_split_hashes(spec, radius, where + ": exclude"))
        refuse_overlap(hash, entry.label(), entry.family, entry.seed, entry.params, spec);
    }
  }
  return out;
}

std::vector<mazes::Maze> fresh_sample(const std::vector<FreshSource>& sources, int k, std::uint64_t seed, int epoch,
                                      const std::set<std::string>& excluded, double radius,
                                      const std::function<bool(const mazes::Maze&)>& keep, mazes::Measured measured) {
  // The ranges' total, saturating: a draw below it picks a source and a seed in it.
  std::uint64_t total = 0;
  for (const auto& s : sources) total = std::min(kMaxSeed, total + std::min(kMaxSeed - total, s.hi - s.lo + 1));
  if (total < static_cast<std::uint64_t>(k)) {
    throw InputError(fmt::format(
        "fresh_mazes: its seed ranges hold {} maze{}, fewer than the {} an evaluation takes (mazes_per_evaluation); "
        "widen the seeds or take fewer mazes",
        total, total == 1 ? "" : "s", k));
  }
  // The candidates are the stream's draws in order, each (source, seed) once; the sample is the first k of them that
  // are not excluded and that `keep` takes. They are made in parallel, a batch at a time, and taken in draw order, so
  // the sample is the one a draw-by-draw loop gives: a candidate after the k-th taken is made and dropped.
  io::Rng rng = io::stream(seed, "fresh", static_cast<std::uint64_t>(epoch));
  std::set<std::pair<std::size_t, std::uint64_t>> taken;
  std::vector<mazes::Maze> out;
  constexpr int kMaxDraws = 100000;
  int draw = 0;
  while (static_cast<int>(out.size()) < k) {
    std::vector<std::pair<std::size_t, std::uint64_t>> batch;
    const std::size_t want = static_cast<std::size_t>(k) - out.size();
    for (; batch.size() < want && draw < kMaxDraws; ++draw) {
      std::uint64_t i = rng.below(total);
      std::size_t src = 0;
      while (i > sources[src].hi - sources[src].lo) {
        i -= sources[src].hi - sources[src].lo + 1;
        ++src;
      }
      if (taken.insert({src, sources[src].lo + i}).second) batch.emplace_back(src, sources[src].lo + i);
    }
    if (batch.empty()) {
      throw InputError(
          fmt::format("fresh_mazes: no {} distinct mazes outside the excluded ones in {} draws", k, kMaxDraws));
    }
    std::vector<mazes::Maze> made(batch.size());
    std::vector<std::string> hashes(batch.size());
    std::vector<std::exception_ptr> errors(batch.size());
    tbb::parallel_for(std::size_t{0}, batch.size(), [&](std::size_t j) {
      try {
        const auto& src = sources[batch[j].first];
        made[j] = mazes::cached_maze(src.family, batch[j].second, src.params, radius, measured).maze;
        if (!excluded.empty()) hashes[j] = mazes::geometry_hash(made[j]);
      } catch (...) {
        errors[j] = std::current_exception();  // raised only if the candidate is reached, as a serial loop would
      }
    });
    for (std::size_t j = 0; j < batch.size() && static_cast<int>(out.size()) < k; ++j) {
      if (errors[j]) std::rethrow_exception(errors[j]);
      if ((!excluded.empty() && excluded.count(hashes[j])) || (keep && !keep(made[j]))) continue;
      out.push_back(std::move(made[j]));
    }
  }
  return out;
}

}  // namespace evonav::evolution
