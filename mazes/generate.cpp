#include "mazes/generate.hpp"

#include "io/json_fields.hpp"
#include "io/random.hpp"
#include "mazes/cspace.hpp"
#include "mazes/families.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace evonav::mazes {

using io::InputError;
using io::Rng;

using families::mm;

namespace {

using Maker = bool (*)(const MazeParams&, Rng&, Maze&);

struct Family {
  FamilyInfo info;
  Maker make;
};

std::vector<FamilyParam> arena_params(double w, double h, double min, int starts) {
  return {{"width", min, 2000, w, false, "arena width (cm)"},
          {"height", min, 2000, h, false, "arena height (cm)"},
          {"targets", 1, 20, 1, true, "number of targets"},
          {"starts", 1, 8, static_cast<double>(starts), true, "number of start poses"}};
}

std::vector<FamilyParam> with(std::vector<FamilyParam> a, std::vector<FamilyParam> b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const std::vector<Family>& registry() {
  static const std::vector<Family> all = {
      {{"grid", 1, "a perfect maze on a grid of cells by depth-first search; corridors one cell wide",
        with(arena_params(100, 60, 30, 1),
             {{"cell", 11, 200, 12, false, "cell size (cm); a corridor is one cell wide, at least 2 robot diameters"},
              {"loops", 0, 1, 0, false, "share of the remaining inner walls removed (0: a perfect maze)"}})},
       families::make_grid},
      {{"rooms", 1, "rooms of jittered sizes joined by doorways (a spanning tree of doors, plus extra ones)",
        with(arena_params(100, 60, 40, 1),
             {{"rooms_x", 1, 10, 3, true, "rooms across"},
              {"rooms_y", 1, 10, 2, true, "rooms down"},
              {"door", 6.5, 50, 12, false, "doorway width (cm)"},
              {"jitter", 0, 0.3, 0.2, false, "how far a dividing wall may move, as a share of a room"},
              {"loops", 0, 1, 0.25, false, "chance of a door in a wall the spanning tree does not need"}})},
       families::make_rooms},
      {{"pillars", 1, "an open arena with boxes and discs at a given density",
        with(arena_params(100, 60, 30, 1),
             {{"density", 0, 0.35, 0.12, false, "share of the arena covered by obstacles"},
              {"size_min", 1, 50, 4, false, "smallest obstacle size (cm): a box side or a disc diameter"},
              {"size_max", 1, 100, 12, false, "largest obstacle size (cm)"},
              {"discs", 0, 1, 0.5, false, "share of the obstacles that are discs"}})},
       families::make_pillars},
      {{"corridors", 1,
        "the paper's testing-maze shape: the start in a narrow corridor along the top, the target far away at the "
        "bottom behind obstacles (mirrored left-right at random)",
        with(arena_params(100, 60, 40, 1),
             {{"corridor", 7, 30, 10, false, "width of the start corridor (cm)"},
              {"length", 0.2, 0.8, 0.45, false, "length of the corridor's wall, as a share of the width"},
              {"obstacles", 0, 8, 2, true, "boxes and discs between the corridor and the target"},
              {"obstacle_size", 4, 40, 16, false, "largest obstacle size (cm); each is between half and all of it"}})},
       families::make_corridors},
  };
  return all;
}

const Family& find_family(const std::string& name) {
  for (const auto& f : registry()) {
    if (f.info.name == name) return f;
  }
  std::string known;
  for (const auto& f : registry()) known += (known.empty() ? "" : ", ") + f.info.name;
  throw InputError(fmt::format("maze family '{}' is unknown (allowed: {})", name, known));
}

// Whether the params can hold the maze's starts and targets (a cell or room each).
void check_fit(const FamilyInfo& f, const MazeParams& p) {
  const int need = static_cast<int>(p.at("starts") + p.at("targets"));
  int cells = need;
  if (f.name == "grid") {
    cells = std::max(1, static_cast<int>(std::floor(p.at("width") / p.at("cell")))) *
            std::max(1, static_cast<int>(std::floor(p.at("height") / p.at("cell"))));
  } else if (f.name == "rooms") {
    cells = static_cast<int>(p.at("rooms_x") * p.at("rooms_y"));
    const double least = std::min(p.at("width") / p.at("rooms_x"), p.at("height") / p.at("rooms_y")) *
                         (1.0 - 2.0 * p.at("jitter"));
    if (least < std::max(p.at("door") + 4.0, 2 * kDefaultClearance + 6.0)) {
      throw InputError(fmt::format(
          "rooms: rooms as small as {:.1f} cm (width / rooms_x or height / rooms_y, less the jitter) cannot hold a "
          "door of {} cm and a robot; use fewer rooms, a larger arena, a narrower door or less jitter",
          least, p.at("door")));
    }
  } else if (f.name == "pillars" && p.at("size_max") < p.at("size_min")) {
    throw InputError(
        fmt::format("pillars: size_max {} is below size_min {}", p.at("size_max"), p.at("size_min")));
  }
  if (cells < need) {
    throw InputError(fmt::format("{}: {} cells or rooms cannot hold {} starts and targets (one each)", f.name, cells,
                                 need));
  }
}

}  // namespace

const std::vector<FamilyInfo>& maze_families() {
  static const std::vector<FamilyInfo> infos = [] {
    std::vector<FamilyInfo> v;
    for (const auto& f : registry()) v.push_back(f.info);
    return v;
  }();
  return infos;
}

const FamilyInfo& maze_family(const std::string& name) { return find_family(name).info; }

MazeParams resolve_params(const FamilyInfo& family, const MazeParams& given) {
  MazeParams out;
  for (const auto& [k, v] : given) {
    const auto it = std::find_if(family.params.begin(), family.params.end(), [&](const auto& p) { return p.name == k; });
    if (it == family.params.end()) {
      std::string known;
      for (const auto& p : family.params) known += (known.empty() ? "" : ", ") + p.name;
      throw InputError(fmt::format("{}: parameter '{}' is unknown (allowed: {})", family.name, k, known));
    }
    if (!(v >= it->lo && v <= it->hi) || (it->integer && v != std::floor(v))) {
      throw InputError(fmt::format("{}: {} = {}: allowed {}{} to {}", family.name, k, v,
                                   it->integer ? "whole numbers " : "", it->lo, it->hi));
    }
  }
  for (const auto& p : family.params) out[p.name] = given.count(p.name) ? given.at(p.name) : p.fallback;
  check_fit(family, out);
  return out;
}

Generated generate_maze(const std::string& name, std::uint64_t seed, const MazeParams& params, double radius,
                        Measured measured) {
  const auto& family = find_family(name);
  const auto p = resolve_params(family.info, params);
  for (int attempt = 0; attempt < kGenerateTries; ++attempt) {
    Rng rng = io::stream(seed, family.info.name, static_cast<std::uint64_t>(attempt));
    Maze m;
    m.name = fmt::format("{}-{}", family.info.name, seed);
    m.width = mm(p.at("width"));
    m.height = mm(p.at("height"));
    if (!family.make(p, rng, m)) continue;
    m.generator = Provenance{family.info.name, family.info.version, {p.begin(), p.end()}, seed};
    try {
      m = parse_maze(to_json(m), m.name, radius);  // what the loader accepts, read back as a file is
    } catch (const InputError&) {
      continue;  // a start or target too close to a wall: the next sub-seed
    }
    CheckOptions o;
    o.radius = radius;
    o.clearances = CheckOptions::Clearances::none;  // made below for the maze that is kept
    o.free_area = measured == Measured::all;
    const auto check = check_maze(m, o);
    if (!check.reachable()) continue;
    const bool apart = std::all_of(check.pairs.begin(), check.pairs.end(), [](const PathCheck& c) {
      return c.shortest_path_cm >= kMinStartPathCm;
    });
    if (!apart) continue;  // a start beside a target: an episode won at once
    if (measured == Measured::walls) return {std::move(m), attempt};
    m.measures = measures_of(check, radius);
    m.measures->min_clearance_cm = min_clearance(m, 0, 0, o);  // the file records start 0 and target 0
    return {std::move(m), attempt};
  }
  std::string given;
  for (const auto& [k, v] : p) given += fmt::format("{}{}={}", given.empty() ? "" : " ", k, v);
  throw InputError(fmt::format(
      "{} seed {}: no maze with every target reachable from every start, and every start at least {} cm of path from "
      "every target, in {} tries ({}); loosen the parameters",
      family.info.name, seed, kMinStartPathCm, kGenerateTries, given));
}

}  // namespace evonav::mazes
