// The wall_follow baseline: its decisions on sensor vectors set by hand, with the wheel speeds worked out from its
// rule, the mirror image for a left-hand follower, its genes' bounds, and a whole episode in a corridor built by
// hand whose path and touch step follow from the geometry.
#include "controllers/kind.hpp"
#include "controllers/wall_follow.hpp"
#include "engine/episode.hpp"
#include "io/csv.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace evonav;
using controllers::Inputs;
using controllers::WallFollow;
using evonav::testing::arena;

namespace {

// The rule's cases at fixed parameters (not the tuned defaults): speed 0.5, setpoint 0.3, gain 1.5, front 0.1,
// clear 0.05, slow 0.5.
WallFollow follower(double side = 1.0) {
  const std::array<double, WallFollow::kGenes> g = {side, 0.5, 0.3, 1.5, 0.1, 0.05, 0.5};
  return WallFollow(g);
}

void expect_wheels(controllers::Wheels w, double left, double right) {
  EXPECT_NEAR(w.left, left, 1e-12);
  EXPECT_NEAR(w.right, right, 1e-12);
}

}  // namespace

TEST(WallFollow, InTheOpenItCurvesTowardTheFollowedSide) {
  Inputs x{};  // nothing in range, no target: no wall on the right, so curve right: (v, 0.4 v), v = 0.5
  expect_wheels(follower().act(x), 0.5, 0.2);
  expect_wheels(follower(0.0).act(x), 0.2, 0.5);  // the left-hand follower, mirrored
}

TEST(WallFollow, ItKeepsTheSideReadingAtTheSetpoint) {
  Inputs x{};
  x[5] = 0.3;  // the right wall at the setpoint: straight on at v = 0.5 (1 - 0.5 x 0.3) = 0.425
  expect_wheels(follower().act(x), 0.425, 0.425);
  x[5] = 0.5;  // nearer: error 0.2, turn away (left) by 1.5 x 0.2 = 0.3; v = 0.5 (1 - 0.25) = 0.375
  expect_wheels(follower().act(x), 0.375 * 0.7, 0.375);
  x[5] = 0.1;  // farther: error -0.2, turn toward (right) by 0.3; v = 0.5 (1 - 0.05) = 0.475
  expect_wheels(follower().act(x), 0.475, 0.475 * 0.7);
  Inputs l{};
  l[0] = 0.5;  // the left-hand follower sees its wall on sensor 0 and turns away to the right
  expect_wheels(follower(0.0).act(l), 0.375, 0.375 * 0.7);
}

TEST(WallFollow, SomethingAheadTurnsItOnTheSpotAwayFromTheWall) {
  Inputs x{};
  x[2] = 0.2;  // front-left sensor: spin left at half speed
  expect_wheels(follower().act(x), -0.25, 0.25);
  x[2] = 0.0;
  x[4] = 0.15;  // the followed side's front quarter counts too
  expect_wheels(follower().act(x), -0.25, 0.25);
  x[4] = 0.0;
  x[1] = 0.2;  // only the other front quarter: turn toward the followed side, 0.5; v = 0.5 (1 - 0.1) = 0.45
  expect_wheels(follower().act(x), 0.45, 0.45 * 0.5);
}

TEST(WallFollow, ItHeadsForASeenTargetWhenItsWayIsClear) {
  Inputs x{};
  x[10] = 0.6;  // a target ahead, nothing in IR range: straight on at full speed
  expect_wheels(follower().act(x), 0.5, 0.5);
  x[8] = 0.8;  // a nearer target to the left, its way clear: pivot left on the left wheel
  expect_wheels(follower().act(x), 0.0, 0.5);
  x[0] = 0.2;  // the left blocked: the nearest target is not taken; the one ahead is not the nearest, so follow
  // the wall: no right wall, curve right at v = 0.5 (1 - 0.1) = 0.45
  expect_wheels(follower().act(x), 0.45, 0.45 * 0.4);
  Inputs y{};
  y[10] = 0.6;
  y[2] = 0.2;  // the target ahead behind an obstacle: turn away from it on the spot
  expect_wheels(follower().act(y), -0.25, 0.25);
}

TEST(WallFollow, ItsGenesAreItsParametersWithinBounds) {
  const auto& kind = controllers::KindRegistry::instance().get("wall_follow");
  const controllers::ControllerParams p;
  EXPECT_EQ(kind.gene_count(p), 7);
  const auto b = kind.bounds(p);
  const auto d = WallFollow::defaults();
  for (std::size_t i = 0; i < d.size(); ++i) {
    EXPECT_GE(d[i], b[i].lo) << i;
    EXPECT_LE(d[i], b[i].hi) << i;
  }
  EXPECT_FALSE(kind.learns());
  EXPECT_THROW(kind.build(std::vector<double>{1.0, 0.5}, p), std::invalid_argument);
}

TEST(WallFollow, DownACorridorItDrivesStraightToTheTargetUntilTheFrontBlindSpot) {
  // A corridor 20 cm wide (walls y = 20 and y = 40 from x = 10 to 90) with a target at (80, 30). From (20, 30)
  // heading along it the walls stay beyond IR range (the side sensors sit 2.55 cm off the axis, 7.45 cm from a
  // wall; the 45-degree ones meet it 11.5 cm away), and the target is in the two front cones: straight on at
  // 2.5 cm a step. The front cones sit at (2.68, +-0.62) facing +-10 degrees with +-15 degrees of view, so a target
  // on the axis nearer than 0.62 / tan 5deg + 2.68 = 9.77 cm is in neither: after step 21 (x = 72.5, 7.5 cm away)
  // the robot sees no target and no wall, so step 22 curves right to look for one (0.5, 0.2); it still touches
  // the target.
  const auto maze = arena(100, 60, {{{10, 20}, {90, 20}}, {{10, 40}, {90, 40}}}, {{80, 30}});
  auto c = follower();
  engine::EpisodeOptions o;
  o.max_steps = 100;
  o.stop_on_touch = true;
  o.record = true;
  const auto r = engine::run_episode(maze, {}, {20, 30, 0}, c, o);
  for (int j = 1; j <= 21; ++j) {
    EXPECT_NEAR(r.trajectory[static_cast<std::size_t>(j)].pose.x, 20 + 2.5 * j, 1e-9) << j;
    EXPECT_NEAR(r.trajectory[static_cast<std::size_t>(j)].pose.y, 30.0, 1e-9) << j;
  }
  EXPECT_GT(r.trajectory[21].inputs[10], 0.0);  // step 21 acted on a seen target (10 cm away)...
  EXPECT_EQ(r.trajectory[22].inputs[10], 0.0);  // ...step 22 on none (7.5 cm away, in the blind spot)
  EXPECT_EQ(r.trajectory[22].inputs[11], 0.0);
  EXPECT_NEAR(r.trajectory[22].wheel_left, 0.5, 1e-12);
  EXPECT_NEAR(r.trajectory[22].wheel_right, 0.2, 1e-12);
  EXPECT_EQ(r.end, engine::EndReason::reached);
  EXPECT_LE(r.first_touch_step, 30);
}

TEST(WallFollow, TestRunsABaselineAloneAtItsBuiltInParameters) {
  // `test --baseline wall_follow` without genomes: the baseline's trials, named in the kind column, in the paper's
  // training maze from its 4 starts; a kind whose genes must be evolved is no baseline.
  const auto out = ::testing::TempDir() + "evonav_baseline";
  std::filesystem::remove_all(out);
  const auto r = evonav::testing::run_evonav("test --baseline wall_follow --maze " +
                                             evonav::testing::source("mazes/training.json") + " --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto trials = evonav::io::read_csv(out + "/trials.csv");
  ASSERT_EQ(trials.rows(), 4u);
  for (std::size_t i = 0; i < trials.rows(); ++i) {
    EXPECT_EQ(trials.cell(i, trials.column("kind")), "wall_follow");
    EXPECT_EQ(trials.cell(i, trials.column("genome")), "baseline:wall_follow");
  }
  const auto bad = evonav::testing::run_evonav("test --baseline ffnc --maze " +
                                               evonav::testing::source("mazes/training.json") + " --out " + out + "2");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--baseline ffnc: not a baseline (baselines: bug, wall_follow)"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(out + "2"));
}
