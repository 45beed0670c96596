// A maze (SPEC 9): a closed rectangular arena, zero-thickness wall segments, solid boxes and discs,
// targets and start poses. Lengths in cm; start headings in radians here, degrees in files.
#pragma once

#include "mazes/geometry.hpp"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <vector>

namespace evonav::mazes {

struct StartPose {
  Vec2 position;
  double heading = 0.0;  // radians, 0 faces +x, counter-clockwise positive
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
// The maze as JSON in the file format (round-trips through parse_maze).
nlohmann::json to_json(const Maze& maze);

}  // namespace evonav::mazes
