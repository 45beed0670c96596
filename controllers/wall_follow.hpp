// wall_follow: a hand-designed reactive baseline with the same 16 readings as the evolved kinds. It follows the wall
// on one side (the right by default), turns away from what is ahead, turns toward a seen target when the target's
// direction is clear of IR readings, and slows as the IR readings rise. It keeps no state.
//
// Its parameters are its genes (so that a genome file of kind wall_follow holds other values, and evolution can tune
// them), within these bounds:
//   0 side      [0, 1]      the wall followed: the right at 0.5 or more, else the left
//   1 speed     [0.05, 0.5] forward wheel speed (rad/s) in the open
//   2 setpoint  [0.05, 0.95] the side IR reading it keeps (1 - distance / ir_range)
//   3 gain      [0, 4]      how hard it turns per unit of the side reading's error
//   4 front     [0.01, 1]   a front IR reading at least this turns it away on the spot
//   5 clear     [0, 1]      a target's direction is clear when the IR readings there are below this
//   6 slow      [0, 1]      the speed falls by this share of the largest IR reading
// The rule of a step, in order (x[0..7] IR from the left side round to the back, x[8..15] the target cones):
//   1. the nearest seen target lies ahead or to one side and the IR readings that way are below `clear`: drive
//      toward it (straight ahead, or turning at full gain to that side);
//   2. something ahead (a front reading, or the followed side's front-quarter one, at least `front`): turn on the
//      spot away from the followed side; something at the other front quarter only: turn toward the followed side;
//   3. no wall on the followed side (its two readings below 0.01): curve toward that side to find one;
//   4. else keep the side reading at `setpoint`: turn away when nearer, toward it when farther, by gain x error.
#pragma once

#include "controllers/kind.hpp"

#include <array>

namespace evonav::controllers {

class WallFollow final : public Controller {
 public:
  static constexpr int kGenes = 7;
  // The built-in parameters (`test --baseline wall_follow` and a genome without genes).
  static std::array<double, kGenes> defaults();
  static std::array<GeneBounds, kGenes> bounds();  // the table above

  explicit WallFollow(std::span<const double> genes);
  Wheels act(const Inputs& x) override;

 private:
  bool right_;
  double speed_, setpoint_, gain_, front_, clear_, slow_;
};

std::unique_ptr<ControllerKind> make_wall_follow_kind();

}  // namespace evonav::controllers
