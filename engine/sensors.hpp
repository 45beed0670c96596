// The robot's 16 sensor values (SPEC 3), read at the current pose.
//
// IR sensor k (x[k], k = 0..7): sits on the rim at body angle phi_k and faces psi_k. It casts ir_rays rays
//   (Box2D ray casts against walls, boxes and discs) spread evenly over ir_span about the facing direction,
//   each ir_range long. d = nearest hit over the fan (ir_range if none); value = 1 - d / ir_range, so 0 means
//   nothing within range and 1 an obstacle at the sensor itself. No noise.
// Target sensor k (x[8 + k]): from the same place and facing, sees present targets within +-target_span/2 of
//   the facing direction and within target_range; value = 1 - d / target_range for the nearest, 0 if none.
//   Walls do not hide targets unless RobotSpec::target_occlusion is set (A4). With target_sensing =
//   global_nearest (A28) only the remaining target nearest to the robot centre is seen, by the cones holding it.
#pragma once

#include "controllers/controller.hpp"
#include "engine/robot.hpp"
#include "engine/targets.hpp"
#include "engine/world.hpp"

#include <array>
#include <vector>

namespace evonav::engine {

class SensorArray {
 public:
  explicit SensorArray(const RobotSpec& spec);

  // Fills x[0..15] for the robot pose of `world` and the present targets of `targets`.
  void read(const World& world, const TargetField& targets, controllers::Inputs& x) const;
  // The two halves of read(): x[0..7] and x[8..15].
  void read_ir(const World& world, controllers::Inputs& x) const;
  void read_targets(const World& world, const TargetField& targets, controllers::Inputs& x) const;

  // IR rays at `pose` as (origin, end) pairs in cm, sensor-major: for drawing the fans.
  std::vector<std::array<mazes::Vec2, 2>> ir_rays(const Pose& pose) const;

 private:
  struct Place {
    mazes::Vec2 rim;                // unit vector of phi_k in the body frame
    mazes::Vec2 facing;             // unit vector of psi_k in the body frame
    std::vector<mazes::Vec2> rays;  // unit ray directions in the body frame
  };
  // The world-frame sensor origins at `pose`, with the heading's (cos, sin).
  struct Frame {
    double c = 1.0, s = 0.0;
    std::array<mazes::Vec2, kSensorPlaces> origin;
  };
  Frame frame(const Pose& pose) const;
  void read_ir(const World& world, const Frame& f, controllers::Inputs& x) const;
  void read_targets(const World& world, const TargetField& targets, const Frame& f, controllers::Inputs& x) const;
  // The default reading (per cone, no occlusion) with every cone at once in vector registers (bit-identical).
  void read_targets_by_lanes(const TargetField& targets, const Frame& f, controllers::Inputs& x) const;
  // A target sensor's value for its nearest seen target at squared distance best2 (infinity: none seen, 0).
  double target_value(double best2) const;

  RobotSpec spec_;
  std::array<Place, kSensorPlaces> places_;
  double cos_half_span2_;  // cos^2 of half the target span
  bool wide_span_;         // target span > 180 degrees: the dot-product test needs the sign branch
};

// The 16 readings of `robot` at `pose` in `maze` with the targets `consumed` gone, as after touching them (what
// `evonav sense` prints and Python's Robot.sense returns). Throws std::invalid_argument for a pose that is not free,
// a target index outside the maze's, or a list that consumes every target (they would all reappear at once).
controllers::Inputs sense_at(const mazes::Maze& maze, const RobotSpec& robot, const Pose& pose,
                             const std::vector<int>& consumed);

}  // namespace evonav::engine
