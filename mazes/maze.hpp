// A maze (SPEC 9): a closed rectangular arena, zero-thickness wall segments, solid boxes and discs,
// targets and start poses. Lengths in cm; start headings in radians here, degrees in files.
#pragma once

#include "mazes/geometry.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace evonav::mazes {

struct StartPose {
  Vec2 position;
  double heading = 0.0;  // radians, 0 faces +x, counter-clockwise positive
};

// Where a generated maze came from (mazes/generate.hpp): the same family, version, params and seed give it again.
struct Provenance {
  std::string family;
  int version = 0;
  std::vector<std::pair<std::string, double>> params;  // every parameter of the family, by name
  std::uint64_t seed = 0;
};

// The difficulty measures of a maze (mazes/cspace.hpp) for a robot of `radius`: reachability of every target from
// every start, and the path measures of start 0 to target 0.
struct Measures {
  double radius = 0.0;
  bool reachable = false;
  double shortest_path_cm = 0.0, min_clearance_cm = 0.0;
  int turns = 0;
  bool line_of_sight = false;
  int wall_count = 0;
  double free_area_fraction = 0.0;
};

struct Maze {
  std::string name;
  double width = 0.0;  // the arena is [0, width] x [0, height], closed by four walls
  double height = 0.0;
  std::vector<Segment> segments;  // inner walls (the border is implicit, see border())
  std::vector<Box> boxes;
  std::vector<Circle> circles;
  std::vector<Vec2> targets;
  std::vector<StartPose> starts;
  std::optional<Provenance> generator;  // set in generated mazes
  std::optional<Measures> measures;     // recorded by the generator

  // The four border walls, counter-clockwise from the bottom edge.
  std::vector<Segment> border() const;
  // Border walls followed by inner segments.
  std::vector<Segment> all_segments() const;
};

// Clearance a start or target must keep from every wall: the Khepera radius (SPEC 2). The engine passes the
// radius of the robot spec in use.
inline constexpr double kDefaultClearance = 2.75;

// Signed distance from p to the nearest wall, border, box or disc surface (negative inside a solid or
// outside the arena).
double clearance(const Maze& maze, Vec2 p);

// Parses and validates a maze; `file` names the source in messages. Throws InputError.
Maze parse_maze(const nlohmann::json& root, const std::string& file, double min_clearance = kDefaultClearance);
// Reads, parses and validates a maze file. Throws InputError naming the file, the field and the reason.
Maze load_maze(const std::string& path, double min_clearance = kDefaultClearance);
// The format version written in generated mazes ("format"); files without one are version 1 too.
inline constexpr int kMazeFormat = 1;

// The maze as JSON in the file format (round-trips through parse_maze).
nlohmann::json to_json(const Maze& maze);
// The maze file's text: the fields in a fixed order, one wall, target or start per line.
std::string maze_text(const Maze& maze);

}  // namespace evonav::mazes
