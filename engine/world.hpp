// The Box2D world of one maze and one robot (SPEC 2).
//
// Walls are two-sided zero-thickness edges, boxes and discs are solid; all are fixtures of one static body.
// The robot is a dynamic circle body driven kinematically. One Box2D length unit is kCmPerUnit cm, so a
// full-speed step (2.5 cm) stays below b2_maxTranslation and is never clipped; steps are split into the
// fewest substeps that keep translation and rotation under Box2D's limits.
//
// Each substep is first swept: the robot disc moved along the arc (checked with b2Distance on chords whose
// sagitta is below kArcTolerance) against the fixtures near the robot. In free space the robot lands on the
// exact arc end pose (double precision) and Box2D has nothing to resolve, so its body is not stepped. When the
// sweep touches a fixture, the body is put at the substep's start, its velocities are set toward the arc point
// and Box2D steps: the robot stops where Box2D's continuous (TOI) solver stops it (or at the end of the substep
// if the overlap was shallower than Box2D's slop), and the step collides. Either way the result of a free step
// is the same; skipping Box2D's step there halves the cost of a control step.
#pragma once

#include "engine/pose.hpp"
#include "engine/robot.hpp"
#include "mazes/distance_field.hpp"
#include "mazes/maze.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

class b2World;
class b2Body;
class b2Fixture;

namespace evonav::engine {

struct RayShape;  // a wall fixture prepared for ray casts (engine/raycast.hpp)

inline constexpr double kCmPerUnit = 2.0;      // Box2D length unit in cm
inline constexpr double kArcTolerance = 1e-3;  // cm: how far the checked chords may stray from the arc

// Box2D's lazy one-time initialisation (contact registers) is not thread-safe; every World constructor calls
// this, which runs it exactly once. Call it yourself before starting threads if you like.
void init_box2d();
// "2.4.1": the Box2D library the engine runs on.
std::string box2d_version();

class World {
 public:
  World(const mazes::Maze& maze, const RobotSpec& spec);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const mazes::Maze& maze() const { return maze_; }
  // The maze's geodesic distance fields for this robot (mazes/distance_field.hpp), made on first use and kept for
  // the world's life (a world serves one thread at a time).
  const mazes::DistanceField& distance_field() const;
  // Reads the field from `shared` (of this maze and this robot's radius and touch radius) instead of making its own.
  void share_distance_field(std::shared_ptr<const mazes::SharedDistanceField> shared);
  const RobotSpec& spec() const { return spec_; }

  // Puts the robot at `pose` at rest. Throws std::invalid_argument if the disc would touch a wall.
  void place(const Pose& pose);
  const Pose& pose() const { return pose_; }
  // Puts the robot back at a pose it held earlier in this episode, at rest, without the clearance check
  // (A29 on_contact = stop: a blocked step leaves the robot where it was).
  void put_back(const Pose& pose);

  // Moves the robot for one control step (dt) with wheel speeds clamped to [-max_wheel, max_wheel].
  // Returns true if the step collided; then pose() is where Box2D stopped the robot.
  bool step(double wheel_left, double wheel_right);

  // Fraction in [0, 1] along the ray a -> b (cm) of the nearest wall or obstacle hit; 1 if none.
  // Only fixtures near the robot are considered: use for rays starting within ir_range of the rim.
  double near_ray_fraction(mazes::Vec2 a, mazes::Vec2 b) const;
  // The smallest near_ray_fraction(a, a + length * (c d.x - s d.y, s d.x + c d.y)) over the directions d of a
  // fan of rays from a (d rotated by the angle of cos c, sin s), to the bit: a fixture is tested against each ray
  // only if it is near the fan's bounding box, so a fan with nothing in reach costs one test.
  double near_fan_fraction(mazes::Vec2 a, double c, double s, double length,
                           std::span<const mazes::Vec2> directions) const;
  // The same over every fixture of the maze (used for target occlusion, A4).
  double ray_fraction(mazes::Vec2 a, mazes::Vec2 b) const;

  // The walls near the robot (within reach of its sensors and its next step), as indices in fixture order
  // (segments with the border, boxes, circles), ascending: for tests and diagnostics.
  std::vector<int> nearby_walls() const;
  // Mazes with at most this many wall fixtures (default 128) find the nearby walls by testing each wall's box in
  // Box2D's tree; larger ones query the tree. The walls found are the same either way. Process-wide (tests,
  // benchmarks).
  static int nearby_scan_limit();
  static void set_nearby_scan_limit(int walls);

 private:
  void refresh_nearby();
  // mazes::clearance(maze, p) when it is <= reach (through Box2D's tree, not every wall), some value > reach otherwise.
  double clearance_within(mazes::Vec2 p, double reach) const;
  // Whether the disc collides moving along the arc from `from` for time t. When it does not and it computed chords,
  // *end is the last chord's end, arc_pose(from, v, omega, *end_time); *end_time is left alone otherwise.
  bool sweep_collides(const Pose& from, double v, double omega, double t, Pose* end, double* end_time);

  mazes::Maze maze_;
  RobotSpec spec_;
  mutable std::unique_ptr<mazes::DistanceField> field_;
  std::shared_ptr<const mazes::SharedDistanceField> shared_field_;
  std::unique_ptr<b2World> world_;
  b2Body* walls_ = nullptr;
  b2Body* robot_ = nullptr;
  Pose pose_;
  std::vector<b2Fixture*> nearby_;              // refresh_nearby's query result (kept for its capacity)
  std::vector<RayShape> ray_shapes_;            // one per wall fixture, in fixture order (segments, boxes, circles)
  std::vector<const RayShape*> nearby_shapes_;  // the wall fixtures within reach of the sensors and the next step
  std::vector<const b2Fixture*> swept_near_;    // sweep_collides' fixtures near the swept arc (kept for its capacity)
  std::vector<mazes::Segment> segments_;        // the maze's segments with the border, in fixture order
  // sweep_collides' last turn radius and the longest chord angle it allows (a cache of one acos).
  double piece_rho_ = -1.0, max_piece_ = 0.0;
};

}  // namespace evonav::engine
