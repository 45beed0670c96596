// Geodesic distance fields: for each target of a maze, the length of the shortest path in the robot's free
// configuration space from any centre position to the target's touch disc (every free centre position within the
// touch radius of the target: the rule of `maze check`'s reachability).
//
// The field is computed on a grid of square cells (0.5 cm by default) over the arena. A cell is free when the disc
// of the robot's radius at its centre clears every wall, box, circle and the border (touching allowed). Cells within
// two cells of the touch disc start at their straight-line distance to it (0 inside); the rest get the shortest
// path through free cells by Dijkstra's algorithm with 16 neighbours (the 8 neighbours and the 8 knight moves; a
// knight move needs both cells it passes over free). A 16-neighbour path is at most 1/cos(atan(1/2)/2) - 1
// longer than the straight line it follows (0.0275), so in open space the field overestimates the geodesic by at
// most 2.75% plus a cell; a way through a gap narrower than the robot's diameter plus two cells may be missed (the
// field then reads infinity where the exact geodesic is finite). tests/test_distance_field.cpp checks it against
// geodesics worked out by hand.
#pragma once

#include "mazes/maze.hpp"

#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace evonav::mazes {

class DistanceField {
 public:
  DistanceField(const Maze& maze, double radius, double touch_radius, double cell = 0.5);

  // Shortest-path length (cm) from centre position `p` to the touch disc of target `t`: the value of the cell that
  // holds p plus p's distance from that cell's centre; infinity when no free way leads there or p is off the grid.
  double distance(int t, Vec2 p) const;
  int targets() const { return static_cast<int>(fields_.size()); }
  double cell() const { return cell_; }
  int columns() const { return nx_; }
  int rows() const { return ny_; }
  bool free(int i, int j) const { return free_[static_cast<std::size_t>(j) * nx_ + i] != 0; }

  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  // The bound on the grid's overestimate in open space, as a share of the distance (16 neighbours).
  static constexpr double kDirectionError = 0.0275;

 private:
  double cell_;
  int nx_ = 0, ny_ = 0;
  std::vector<char> free_;
  std::vector<std::vector<double>> fields_;  // per target, per cell (row-major), cm
};

// A maze's field for one robot, made on first use (by whichever thread asks first, once) and then shared: every world
// of the maze on every thread, and the start poses drawn in it, read the one field. It keeps its own copy of the maze.
class SharedDistanceField {
 public:
  SharedDistanceField(Maze maze, double radius, double touch_radius)
      : maze_(std::move(maze)), radius_(radius), touch_radius_(touch_radius) {}
  const DistanceField& get() const {
    std::call_once(once_, [this] { field_.emplace(maze_, radius_, touch_radius_); });
    return *field_;
  }
  double radius() const { return radius_; }
  double touch_radius() const { return touch_radius_; }

 private:
  Maze maze_;
  double radius_, touch_radius_;
  mutable std::once_flag once_;
  mutable std::optional<DistanceField> field_;
};

// One shared field for each of `mazes`, none of them made yet.
std::vector<std::shared_ptr<const SharedDistanceField>> shared_fields(const std::vector<Maze>& mazes, double radius,
                                                                      double touch_radius);

}  // namespace evonav::mazes
