#include "mazes/maze_set.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/sha256.hpp"
#include "mazes/maze_cache.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

namespace evonav::mazes {

namespace fs = std::filesystem;
using io::InputError;
using io::JsonFields;

namespace {

constexpr std::uint64_t kMaxSplit = 1'000'000;  // mazes in one range

MazeParams read_params(const JsonFields& f) {
  MazeParams p;
  if (!f.has("params")) return p;
  const auto& v = f.require("params");
  if (!v.is_object()) f.fail("params", fmt::format("expected an object, got {}", io::type_name(v)));
  for (const auto& [k, x] : v.items()) p[k] = io::finite_number(x, f.field("params") + "." + k);
  return p;
}

}  // namespace

FamilySpec read_family_spec(const JsonFields& f) {
  FamilySpec spec;
  if (f.has("family")) {
    spec.family = f.string("family");
    try {
      spec.params = resolve_params(maze_family(spec.family), read_params(f));
    } catch (const InputError& e) {
      f.fail(f.has("params") ? "params" : "family", e.what());
    }
  } else if (f.has("params")) {
    f.fail("params", "params need a family");
  }
  return spec;
}

namespace {

// The splits of one part: seed ranges of `family` (resolved params) or lists of files.
MazeSet::Part read_part(const JsonFields& f, const std::string& dir) {
  MazeSet::Part part;
  auto spec = read_family_spec(f);
  part.family = std::move(spec.family);
  part.params = std::move(spec.params);
  const auto& splits = f.require("splits");
  if (!splits.is_object() || splits.empty()) f.fail("splits", "expected an object of split names");
  const JsonFields sf = f.object("splits");
  for (const auto& [name, v] : splits.items()) {
    std::vector<SetEntry> entries;
    const auto where = sf.field(name);
    if (v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number()) {
      if (part.family.empty()) throw InputError(fmt::format("{}: a seed range needs a family", where));
      const auto& lo = v[0];
      const auto& hi = v[1];
      if (!lo.is_number_unsigned() || !hi.is_number_unsigned() || hi.get<std::uint64_t>() < lo.get<std::uint64_t>() ||
          hi.get<std::uint64_t>() - lo.get<std::uint64_t>() >= kMaxSplit) {
        throw InputError(
            fmt::format("{}: {}: expected [FIRST, LAST], whole seeds with FIRST <= LAST and at most {} "
                        "mazes",
                        where, v.dump(), kMaxSplit));
      }
      for (auto s = lo.get<std::uint64_t>();; ++s) {
        entries.push_back({part.family, part.params, s, ""});
        if (s == hi.get<std::uint64_t>()) break;
      }
    } else if (v.is_array() && !v.empty() &&
               std::all_of(v.begin(), v.end(), [](const auto& x) { return x.is_string(); })) {
      for (const auto& x : v) {
        const auto path = fs::path(x.get<std::string>()).is_absolute() ? fs::path(x.get<std::string>())
                                                                       : fs::path(dir) / x.get<std::string>();
        if (!fs::is_regular_file(path))
          throw InputError(fmt::format("{}: {}: no such maze file", where, path.string()));
        entries.push_back({"", {}, 0, path.lexically_normal().string()});
      }
    } else {
      throw InputError(
          fmt::format("{}: expected a seed range [FIRST, LAST] or a list of maze files, got {}", where, v.dump()));
    }
    part.splits.emplace_back(name, std::move(entries));
  }
  return part;
}

std::string rounded(double v) { return fmt::format("{}", std::llround(v * 1e4)); }  // 0.01 mm

}  // namespace

std::string SetEntry::label() const { return family.empty() ? file : fmt::format("{}-{}", family, seed); }

std::vector<SetEntry> MazeSet::entries(const std::string& name) const {
  if (std::find(split_names.begin(), split_names.end(), name) == split_names.end()) {
    std::string known;
    for (const auto& s : split_names) known += (known.empty() ? "" : ", ") + s;
    throw InputError(fmt::format("{}: split '{}' is unknown (allowed: {})", file, name, known));
  }
  std::vector<SetEntry> out;
  for (const auto& p : parts) {
    for (const auto& [n, e] : p.splits) {
      if (n == name) out.insert(out.end(), e.begin(), e.end());
    }
  }
  return out;
}

MazeSet load_maze_set(const std::string& path) {
  const auto root = io::read_json_file(path);
  const JsonFields f(root, path);
  f.only({"name", "comment", "family", "params", "splits", "parts"});
  MazeSet set;
  set.file = path;
  set.name = f.string("name");
  const auto dir = fs::path(path).parent_path().string();
  if (f.has("parts")) {
    if (f.has("family") || f.has("splits") || f.has("params"))
      f.fail("parts", "give parts, or family and splits, not both");
    const auto& parts = f.require("parts");
    if (!parts.is_array() || parts.empty()) f.fail("parts", "expected a non-empty array");
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const JsonFields pf(parts[i], path, fmt::format("parts[{}]", i));
      pf.only({"family", "params", "splits", "comment"});
      set.parts.push_back(read_part(pf, dir));
    }
  } else {
    set.parts.push_back(read_part(f, dir));
  }
  // A label names one maze (genomes cite mazes as SETFILE:SPLIT#LABEL): two parts may not give the same one.
  std::map<std::string, std::size_t> owner;
  for (std::size_t i = 0; i < set.parts.size(); ++i) {
    for (const auto& [n, entries] : set.parts[i].splits) {
      for (const auto& e : entries) {
        const auto [pos, fresh] = owner.emplace(e.label(), i);
        if (!fresh && pos->second != i)
          throw InputError(
              fmt::format("{}: parts[{}] and parts[{}] both give a maze labelled '{}'; a label names one "
                          "maze: give the parts of one family disjoint seed ranges",
                          path, pos->second, i, e.label()));
      }
    }
  }
  for (const auto& p : set.parts) {
    for (const auto& [n, e] : p.splits) {
      if (std::find(set.split_names.begin(), set.split_names.end(), n) == set.split_names.end())
        set.split_names.push_back(n);
    }
  }
  // train, validation and test first, then any other names alphabetically
  const auto rank = [](const std::string& n) { return n == "train" ? 0 : n == "validation" ? 1 : n == "test" ? 2 : 3; };
  std::stable_sort(set.split_names.begin(), set.split_names.end(),
                   [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
  return set;
}

Maze make_entry(const SetEntry& e, double radius, Measured measured) {
  if (e.family.empty()) return load_maze(e.file, radius);
  return cached_maze(e.family, e.seed, e.params, radius, measured).maze;
}

std::string geometry_hash(const Maze& m) {
  std::vector<std::string> walls;
  for (const auto& s : m.segments) {
    auto a = std::make_pair(rounded(s.a.x), rounded(s.a.y)), b = std::make_pair(rounded(s.b.x), rounded(s.b.y));
    if (b < a) std::swap(a, b);
    walls.push_back(fmt::format("s {} {} {} {}", a.first, a.second, b.first, b.second));
  }
  for (const auto& b : m.boxes)
    walls.push_back(fmt::format("b {} {} {} {}", rounded(b.lo.x), rounded(b.lo.y), rounded(b.hi.x), rounded(b.hi.y)));
  for (const auto& c : m.circles)
    walls.push_back(fmt::format("c {} {} {}", rounded(c.centre.x), rounded(c.centre.y), rounded(c.radius)));
  std::sort(walls.begin(), walls.end());
  std::string text = fmt::format("arena {} {}\n", rounded(m.width), rounded(m.height));
  for (const auto& w : walls) text += w + "\n";
  return io::sha256_hex(text);
}

std::string cache_dir() {
  if (const char* d = std::getenv("EVONAV_CACHE_DIR"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return (fs::path(d) / "evonav").string();
  if (const char* d = std::getenv("HOME"); d && *d) return (fs::path(d) / ".cache" / "evonav").string();
  return "";
}

namespace {

struct HashedEntry {
  std::string split, label, hash, key;
  SetEntry entry;
};

// Every entry of every split with its geometry hash, from the cache where it is there (and stored there after).
std::vector<HashedEntry> hashed_entries(const MazeSet& set, const ForEach& for_each, double radius) {
  // Generated mazes are cached by what makes them: family, its version, params, the robot radius and the seed.
  const auto key_of = [radius](const SetEntry& e) {
    std::string k = fmt::format("{} {} r={}", e.family, maze_family(e.family).version, radius);
    for (const auto& [n, v] : e.params) k += fmt::format(" {}={}", n, v);
    return io::sha256_hex(k);
  };
  const auto cache_file = cache_dir().empty() ? std::string() : (fs::path(cache_dir()) / "maze-hashes.json").string();
  nlohmann::json cache = nlohmann::json::object();
  if (!cache_file.empty() && fs::exists(cache_file)) {
    try {
      cache = io::read_json_file(cache_file);
      if (!cache.is_object()) cache = nlohmann::json::object();
    } catch (const InputError&) {
      cache = nlohmann::json::object();  // a damaged cache is rebuilt
    }
  }
  using Item = HashedEntry;
  std::vector<Item> items;
  for (const auto& name : set.split_names) {
    for (auto& e : set.entries(name)) {
      Item it{name, e.label(), "", e.family.empty() ? "" : key_of(e), e};
      if (!it.key.empty()) {
        const auto seed = std::to_string(e.seed);
        if (cache.contains(it.key) && cache[it.key].contains(seed)) it.hash = cache[it.key][seed].get<std::string>();
      }
      items.push_back(std::move(it));
    }
  }
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].hash.empty()) todo.push_back(i);
  }
  std::vector<std::string> errors(todo.size());
  for_each(todo.size(), [&](std::size_t k) {
    auto& it = items[todo[k]];
    try {
      it.hash = geometry_hash(make_entry(it.entry, radius, Measured::walls));  // a hash needs the walls only
    } catch (const InputError& e) {
      errors[k] = e.what();
    }
  });
  for (const auto& e : errors) {
    if (!e.empty()) throw InputError(fmt::format("{}: {}", set.file, e));
  }
  bool added = false;
  for (std::size_t i : todo) {
    if (items[i].key.empty()) continue;
    cache[items[i].key][std::to_string(items[i].entry.seed)] = items[i].hash;
    added = true;
  }
  if (added && !cache_file.empty()) {
    std::error_code ec;
    fs::create_directories(cache_dir(), ec);
    try {
      io::write_file_atomic(cache_file, cache.dump(), io::Durability::no_fsync);
    } catch (const InputError&) {
      // an unwritable cache only costs time
    }
  }
  return items;
}

}  // namespace

void check_overlap(const MazeSet& set, const ForEach& for_each, double radius) {
  const auto items = hashed_entries(set, for_each, radius);
  using Item = HashedEntry;
  std::map<std::string, const Item*> first;
  for (const auto& it : items) {
    const auto [pos, fresh] = first.emplace(it.hash, &it);
    if (!fresh && pos->second->split != it.split) {
      throw InputError(
          fmt::format("{}: maze {} ({}) and maze {} ({}) have the same walls; a maze may be in one split "
                      "only",
                      set.file, pos->second->label, pos->second->split, it.label, it.split));
    }
  }
}

std::vector<std::pair<SetEntry, std::string>> split_hashes(const MazeSet& set, const std::string& split,
                                                          const ForEach& for_each, double radius) {
  set.entries(split);  // names the splits there are when `split` is not one
  std::vector<std::pair<SetEntry, std::string>> out;
  for (auto& it : hashed_entries(set, for_each, radius)) {
    if (it.split == split) out.emplace_back(std::move(it.entry), std::move(it.hash));
  }
  return out;
}

std::pair<std::string, std::string> parse_set_spec(const std::string& spec, const std::string& option) {
  const auto colon = spec.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size())
    throw InputError(fmt::format("{} {}: expected SETFILE:SPLIT (e.g. sets/grid.json:test)", option, spec));
  return {spec.substr(0, colon), spec.substr(colon + 1)};
}

}  // namespace evonav::mazes
