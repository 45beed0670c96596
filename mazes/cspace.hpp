// Where the robot's centre can go: the configuration space of a maze for a disc of radius r is the arena shrunk
// by r, less every wall segment, box and disc grown by r. check_maze answers, for every start and target, whether
// the robot can reach the target and how hard the way is.
//
// The method is exact, not a grid. The shortest path of a point among obstacles grown by a disc is made of straight
// pieces tangent to the circles of radius r around wall ends and box corners (radius + r around discs) and of arcs
// along those circles; the border's corners are concave and never touched. check_maze builds that tangent graph:
//  - every start and target joined to every circle by its two tangents;
//  - every pair of circles joined by their four common tangents;
//  - the points on one circle joined by the arcs between them;
//  - each straight piece kept only when it keeps a distance of at least r from every wall, and each arc only when
//    no point of it, sampled every 0.5 degrees, comes closer than r.
//  - each arc also tested once between every two angles where its circle crosses another grown boundary, so that a
//    crossing thinner than the samples blocks it too;
//  - each target a region, every free centre position within the touch radius (mazes/tangent_graph.hpp).
// Dijkstra's algorithm on the graph gives the geodesic; reachability is decided exactly up to 1e-7 cm, so a door
// 0.1 cm wider than the robot's diameter is passable and one 0.1 cm narrower is not.
#pragma once

#include "mazes/maze.hpp"

#include <nlohmann/json_fwd.hpp>

#include <vector>

namespace evonav::mazes {

struct CheckOptions {
  double radius = kDefaultClearance;  // the robot's radius (SPEC 2)
  double touch_radius = -1.0;         // A5: a target is touched within this distance of the centre; < 0: the radius
  double turn_threshold_deg = 20.0;   // a bend of the shortest path of at least this angle counts as a turn
  // Whether the pairs get min_clearance_cm (none: they keep 0, and min_clearance gives one pair's on demand).
  enum class Clearances { every_pair, none } clearances = Clearances::every_pair;
  bool free_area = true;  // whether the check gets free_area_fraction (false: it keeps 0)
};

// One start and one target.
struct PathCheck {
  int start = 0, target = 0;
  bool reachable = false;
  // Length of the centre's shortest path from the start to the touch region: every centre position the robot may
  // take within the touch radius of the target (0 when the start already touches it). A target in a pocket narrower
  // than the robot is reachable when the robot can touch it from the mouth.
  double shortest_path_cm = 0.0;
  // The narrowest gap on the way: twice the largest clearance (distance from the centre to the nearest wall) that
  // some way from the start to the touch region keeps all the way, the widest way's narrowest point. A door of width w
  // gives w from any approach; the start's and the touch point's own clearance take part, so a start 4 cm from a
  // wall gives at most 8. Decided by bisection on the radius of a disc that must still get through (to 1e-7 cm).
  double min_clearance_cm = 0.0;
  int turns = 0;               // bends of at least turn_threshold_deg (a bend is the turn made around one circle)
  bool line_of_sight = false;  // no wall, box or disc meets the straight line from the start to the target
  std::vector<Vec2> path;      // the path as a polyline, arcs drawn every 5 degrees (empty when unreachable)
};

struct MazeCheck {
  std::vector<PathCheck> pairs;  // start-major: start 0 to every target, then start 1, ...
  int wall_count = 0;            // inner segments, boxes and discs (the border is not counted)
  double free_area_fraction = 0.0;  // share of the arena where the centre may be, on a 0.25 cm grid of points

  bool reachable() const;                        // every target from every start
  std::vector<int> sealed_starts() const;        // starts that reach no target
  std::vector<int> unreachable_targets() const;  // targets that some start cannot reach
  const PathCheck& pair(int start, int target) const;
};

MazeCheck check_maze(const Maze& maze, const CheckOptions& options = {});
// For each point, whether the robot's centre may stand there (at least the radius from every wall) and reach every
// target of the maze from it: one tangent graph and one Dijkstra per target for all the points (random starts).
std::vector<bool> reachable_points(const Maze& maze, const std::vector<Vec2>& points, const CheckOptions& options = {});
// min_clearance_cm of one reachable start and target, as check_maze gives it.
double min_clearance(const Maze& maze, int start, int target, const CheckOptions& options = {});
// The measures a maze file records: those of start 0 to target 0, reachability over every pair.
Measures measures_of(const MazeCheck& check, double radius);

// The check as `evonav maze check --json` prints it: {"file", "reachable", "shortest_path_cm", "min_clearance_cm",
// "turns", "line_of_sight", "wall_count", "free_area_fraction", "pairs"}; the path fields are those of start 0 to
// target 0, and null where a pair is unreachable.
nlohmann::ordered_json check_json(const std::string& file, const MazeCheck& check);

// A sentence naming the sealed starts and the unreachable targets of a check ("" when every target is reachable).
std::string unreachable_message(const MazeCheck& check);

}  // namespace evonav::mazes
