// The bug baseline: its two modes and the switches between them on sensor vectors set by hand, the state reset at
// each episode, and its genes' bounds.
#include "controllers/bug.hpp"

#include <gtest/gtest.h>

using namespace evonav;
using controllers::Bug;
using controllers::Inputs;

namespace {

// side right, speed 0.5, setpoint 0.3, gain 1.5, front 0.1, margin 0.05
Bug bug() {
  const std::array<double, Bug::kGenes> g = {1.0, 0.5, 0.3, 1.5, 0.1, 0.05};
  return Bug(g);
}

void expect_wheels(controllers::Wheels w, double left, double right) {
  EXPECT_NEAR(w.left, left, 1e-12);
  EXPECT_NEAR(w.right, right, 1e-12);
}

}  // namespace

TEST(Bug, ItHeadsForTheTargetUntilSomethingIsAhead) {
  auto b = bug();
  b.begin_episode(false);
  Inputs x{};
  x[10] = 0.4;  // the target ahead: straight on
  expect_wheels(b.act(x), 0.5, 0.5);
  x[10] = 0.0;
  x[8] = 0.4;  // to the left: pivot left
  expect_wheels(b.act(x), 0.0, 0.5);
  x[8] = 0.0;
  x[12] = 0.4;  // front-right: turn right
  expect_wheels(b.act(x), 0.5, 0.25);
  x[12] = 0.0;
  x[14] = 0.4;  // behind: turn round on the spot
  expect_wheels(b.act(x), -0.25, 0.25);
  EXPECT_FALSE(b.following());
}

TEST(Bug, AWallAheadMakesItFollowTheWallUntilTheTargetSeemsNearerAndTheWayIsClear) {
  auto b = bug();
  b.begin_episode(false);
  Inputs x{};
  x[10] = 0.4;
  x[2] = 0.2;  // something ahead: it remembers 0.4 and follows the wall (wall_follow turns on the spot, left)
  expect_wheels(b.act(x), -0.25, 0.25);
  EXPECT_TRUE(b.following());
  x[2] = 0.0;
  x[5] = 0.3;  // along the wall at the setpoint, the target no nearer (0.42 < 0.4 + 0.05): straight on by the wall
  x[10] = 0.42;
  expect_wheels(b.act(x), 0.5, 0.5);
  EXPECT_TRUE(b.following());
  x[10] = 0.46;  // nearer than at the hit by more than the margin, the way ahead clear: back to the target
  expect_wheels(b.act(x), 0.5, 0.5);
  EXPECT_FALSE(b.following());
  // A new episode forgets the hit.
  x[2] = 0.2;
  b.act(x);
  EXPECT_TRUE(b.following());
  b.begin_episode(false);
  EXPECT_FALSE(b.following());
}

TEST(Bug, ItsGenesAreItsParametersWithinBounds) {
  const auto& kind = controllers::KindRegistry::instance().get("bug");
  const controllers::ControllerParams p;
  EXPECT_EQ(kind.gene_count(p), Bug::kGenes);
  const auto bounds = kind.bounds(p);
  const auto d = kind.default_genes(p);
  ASSERT_EQ(d.size(), bounds.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_GE(d[i], bounds[i].lo) << i;
    EXPECT_LE(d[i], bounds[i].hi) << i;
  }
  EXPECT_THROW(kind.build(std::vector<double>{1.0}, p), std::invalid_argument);
}
