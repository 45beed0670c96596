#include "controllers/bug.hpp"

#include "controllers/baseline_kind.hpp"

#include <algorithm>

namespace evonav::controllers {

namespace {

std::array<double, WallFollow::kGenes> follower_genes(std::span<const double> g) {
  return {g[0], g[1], g[2], g[3], g[4], 0.0, 0.0};  // never turning to targets, never slowing: bug's own rule does
}

}  // namespace

std::array<GeneBounds, Bug::kGenes> Bug::bounds() {
  const auto w = WallFollow::bounds();  // genes 0-4 are wall_follow's
  return {w[0], w[1], w[2], w[3], w[4], GeneBounds{0.0, 0.5}};
}

// Tuned on the study set's 20 training mazes and the paper's training maze only (docs/controllers.md).
std::array<double, Bug::kGenes> Bug::defaults() { return {1.0, 0.5, 0.2, 1.0, 0.3, 0.2}; }

Bug::Bug(std::span<const double> genes)
    : follow_(follower_genes(genes)), right_(genes[0] >= 0.5), speed_(genes[1]), front_(genes[4]), margin_(genes[5]) {}

Wheels Bug::act(const Inputs& x) {
  int best = -1;  // the strongest target cone
  for (int k = 0; k < 8; ++k) {
    if (x[static_cast<std::size_t>(8 + k)] > 0.0 && (best < 0 || x[static_cast<std::size_t>(8 + k)] > x[static_cast<std::size_t>(8 + best)]))
      best = k;
  }
  const double seen = best < 0 ? 0.0 : x[static_cast<std::size_t>(8 + best)];
  const double ahead = std::max({x[1], x[2], x[3], x[4]});
  if (following_ && seen > hit_ + margin_ && ahead < front_ && best >= 1 && best <= 4) following_ = false;
  if (!following_ && ahead >= front_) {
    following_ = true;
    hit_ = seen;
  }
  if (following_) return follow_.act(x);
  const double s = speed_;
  switch (best) {
    case 0: return {0.0, s};  // target to the left: pivot left
    case 1: return {0.5 * s, s};
    case 4: return {s, 0.5 * s};
    case 5: return {s, 0.0};
    case 6:
    case 7: return right_ ? Wheels{-s / 2, s / 2} : Wheels{s / 2, -s / 2};  // behind: turn round
    default: return {s, s};  // ahead, or none seen (out of range, or in the front blind spot)
  }
}


std::unique_ptr<ControllerKind> make_bug_kind() { return std::make_unique<BaselineKind<Bug>>("bug"); }

}  // namespace evonav::controllers
