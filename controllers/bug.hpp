// bug: a baseline with the same readings and a little state, after the leave rule of the Bug algorithms (Lumelsky &
// Stepanov 1987; LaValle, Planning Algorithms 12.3) adapted to what the robot senses. It has two modes:
//   go:     head for the strongest target cone (straight on for the front cones, turning for the others); on
//           something ahead (a front reading at least `front`) it remembers how near the target seemed then (the
//           strongest cone reading, 1 - distance / target_range) and starts following the wall;
//   follow: wall_follow's rule on the followed side (its parameters are genes 0-4 here too), until the target seems
//           nearer than at the hit by `margin` and its way ahead is clear (the front readings below `front`): then
//           back to go.
// Its state is the mode and the remembered reading, both computed from its own readings; it never reads the maze
// or its pose. The state resets at every episode. Genes (their bounds):
//   0-4 side, speed, setpoint, gain, front as wall_follow's; 5 margin [0, 0.5].
#pragma once

#include "controllers/wall_follow.hpp"

namespace evonav::controllers {

class Bug final : public Controller {
 public:
  static constexpr int kGenes = 6;
  static std::array<double, kGenes> defaults();
  static std::array<GeneBounds, kGenes> bounds();  // the table above

  explicit Bug(std::span<const double> genes);
  void begin_episode(bool) override {
    following_ = false;
    hit_ = 0.0;
  }
  Wheels act(const Inputs& x) override;
  bool following() const { return following_; }

 private:
  WallFollow follow_;
  bool right_;
  double speed_, front_, margin_;
  bool following_ = false;
  double hit_ = 0.0;  // the strongest target reading when it met the wall
};

std::unique_ptr<ControllerKind> make_bug_kind();

}  // namespace evonav::controllers
