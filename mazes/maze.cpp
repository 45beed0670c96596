#include "mazes/maze.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace evonav::mazes {

using io::finite_number;
using io::InputError;
using io::JsonFields;
using io::read_json_file;
using io::type_name;
using io::write_file_atomic;

namespace {

constexpr double kMaxArena = 1.0e5;  // cm; a kilometre-sized arena is a typo, not a maze

// A fixed-length array of finite numbers at `where`.
std::vector<double> numbers(const nlohmann::json& v, const std::string& where, std::size_t count) {
  if (!v.is_array() || v.size() != count) {
    throw InputError(fmt::format("{}: expected an array of {} numbers, got {}", where, count,
                                 v.is_array() ? fmt::format("{} elements", v.size()) : type_name(v)));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(finite_number(v[i], fmt::format("{}[{}]", where, i)));
  return out;
}

const nlohmann::json& array_field(const JsonFields& f, const std::string& key) {
  const auto& v = f.require(key);
  if (!v.is_array()) f.fail(key, fmt::format("expected an array, got {}", type_name(v)));
  return v;
}

}  // namespace

std::vector<Segment> Maze::border() const {
  return {{{0, 0}, {width, 0}}, {{width, 0}, {width, height}}, {{width, height}, {0, height}}, {{0, height}, {0, 0}}};
}

std::vector<Segment> Maze::all_segments() const {
  auto all = border();
  all.insert(all.end(), segments.begin(), segments.end());
  return all;
}

double clearance(const Maze& maze, Vec2 p) {
  // Border: distance to the nearest side, negative outside the arena.
  double d = std::min({p.x, maze.width - p.x, p.y, maze.height - p.y});
  for (const auto& s : maze.segments) d = std::min(d, distance_to_segment(p, s));
  for (const auto& b : maze.boxes) d = std::min(d, signed_distance_to_box(p, b));
  for (const auto& c : maze.circles) d = std::min(d, signed_distance_to_circle(p, c));
  return d;
}

namespace {

bool inside(const Maze& m, double x, double y) { return x >= 0 && x <= m.width && y >= 0 && y <= m.height; }

InputError outside(const Maze& m, const std::string& file, const std::string& where, const std::string& what) {
  return InputError(
      fmt::format("{}: {}: {} lies outside the arena [0, {}] x [0, {}]", file, where, what, m.width, m.height));
}

// The walls: segments, then the optional boxes and circles, each inside the arena.
void parse_walls(const JsonFields& f, const std::string& file, Maze& m) {
  const auto& segs = array_field(f, "segments");
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const auto where = fmt::format("segments[{}]", i);
    const auto v = numbers(segs[i], fmt::format("{}: {}", file, where), 4);
    const Segment s{{v[0], v[1]}, {v[2], v[3]}};
    if (!inside(m, v[0], v[1]) || !inside(m, v[2], v[3])) throw outside(m, file, where, "an end point");
    if (v[0] == v[2] && v[1] == v[3]) throw InputError(fmt::format("{}: {}: zero-length segment", file, where));
    m.segments.push_back(s);
  }
  if (f.has("boxes")) {
    const auto& boxes = array_field(f, "boxes");
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const auto where = fmt::format("boxes[{}]", i);
      const auto v = numbers(boxes[i], fmt::format("{}: {}", file, where), 4);
      if (!(v[2] > v[0] && v[3] > v[1])) {
        throw InputError(
            fmt::format("{}: {}: expected [xmin, ymin, xmax, ymax] with xmax > xmin and ymax > ymin", file, where));
      }
      if (!inside(m, v[0], v[1]) || !inside(m, v[2], v[3])) throw outside(m, file, where, "a corner");
      m.boxes.push_back({{v[0], v[1]}, {v[2], v[3]}});
    }
  }
  if (f.has("circles")) {
    const auto& circles = array_field(f, "circles");
    for (std::size_t i = 0; i < circles.size(); ++i) {
      const auto where = fmt::format("circles[{}]", i);
      const auto v = numbers(circles[i], fmt::format("{}: {}", file, where), 3);
      if (v[2] <= 0.0) throw InputError(fmt::format("{}: {}: radius {} must be > 0", file, where, v[2]));
      if (!inside(m, v[0] - v[2], v[1] - v[2]) || !inside(m, v[0] + v[2], v[1] + v[2])) {
        throw outside(m, file, where, "the disc");
      }
      m.circles.push_back({{v[0], v[1]}, v[2]});
    }
  }
}

Provenance parse_provenance(const JsonFields& f) {
  f.only({"family", "version", "params", "seed"});
  Provenance p;
  p.family = f.string("family");
  p.version = static_cast<int>(f.integer("version", 1, 1'000'000));
  p.seed = f.unsigned_or("seed", 0);
  const auto& params = f.require("params");
  if (!params.is_object()) f.fail("params", fmt::format("expected an object, got {}", type_name(params)));
  for (const auto& [k, v] : params.items()) p.params.emplace_back(k, finite_number(v, f.field("params") + "." + k));
  return p;
}

Measures parse_measures(const JsonFields& f) {
  f.only({"radius", "reachable", "shortest_path_cm", "min_clearance_cm", "turns", "line_of_sight", "wall_count",
          "free_area_fraction"});
  const double inf = std::numeric_limits<double>::infinity();
  Measures m;
  m.radius = f.number("radius", 0.0, inf);
  m.reachable = f.boolean_or("reachable", false);
  m.shortest_path_cm = f.number("shortest_path_cm", 0.0, inf);
  m.min_clearance_cm = f.number("min_clearance_cm", 0.0, inf);
  m.turns = static_cast<int>(f.integer("turns", 0, 1'000'000));
  m.line_of_sight = f.boolean_or("line_of_sight", false);
  m.wall_count = static_cast<int>(f.integer("wall_count", 0, 100'000'000));
  m.free_area_fraction = f.number("free_area_fraction", 0.0, 1.0);
  return m;
}

}  // namespace

Maze parse_maze(const nlohmann::json& root, const std::string& file, double min_clearance) {
  const JsonFields f(root, file);
  if (root.is_object() && (root.contains("parts") || root.contains("splits"))) {
    throw InputError(fmt::format(
        "{}: a maze set file, not a maze: name a split of it as {}:SPLIT (--maze-set; a run's training_mazes) or one "
        "of its mazes as {}:SPLIT#LABEL (e.g. {}:test#grid-2000)",
        file, file, file, file));
  }
  f.only({"format", "name", "size", "segments", "boxes", "circles", "targets", "starts", "comment", "generator",
          "measures"});
  if (f.has("format")) f.integer("format", kMazeFormat, kMazeFormat);
  Maze m;
  if (f.has("generator")) m.generator = parse_provenance(f.object("generator"));
  if (f.has("measures")) m.measures = parse_measures(f.object("measures"));
  m.name = f.string("name");
  const auto size = numbers(f.require("size"), f.field("size"), 2);
  m.width = size[0];
  m.height = size[1];
  for (double s : size) {
    if (s <= 0.0 || s > kMaxArena) {
      f.fail("size", fmt::format("[{}, {}]: width and height must be in (0, {}] cm", m.width, m.height, kMaxArena));
    }
  }
  parse_walls(f, file, m);
  const auto check_clear = [&](const std::string& where, Vec2 p) {
    if (!inside(m, p.x, p.y)) throw outside(m, file, where, fmt::format("({}, {})", p.x, p.y));
    const double c = clearance(m, p);
    if (c <= min_clearance) {
      throw InputError(
          fmt::format("{}: {}: ({}, {}) is {} a wall or obstacle (clearance {:.4g} cm, needs > {} cm, "
                      "the robot radius)",
                      file, where, p.x, p.y, c < 0 ? "inside" : "too close to", c, min_clearance));
    }
  };
  const auto& targets = array_field(f, "targets");
  if (targets.empty()) f.fail("targets", "a maze needs at least one target");
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const auto where = fmt::format("targets[{}]", i);
    const auto v = numbers(targets[i], fmt::format("{}: {}", file, where), 2);
    m.targets.push_back({v[0], v[1]});
    check_clear(where, m.targets.back());
  }
  const auto& starts = array_field(f, "starts");
  if (starts.empty()) f.fail("starts", "a maze needs at least one start");
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const auto where = fmt::format("starts[{}]", i);
    const JsonFields s(starts[i], file, where);
    s.only({"x", "y", "heading_deg"});
    const double inf = std::numeric_limits<double>::infinity();
    StartPose p;
    p.position = {s.number("x", -inf, inf), s.number("y", -inf, inf)};
    p.heading = s.number("heading_deg", -360.0, 360.0) * std::numbers::pi / 180.0;
    check_clear(where, p.position);
    m.starts.push_back(p);
  }
  return m;
}

Maze load_maze(const std::string& path, double min_clearance) {
  return parse_maze(read_json_file(path), path, min_clearance);
}

nlohmann::json to_json(const Maze& m) {
  nlohmann::json j;
  if (m.generator) j["format"] = kMazeFormat;
  j["name"] = m.name;
  j["size"] = {m.width, m.height};
  j["segments"] = nlohmann::json::array();
  for (const auto& s : m.segments) j["segments"].push_back({s.a.x, s.a.y, s.b.x, s.b.y});
  j["boxes"] = nlohmann::json::array();
  for (const auto& b : m.boxes) j["boxes"].push_back({b.lo.x, b.lo.y, b.hi.x, b.hi.y});
  j["circles"] = nlohmann::json::array();
  for (const auto& c : m.circles) j["circles"].push_back({c.centre.x, c.centre.y, c.radius});
  j["targets"] = nlohmann::json::array();
  for (const auto& t : m.targets) j["targets"].push_back({t.x, t.y});
  j["starts"] = nlohmann::json::array();
  for (const auto& s : m.starts) {
    j["starts"].push_back(
        {{"x", s.position.x}, {"y", s.position.y}, {"heading_deg", s.heading * 180.0 / std::numbers::pi}});
  }
  if (m.generator) {
    nlohmann::json params = nlohmann::json::object();
    for (const auto& [k, v] : m.generator->params) params[k] = v;
    j["generator"] = {{"family", m.generator->family},
                      {"version", m.generator->version},
                      {"params", params},
                      {"seed", m.generator->seed}};
  }
  if (m.measures) {
    const auto& x = *m.measures;
    j["measures"] = {{"radius", x.radius},
                     {"reachable", x.reachable},
                     {"shortest_path_cm", x.shortest_path_cm},
                     {"min_clearance_cm", x.min_clearance_cm},
                     {"turns", x.turns},
                     {"line_of_sight", x.line_of_sight},
                     {"wall_count", x.wall_count},
                     {"free_area_fraction", x.free_area_fraction}};
  }
  return j;
}

}  // namespace evonav::mazes

namespace evonav::mazes {

std::string maze_text(const Maze& m) {
  const auto j = to_json(m);
  std::string out = "{";
  bool first = true;
  for (const char* key :
       {"format", "name", "size", "segments", "boxes", "circles", "targets", "starts", "generator", "measures"}) {
    if (!j.contains(key)) continue;
    out += fmt::format("{}\n  \"{}\": ", first ? "" : ",", key);
    first = false;
    const auto& v = j[key];
    if (v.is_array() && !v.empty() && v[0].is_structured() && std::string(key) != "size") {
      out += "[";
      for (std::size_t i = 0; i < v.size(); ++i) out += fmt::format("{}\n    {}", i ? "," : "", v[i].dump());
      out += "\n  ]";
    } else {
      out += v.dump();
    }
  }
  return out + "\n}\n";
}

}  // namespace evonav::mazes
