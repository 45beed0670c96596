#include "controllers/bug.hpp"

#include <algorithm>
#include <stdexcept>

namespace evonav::controllers {

namespace {

constexpr std::array<GeneBounds, Bug::kGenes> kBugBounds = {
    {{0.0, 1.0}, {0.05, 0.5}, {0.05, 0.95}, {0.0, 4.0}, {0.01, 1.0}, {0.0, 0.5}}};

std::array<double, WallFollow::kGenes> follower_genes(std::span<const double> g) {
  return {g[0], g[1], g[2], g[3], g[4], 0.0, 0.0};  // never turning to targets, never slowing: bug's own rule does
}

}  // namespace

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

namespace {

class BugKind final : public ControllerKind {
 public:
  std::string name() const override { return "bug"; }
  int gene_count(const ControllerParams&) const override { return Bug::kGenes; }
  std::vector<GeneBounds> bounds(const ControllerParams&) const override {
    return {kBugBounds.begin(), kBugBounds.end()};
  }
  std::unique_ptr<Controller> build(std::span<const double> genes, const ControllerParams&) const override {
    if (genes.size() != Bug::kGenes) throw std::invalid_argument("bug: expected " + std::to_string(Bug::kGenes) + " genes");
    return std::make_unique<Bug>(genes);
  }
  std::vector<double> default_genes(const ControllerParams&) const override {
    const auto d = Bug::defaults();
    return {d.begin(), d.end()};
  }
  void check(const ControllerParams&) const override {}
  ControllerParams used_params(const ControllerParams&) const override { return {}; }
};

}  // namespace

std::unique_ptr<ControllerKind> make_bug_kind() { return std::make_unique<BugKind>(); }

}  // namespace evonav::controllers
