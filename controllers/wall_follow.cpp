#include "controllers/wall_follow.hpp"

#include "controllers/baseline_kind.hpp"

#include <algorithm>

namespace evonav::controllers {

namespace {

// The IR and target places mirrored left for right: 0 left <-> 5 right, 1 <-> 4, 2 <-> 3, 6 back-right <-> 7.
constexpr std::array<int, 8> kMirror = {5, 4, 3, 2, 1, 0, 7, 6};

}  // namespace

std::array<GeneBounds, WallFollow::kGenes> WallFollow::bounds() {
  return {{{0.0, 1.0}, {0.05, 0.5}, {0.05, 0.95}, {0.0, 4.0}, {0.01, 1.0}, {0.0, 1.0}, {0.0, 1.0}}};
}

// Tuned on the study set's 20 training mazes and the paper's training maze only (docs/controllers.md).
std::array<double, WallFollow::kGenes> WallFollow::defaults() { return {1.0, 0.5, 0.4, 1.0, 0.3, 0.0, 0.0}; }

WallFollow::WallFollow(std::span<const double> genes)
    : right_(genes[0] >= 0.5),
      speed_(genes[1]),
      setpoint_(genes[2]),
      gain_(genes[3]),
      front_(genes[4]),
      clear_(genes[5]),
      slow_(genes[6]) {}

Wheels WallFollow::act(const Inputs& x) {
  // Read every place as a right-hand follower sees it; a left-hand one sees the mirror image.
  const auto ir = [&](int k) { return x[static_cast<std::size_t>(right_ ? k : kMirror[static_cast<std::size_t>(k)])]; };
  const auto cone = [&](int k) {
    return x[static_cast<std::size_t>(8 + (right_ ? k : kMirror[static_cast<std::size_t>(k)]))];
  };
  double nearest = 0.0;
  for (int k = 0; k < 6; ++k) nearest = std::max(nearest, ir(k));
  const double v = speed_ * (1.0 - slow_ * nearest);
  // a > 0 turns toward the followed side (the right wheel slows), a < 0 away from it; a = +-1 pivots on one wheel.
  const auto steer = [&](double a) {
    a = std::clamp(a, -1.0, 1.0);
    Wheels w{a < 0.0 ? v * (1.0 + a) : v, a > 0.0 ? v * (1.0 - a) : v};
    return right_ ? w : Wheels{w.right, w.left};
  };
  // 1. Toward the nearest seen target (the strongest cone, the two behind left out) when its way is clear.
  int best = -1;
  for (int k = 0; k < 6; ++k) {
    if (cone(k) > 0.0 && (best < 0 || cone(k) > cone(best))) best = k;
  }
  const double ahead = std::max({ir(1), ir(2), ir(3), ir(4)});
  if (best >= 0) {
    if ((best == 2 || best == 3) && ahead < clear_) return steer(0.0);
    if (best == 4 && std::max(ir(4), ir(5)) < clear_) return steer(0.5);
    if (best == 5 && std::max(ir(4), ir(5)) < clear_) return steer(1.0);
    if (best == 1 && std::max(ir(0), ir(1)) < clear_) return steer(-0.5);
    if (best == 0 && std::max(ir(0), ir(1)) < clear_) return steer(-1.0);
  }
  // 2. Something ahead: turn on the spot, away from the followed side; something at the other front quarter only:
  // turn toward the followed side.
  if (std::max({ir(2), ir(3), ir(4)}) >= front_) {
    const double s = speed_ / 2.0;
    return right_ ? Wheels{-s, s} : Wheels{s, -s};
  }
  if (ir(1) >= front_) return steer(0.5);
  // 3. No wall on the followed side: curve toward it.
  if (ir(5) < 0.01 && ir(4) < 0.01) return steer(0.6);
  // 4. Keep the side reading at the setpoint.
  return steer(-gain_ * (ir(5) - setpoint_));
}


std::unique_ptr<ControllerKind> make_wall_follow_kind() {
  return std::make_unique<BaselineKind<WallFollow>>("wall_follow");
}

}  // namespace evonav::controllers
