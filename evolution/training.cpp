#include "evolution/training.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/random.hpp"
#include "io/sha256.hpp"
#include "mazes/cspace.hpp"
#include "mazes/distance_field.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace evonav::evolution {

using io::InputError;

mazes::ForEach parallel_each() {
  return [](std::size_t n, const std::function<void(std::size_t)>& each) {
    tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) { each(i); });
  };
}

namespace {

// The set a "SETFILE:SPLIT" names, and the split.
std::pair<mazes::MazeSet, std::string> open_set(const std::string& spec, const std::string& where) {
  const auto [file, split] = mazes::parse_set_spec(spec, where);
  try {
    return {mazes::load_maze_set(file), split};
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", where, e.what()));
  }
}

}  // namespace

std::vector<std::pair<mazes::SetEntry, std::string>> load_split_hashes(const std::string& spec, double radius,
                                                                      const std::string& where) {
  const auto [set, split] = open_set(spec, where);
  const auto parallel = parallel_each();
  mazes::check_overlap(set, parallel, radius);
  return mazes::split_hashes(set, split, parallel, radius);
}

SetMazes load_set_split(const std::string& spec, double radius, const std::string& where) {
  const auto [set, split] = open_set(spec, where);
  const auto entries = set.entries(split);
  const auto parallel = parallel_each();
  mazes::check_overlap(set, parallel, radius);
  SetMazes out;
  out.mazes.resize(entries.size());
  std::vector<std::string> errors(entries.size());
  parallel(entries.size(), [&](std::size_t i) {
    try {
      out.mazes[i] = mazes::make_entry(entries[i], radius);
    } catch (const InputError& e) {
      errors[i] = e.what();
    }
  });
  for (const auto& e : errors) {
    if (!e.empty()) throw InputError(fmt::format("{} {}: {}", where, spec, e));
  }
  for (const auto& e : entries) out.labels.push_back(e.label());
  return out;
}

std::string resolve_path(const std::string& file, const std::string& near_file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (file.empty() || near_file.empty() || fs::path(file).is_absolute() || fs::exists(file, ec)) return file;
  for (auto dir = fs::absolute(near_file, ec).parent_path(); !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / file, ec)) return (dir / file).lexically_normal().string();
    if (dir == dir.root_path()) break;
  }
  return file;
}

std::string resolve_maze_ref(const std::string& ref, const std::string& near_file) {
  const bool set_ref = ref.rfind('#') != std::string::npos && ref.find(':') != std::string::npos;
  if (!set_ref) return resolve_path(ref, near_file);
  return resolve_path(ref.substr(0, ref.find(':')), near_file) + ref.substr(ref.find(':'));
}

std::string resolve_set_spec(const std::string& spec, const std::string& near_file) {
  const auto colon = spec.rfind(':');
  if (colon == std::string::npos) return spec;
  return resolve_path(spec.substr(0, colon), near_file) + spec.substr(colon);
}

mazes::Maze load_maze_ref(const std::string& ref, double radius) {
  const auto hash = ref.rfind('#');
  if (hash == std::string::npos || ref.find(':') == std::string::npos) return mazes::load_maze(ref, radius);
  // Only the maze named is made (the split's other mazes, and the set's overlap check, cost seconds for nothing).
  const auto label = ref.substr(hash + 1);
  const auto [set, split] = open_set(ref.substr(0, hash), "maze " + ref);
  for (const auto& e : set.entries(split)) {
    if (e.label() != label) continue;
    try {
      return mazes::make_entry(e, radius);
    } catch (const InputError& err) {
      throw InputError(fmt::format("maze {}: {}", ref, err.what()));
    }
  }
  throw InputError(fmt::format("maze {}: '{}' is not a maze of {}", ref, label, ref.substr(0, hash)));
}

std::string maze_ref(const MazeList& list, std::size_t i) {
  return list.set.empty() ? list.sources.at(i) : list.set + "#" + list.sources.at(i);
}

namespace {

std::string maze_sha(const mazes::Maze& m) { return io::sha256_hex(mazes::maze_text(m)); }

void add(MazeList& list, std::string source, mazes::Maze maze) {
  list.sha256.push_back(maze_sha(maze));
  list.sources.push_back(std::move(source));
  list.mazes.push_back(std::move(maze));
}

}  // namespace

MazeList maze_list_of_files(const std::vector<std::string>& files, double radius) {
  MazeList list;
  for (const auto& file : files) add(list, file, mazes::load_maze(file, radius));
  return list;
}

namespace {

mazes::Maze load_listed_maze(const std::string& path, double radius, const std::string& near_file,
                             const std::string& where) {
  try {
    return mazes::load_maze(resolve_path(path, near_file), radius);
  } catch (const InputError& e) {
    if (near_file.empty()) throw;
    throw InputError(fmt::format("{}: {}", where, e.what()));
  }
}

}  // namespace

MazeList maze_list_from(const io::JsonFields& f, const std::string& key, double radius, const std::string& near_file) {
  const auto& v = f.require(key);
  MazeList list;
  const std::string where = f.field(key);
  if (v.is_string()) {  // "SETFILE:SPLIT"
    list.set = v.get<std::string>();
    auto split = load_set_split(resolve_set_spec(list.set, near_file), radius, where);
    for (std::size_t i = 0; i < split.mazes.size(); ++i) add(list, split.labels[i], std::move(split.mazes[i]));
    return list;
  }
  if (v.is_object()) {  // as written: {"set"?, "mazes": [{"label"|"path", "sha256"}]}
    const io::JsonFields o = f.object(key);
    o.only({"set", "mazes"});
    const auto& items = o.require("mazes");
    if (!items.is_array() || items.empty())
      o.fail("mazes", "expected a non-empty array of {\"path\"|\"label\", \"sha256\"}");
    std::map<std::string, std::size_t> by_label;
    SetMazes split;
    if (o.has("set")) {
      list.set = o.string("set");
      split = load_set_split(resolve_set_spec(list.set, near_file), radius, o.field("set"));
      for (std::size_t i = 0; i < split.labels.size(); ++i) by_label[split.labels[i]] = i;
    }
    for (std::size_t i = 0; i < items.size(); ++i) {
      const io::JsonFields m(items[i], f.file(), fmt::format("{}.mazes[{}]", where, i));
      m.only({"path", "label", "sha256"});
      if (list.set.empty()) {
        const auto path = m.path("path");
        add(list, path, load_listed_maze(path, radius, near_file, m.field("path")));
      } else {
        const auto label = m.string("label");
        const auto it = by_label.find(label);
        if (it == by_label.end()) m.fail("label", fmt::format("'{}' is not a maze of {}", label, list.set));
        add(list, label, split.mazes[it->second]);
      }
      if (m.has("sha256") && m.string("sha256") != list.sha256.back()) {
        m.fail("sha256", fmt::format("{} has changed since the run recorded it (its SHA-256 is now {}){}",
                                     list.sources.back(), list.sha256.back(),
                                     list.set.empty() ? ""
                                                      : "; a generated maze's file records its measures, which "
                                                        "this evonav makes anew (min_clearance_cm, turns): use the "
                                                        "evonav that made the run for this folder"));
      }
    }
    return list;
  }
  if (!v.is_array() || v.empty()) f.fail(key, "expected \"SETFILE:SPLIT\" or a non-empty array of maze files");
  std::vector<std::string> files;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string() || v[i].get<std::string>().empty()) {
      f.fail(key, fmt::format("item {} is not a maze file path", i));
    }
    files.push_back(v[i].get<std::string>());
  }
  if (near_file.empty()) return maze_list_of_files(files, radius);
  for (std::size_t i = 0; i < files.size(); ++i)
    add(list, files[i], load_listed_maze(files[i], radius, near_file, fmt::format("{}[{}]", where, i)));
  return list;
}

nlohmann::json to_json(const MazeList& list) {
  nlohmann::json j;
  if (!list.set.empty()) j["set"] = list.set;
  j["mazes"] = nlohmann::json::array();
  for (std::size_t i = 0; i < list.size(); ++i) {
    j["mazes"].push_back({{list.set.empty() ? "path" : "label", list.sources[i]}, {"sha256", list.sha256[i]}});
  }
  return j;
}

void check_disjoint(const std::vector<mazes::Maze>& training, const MazeList& validation, const std::string& where) {
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < training.size(); ++i) seen.emplace(mazes::geometry_hash(training[i]), i);
  for (std::size_t i = 0; i < validation.size(); ++i) {
    const auto it = seen.find(mazes::geometry_hash(validation.mazes[i]));
    if (it != seen.end()) {
      throw InputError(fmt::format(
          "{}: validation maze {} has the layout of training maze {} ('{}'); a validation set must not overlap the "
          "training set",
          where, validation.sources[i], it->second, training[it->second].name));
    }
  }
}

int sample_epoch(MazeSchedule schedule, int rotate_every, int generation) {
  switch (schedule) {
    case MazeSchedule::fixed: return 0;
    case MazeSchedule::rotate: return (generation - 1) / std::max(1, rotate_every);
    case MazeSchedule::per_generation:
    case MazeSchedule::fresh: return generation - 1;
  }
  return 0;
}

std::vector<int> maze_sample(MazeSchedule schedule, int n, int k, std::uint64_t seed, int epoch) {
  std::vector<int> idx(static_cast<std::size_t>(n));
  std::iota(idx.begin(), idx.end(), 0);
  if (schedule != MazeSchedule::fixed && schedule != MazeSchedule::fresh) {  // fresh: its own K mazes, in order
    io::Rng rng = io::stream(seed, "mazes", static_cast<std::uint64_t>(epoch));
    for (int i = 0; i < k; ++i) {
      const int j = i + static_cast<int>(rng.below(static_cast<std::uint64_t>(n - i)));
      std::swap(idx[static_cast<std::size_t>(i)], idx[static_cast<std::size_t>(j)]);
    }
  }
  idx.resize(static_cast<std::size_t>(k));
  return idx;
}

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr int kBatch = 16;       // candidate poses per reachability check
constexpr int kMaxDraws = 4096;  // per maze and epoch
// Candidates stand this far beyond the radius from every wall, so that Box2D's contact skin never sees a touch.
constexpr double kStartMargin = 0.1;

bool touches_target(const mazes::Maze& maze, mazes::Vec2 p, double touch) {
  for (const auto& t : maze.targets) {
    if (mazes::distance(p, t) <= touch) return true;
  }
  return false;
}

}  // namespace

std::vector<engine::Pose> slot_poses(const mazes::Maze& maze, int m, int slots, const StartSampling& how,
                                     std::uint64_t seed, int epoch, const mazes::SharedDistanceField* shared) {
  std::vector<engine::Pose> out;
  const auto e = static_cast<std::uint64_t>(epoch), mi = static_cast<std::uint64_t>(m);
  const mazes::CheckOptions check{how.radius + kStartMargin, how.touch_radius};
  if (how.poses == StartPoses::fixed) {
    io::Rng rng = io::stream(seed, "jitter", e, mi);
    for (int s = 0; s < slots; ++s) {
      const auto& base = maze.starts[static_cast<std::size_t>(s) % maze.starts.size()];
      engine::Pose pose{base.position.x, base.position.y, base.heading};
      if (how.jitter_cm > 0.0 || how.jitter_deg > 0.0) {
        // The first of up to kBatch jittered poses that stays free and reaching, else the start as it is.
        std::vector<mazes::Vec2> points;
        std::vector<double> headings;
        for (int d = 0; d < kBatch; ++d) {
          const double r = how.jitter_cm * std::sqrt(rng.uniform()), a = 2.0 * std::numbers::pi * rng.uniform();
          points.push_back({pose.x + r * std::cos(a), pose.y + r * std::sin(a)});
          headings.push_back(pose.heading + how.jitter_deg * kDegree * rng.uniform(-1.0, 1.0));
        }
        const auto ok = mazes::reachable_points(maze, points, check);
        for (int d = 0; d < kBatch; ++d) {
          if (ok[static_cast<std::size_t>(d)] && !touches_target(maze, points[d], how.touch_radius)) {
            pose = {points[d].x, points[d].y, headings[d]};
            break;
          }
        }
      }
      out.push_back(pose);
    }
    return out;
  }
  io::Rng rng = io::stream(seed, "starts", e, mi);
  std::unique_ptr<mazes::DistanceField> own;
  const mazes::DistanceField* field = nullptr;
  if (how.min_path_cm > 0.0) {
    if (shared && shared->radius() == how.radius && shared->touch_radius() == how.touch_radius) {
      field = &shared->get();
    } else {
      own = std::make_unique<mazes::DistanceField>(maze, how.radius, how.touch_radius);
      field = own.get();
    }
  }
  const auto far_enough = [&](mazes::Vec2 p) {
    if (!field) return true;
    for (int t = 0; t < field->targets(); ++t) {
      if (field->distance(t, p) - field->cell() < how.min_path_cm) return false;
    }
    return true;
  };
  const double lo_x = how.radius, hi_x = maze.width - how.radius;
  const double lo_y = how.radius, hi_y = maze.height - how.radius;
  for (int drawn = 0; static_cast<int>(out.size()) < slots; drawn += kBatch) {
    if (drawn >= kMaxDraws) {
      // The maze and the settings do not suit each other: bad input, named by the setting that asks too much.
      throw io::InputError(fmt::format(
          "maze '{}': no free start that reaches every target{} in {} random draws{}", maze.name,
          how.min_path_cm > 0.0 ? fmt::format(" from {} cm of path or more", how.min_path_cm) : "", kMaxDraws,
          how.min_path_cm > 0.0 ? "; start_min_path_cm: give a shorter path (or 0) for this maze" : ""));
    }
    std::vector<mazes::Vec2> points;
    std::vector<double> headings;
    for (int d = 0; d < kBatch; ++d) {
      points.push_back({rng.uniform(lo_x, hi_x), rng.uniform(lo_y, hi_y)});
      headings.push_back(rng.uniform(how.heading_min_deg, how.heading_max_deg) * kDegree);
    }
    const auto ok = mazes::reachable_points(maze, points, check);
    for (int d = 0; d < kBatch && static_cast<int>(out.size()) < slots; ++d) {
      if (ok[static_cast<std::size_t>(d)] && !touches_target(maze, points[d], how.touch_radius) &&
          far_enough(points[d])) {
        out.push_back({points[d].x, points[d].y, headings[d]});
      }
    }
  }
  return out;
}

}  // namespace evonav::evolution
