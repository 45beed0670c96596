// Episodes: scoring on scripted motions computed by hand (SPEC 4), end reasons, learning hook,
// independence of worlds across threads.
#include "engine/episode.hpp"
#include "engine/world.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <cmath>

using namespace evonav;
using engine::Pose;
using evonav::testing::arena;
using evonav::testing::kDeg;

namespace {

// Replays a script of wheel commands and records what the engine asked.
class Scripted final : public controllers::Controller {
 public:
  explicit Scripted(std::vector<controllers::Wheels> script) : script_(std::move(script)) {}
  void begin_episode(bool learning) override {
    began_learning = learning;
    i_ = 0;
    learn_steps.clear();
  }
  controllers::Wheels act(const controllers::Inputs&) override {
    const auto w = script_[std::min(i_, script_.size() - 1)];
    ++i_;
    return w;
  }
  void learn(const controllers::Inputs&, int step) override { learn_steps.push_back(step); }
  int last_class() const override { return static_cast<int>(i_ % 3); }
  int classes() const override { return classes_; }
  double last_distance() const override { return 0.25 * static_cast<double>(i_); }
  int classes_ = 0;
  bool began_learning = false;
  std::vector<int> learn_steps;

 private:
  std::vector<controllers::Wheels> script_;
  std::size_t i_ = 0;
};

}  // namespace

TEST(Episode, StraightRunPastOneTargetScoresByHand) {
  // Full speed along y = 50 from x = 20 toward a target at (100, 50), far from every wall.
  const auto maze = arena(300, 100, {}, {{100, 50}});
  controllers::ConstantController c(0.5, 0.5);
  engine::EpisodeOptions o;
  o.max_steps = 40;
  o.record = true;
  o.conduct = true;
  const auto r = engine::run_episode(maze, {}, {20, 50, 0}, c, o);
  ASSERT_EQ(r.end, engine::EndReason::budget);
  ASSERT_EQ(r.steps, 40);
  double f2 = 0;
  for (int j = 1; j <= 40; ++j) {
    const double d = std::abs(100 - (20 + 2.5 * j));
    // Step 31 (d = 2.5 <= R) touches; the lone target reappears at once, unarmed until the robot is
    // farther than R (A6), so steps 32 and 33 (d = 0, 2.5) score 1 / (1 + d) like every other step.
    const double term = j == 31 ? 50.0 : 1 / (1 + d);
    f2 += term;
    EXPECT_NEAR(r.trajectory[j].f2_term, term, 1e-12) << j;
    EXPECT_DOUBLE_EQ(r.trajectory[j].f1_term, 1.0) << j;  // V = 1, dv = 0, I = 0
  }
  EXPECT_EQ(r.touched, std::vector<int>{0});
  EXPECT_EQ(r.first_touch_step, 31);
  EXPECT_TRUE(r.trajectory[31].reappeared);
  EXPECT_DOUBLE_EQ(r.f1, 1.0);
  EXPECT_NEAR(r.f2, f2 / 40, 1e-12);
  EXPECT_NEAR(r.path_length, 100.0, 1e-12);
  // The layout-free conduct: no wall within IR range (the nearest is 50 cm away); the F2 term rises at steps 2 to
  // 31 (d falls, then the touch's H), and falls after.
  EXPECT_EQ(r.near_wall_steps, 0);
  EXPECT_EQ(r.closing_steps, 30);
}

TEST(Episode, TurningAndSpinningF1Terms) {
  const auto maze = arena(300, 300, {}, {{290, 290}});
  Scripted c({{0.5, 0.3}, {-0.5, 0.5}, {-0.5, -0.5}, {0.2, 0.0}});
  engine::EpisodeOptions o;
  o.max_steps = 4;
  o.record = true;
  const auto r = engine::run_episode(maze, {}, {150, 150, 0}, c, o);
  EXPECT_NEAR(r.trajectory[1].f1_term, 0.8 * (1 - std::sqrt(0.2)), 1e-15);
  EXPECT_EQ(r.trajectory[2].f1_term, 0.0);           // spin in place: V = 0
  EXPECT_NEAR(r.trajectory[3].f1_term, 1.0, 1e-15);  // full speed backwards: V = |-1| = 1
  EXPECT_NEAR(r.trajectory[4].f1_term, 0.2 * (1 - std::sqrt(0.2)), 1e-15);
  EXPECT_NEAR(r.f1, (0.8 * (1 - std::sqrt(0.2)) + 1.0 + 0.2 * (1 - std::sqrt(0.2))) / 4, 1e-15);
}

TEST(Episode, ApproachingAWallTermsAndCollisionScoreNothing) {
  // Toward the right border x = 100 from x = 80 along y = 50. Sensors 2 and 3 (phi = +-13 deg, psi = +-10 deg)
  // see the wall first: nearest ray at 7 deg from the normal, d = (100 - ox) / cos 7deg.
  const auto maze = arena(100, 100, {}, {{10, 90}});
  controllers::ConstantController c(0.5, 0.5);
  engine::EpisodeOptions o;
  o.record = true;
  o.conduct = true;
  const auto r = engine::run_episode(maze, {}, {80, 50, 0}, c, o);
  // Contact when x > 97.25: step 7 (95 -> 97.5) collides.
  ASSERT_EQ(r.end, engine::EndReason::collision);
  ASSERT_EQ(r.steps, 7);
  double f1 = 0;
  for (int j = 1; j <= 6; ++j) {
    const double x_before = 80 + 2.5 * (j - 1);
    const double ox = x_before + 2.75 * std::cos(13 * kDeg);
    const double d = (100 - ox) / std::cos(7 * kDeg);
    const double front = d < 5 ? 1 - d / 5 : 0.0;
    // The side sensors 1 and 4 (phi 43, psi 45 -> nearest ray 42 deg) can be nearer still.
    const double ox1 = x_before + 2.75 * std::cos(43 * kDeg);
    const double d1 = (100 - ox1) / std::cos(42 * kDeg);
    const double side = d1 < 5 ? 1 - d1 / 5 : 0.0;
    const double I = std::max(front, side);
    EXPECT_NEAR(r.trajectory[j].f1_term, 1 - I, 2e-6) << j;
    f1 += 1 - I;
  }
  EXPECT_EQ(r.trajectory[7].f1_term, 0.0);
  EXPECT_EQ(r.trajectory[7].f2_term, 0.0);
  EXPECT_TRUE(r.trajectory[7].collided);
  EXPECT_NEAR(r.f1, f1 / 200, 1e-8);
  // Near a wall on the steps whose readings (before the move) reach kNearWallReading; never closing on the target
  // behind (the straight line to (10, 90) grows every step).
  int near = 0;
  for (int j = 1; j <= 7; ++j) {
    const double x_before = 80 + 2.5 * (j - 1);
    const double d = (100 - (x_before + 2.75 * std::cos(13 * kDeg))) / std::cos(7 * kDeg);
    const double d1 = (100 - (x_before + 2.75 * std::cos(43 * kDeg))) / std::cos(42 * kDeg);
    const double I = std::max(d < 5 ? 1 - d / 5 : 0.0, d1 < 5 ? 1 - d1 / 5 : 0.0);
    near += I >= engine::kNearWallReading ? 1 : 0;
  }
  EXPECT_GE(near, 1);  // the case holds steps of both kinds
  EXPECT_LT(near, 7);
  EXPECT_EQ(r.near_wall_steps, near);
  EXPECT_EQ(r.closing_steps, 0);
}

TEST(Episode, StopOnTouchEndsReached) {
  const auto maze = arena(300, 100, {}, {{100, 50}});
  controllers::ConstantController c(0.5, 0.5);
  engine::EpisodeOptions o;
  o.max_steps = 500;
  o.stop_on_touch = true;
  const auto r = engine::run_episode(maze, {}, {20, 50, 0}, c, o);
  EXPECT_EQ(r.end, engine::EndReason::reached);
  EXPECT_EQ(r.steps, 31);
  EXPECT_EQ(r.first_touch_step, 31);
}

TEST(Episode, LearningHookGetsEveryStepOnlyWhenLearning) {
  const auto maze = arena(300, 300, {}, {{290, 290}});
  Scripted c({{0.1, 0.1}});
  engine::EpisodeOptions o;
  o.max_steps = 5;
  o.record = true;
  engine::run_episode(maze, {}, {150, 150, 0}, c, o);
  EXPECT_FALSE(c.began_learning);
  EXPECT_TRUE(c.learn_steps.empty());
  o.learn = true;
  const auto r = engine::run_episode(maze, {}, {150, 150, 0}, c, o);
  EXPECT_TRUE(c.began_learning);
  EXPECT_EQ(c.learn_steps, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(r.trajectory[1].controller_class, 1);  // recorded from last_class()
  EXPECT_EQ(r.trajectory[2].controller_class, 2);
}

TEST(Episode, RejectsStartTouchingAWall) {
  const auto maze = arena(300, 300);
  controllers::ConstantController c(0.5, 0.5);
  EXPECT_THROW(engine::run_episode(maze, {}, {1, 150, 0}, c, {}), std::invalid_argument);
}

namespace {

std::vector<double> signature(const engine::EpisodeResult& r) {
  std::vector<double> s = {r.f1,           r.f2,           static_cast<double>(r.steps),
                           r.final_pose.x, r.final_pose.y, r.final_pose.heading};
  return s;
}

engine::EpisodeResult curvy(engine::World& w, int i) {
  controllers::ConstantController c(0.5, 0.5 - 0.01 * (i % 50));
  engine::EpisodeOptions o;
  const auto& s = w.maze().starts[i % 4];
  return engine::run_episode(w, {s.position.x, s.position.y, s.heading}, c, o);
}

}  // namespace

TEST(Episode, ReusedWorldGivesTheSameBitsAsAFreshOne) {
  const auto maze = mazes::load_maze(evonav::testing::source("mazes/training.json"));
  engine::World reused(maze, {});
  for (int i = 0; i < 60; ++i) {
    const auto a = curvy(reused, i);
    engine::World fresh(maze, {});
    const auto b = curvy(fresh, i);
    EXPECT_EQ(signature(a), signature(b)) << i;
  }
}

TEST(Episode, WorldsOnManyThreadsAreIndependent) {
  const auto maze = mazes::load_maze(evonav::testing::source("mazes/training.json"));
  const int n = 200;
  std::vector<std::vector<double>> serial(n), parallel(n);
  for (int i = 0; i < n; ++i) {
    engine::World w(maze, {});
    serial[i] = signature(curvy(w, i));
  }
  tbb::parallel_for(0, n, [&](int i) {
    engine::World w(maze, {});
    parallel[i] = signature(curvy(w, i));
  });
  EXPECT_EQ(serial, parallel);
  // and they are not all the same episode
  EXPECT_NE(serial[0], serial[7]);
}

TEST(Episode, ClusteringDiagnosticsCountAScriptedEpisode) {
  // The scripted controller's class after its k-th act() is k % 3 (k = 1..40) with distance 0.25 k, over
  // 5 classes: classes 1, 2, 0 win 14, 13, 13 steps; classes 3, 4 none.
  const auto maze = arena(400, 100, {}, {{390, 90}});
  Scripted c({{0.5, 0.5}});
  c.classes_ = 5;
  engine::EpisodeOptions o;
  o.max_steps = 40;
  const auto r = engine::run_episode(maze, {}, {20, 50, 0}, c, o);
  ASSERT_EQ(r.steps, 40);
  EXPECT_EQ(r.class_steps, (std::vector<int>{13, 14, 13, 0, 0}));
  double mean = 0;
  for (int k = 1; k <= 40; ++k) mean += 0.25 * k / 40;
  EXPECT_DOUBLE_EQ(r.quantisation_error, mean);
  const auto s = engine::cluster_stats(r);
  EXPECT_TRUE(s.valid);
  EXPECT_EQ(s.used, 3);
  EXPECT_EQ(s.used_5pct, 3);
  EXPECT_EQ(s.dead, 2);
  EXPECT_DOUBLE_EQ(s.top_share, 14.0 / 40);
  // The 5% rule: 1 step of 40 (2.5%) is used but not counted at 5%; 2 of 40 (exactly 5%) counts.
  engine::EpisodeResult e;
  e.class_steps = {37, 1, 2};
  const auto t = engine::cluster_stats(e);
  EXPECT_EQ(t.used, 3);
  EXPECT_EQ(t.used_5pct, 2);
  EXPECT_EQ(t.dead, 0);
  // A controller without classes has no figures.
  controllers::ConstantController plain(0.5, 0.5);
  EXPECT_FALSE(engine::cluster_stats(engine::run_episode(maze, {}, {20, 50, 0}, plain, o)).valid);
}

TEST(Episode, OnContactStopKeepsThePoseAndCountsTheStep) {
  // Straight at the right border from x = 95: the first step (to 97.5 > 97.25) is blocked. With `stop` the
  // robot stays at its start pose for every step, each step counts and scores nothing, and the budget ends it.
  const auto maze = arena(100, 100, {}, {{10, 90}});
  controllers::ConstantController c(0.5, 0.5);
  engine::EpisodeOptions o;
  o.max_steps = 12;
  o.record = true;
  o.on_contact = engine::OnContact::stop;
  const auto r = engine::run_episode(maze, {}, {95, 50, 0}, c, o);
  EXPECT_EQ(r.end, engine::EndReason::budget);
  EXPECT_EQ(r.steps, 12);
  EXPECT_EQ(r.contacts, 12);
  EXPECT_EQ(r.f1, 0.0);
  EXPECT_EQ(r.f2, 0.0);
  ASSERT_EQ(r.trajectory.size(), 13u);
  for (const auto& s : r.trajectory) {
    EXPECT_EQ(s.pose.x, 95.0);
    EXPECT_EQ(s.pose.y, 50.0);
    EXPECT_EQ(s.pose.heading, 0.0);
  }
  EXPECT_TRUE(r.trajectory[1].collided);
  // The same approach with `end` stops at the first step.
  o.on_contact = engine::OnContact::end;
  const auto e = engine::run_episode(maze, {}, {95, 50, 0}, c, o);
  EXPECT_EQ(e.end, engine::EndReason::collision);
  EXPECT_EQ(e.steps, 1);
}

TEST(Episode, OnContactStopLetsATurnFreeTheRobot) {
  // Blocked for 2 steps, then the script turns on the spot and drives away: the episode continues normally.
  const auto maze = arena(100, 100, {}, {{10, 90}});
  Scripted c({{0.5, 0.5}, {0.5, 0.5}, {-0.5, 0.5}, {-0.5, 0.5}, {-0.5, 0.5}, {-0.5, 0.5}, {0.5, 0.5}});
  engine::EpisodeOptions o;
  o.max_steps = 8;
  o.on_contact = engine::OnContact::stop;
  const auto r = engine::run_episode(maze, {}, {95, 50, 0}, c, o);
  EXPECT_EQ(r.contacts, 2);
  EXPECT_EQ(r.steps, 8);
  EXPECT_LT(r.final_pose.x, 95.0);
}

TEST(Episode, TouchRadiusIsTheRobotSpecs) {
  // A target 4 cm to the side of a straight run: untouched with R = 2.75, touched with touch_radius 4.5.
  const auto maze = arena(300, 100, {}, {{60, 54}});
  controllers::ConstantController c(0.5, 0.5);
  engine::EpisodeOptions o;
  o.max_steps = 30;
  EXPECT_TRUE(engine::run_episode(maze, {}, {20, 50, 0}, c, o).touched.empty());
  engine::RobotSpec wide;
  wide.touch_radius = 4.5;
  const auto r = engine::run_episode(maze, wide, {20, 50, 0}, c, o);
  ASSERT_FALSE(r.touched.empty());
  EXPECT_EQ(r.first_touch_step, 16);  // x = 20 + 2.5 j = 60 at j = 16 (d = 4); at j = 15, d = hypot(2.5, 4) > 4.5
}

TEST(Episode, LearningStepsCarryTheLifetimeOffset) {
  const auto maze = arena(300, 100, {}, {{290, 90}});
  Scripted c({{0.5, 0.5}});
  engine::EpisodeOptions o;
  o.max_steps = 5;
  o.learn = true;
  o.learn_step_offset = 200;
  engine::run_episode(maze, {}, {20, 50, 0}, c, o);
  EXPECT_EQ(c.learn_steps, (std::vector<int>{200, 201, 202, 203, 204}));
}

TEST(Episode, RampMotorApproachesTheCommandByTheBoundEachStep) {
  // A30 ramp, bound 0.2 rad/s per step: from rest, full forward reaches 0.5 at step 3 (0.2, 0.4, 0.5); the reverse
  // command then needs 5 steps (0.3, 0.1, -0.1, -0.3, -0.5). The centre moves wheel_radius * w * dt per step.
  auto spec = engine::RobotSpec{};
  spec.motor = engine::MotorModel::ramp;
  spec.motor_max_change = 0.2;
  const auto maze = arena(400, 100);
  std::vector<controllers::Wheels> script(3, {0.5, 0.5});
  script.resize(8, {-0.5, -0.5});
  Scripted c(script);
  engine::EpisodeOptions o;
  o.max_steps = 8;
  o.record = true;
  const auto r = engine::run_episode(maze, spec, {200, 50, 0}, c, o);
  const double expected[] = {0.2, 0.4, 0.5, 0.3, 0.1, -0.1, -0.3, -0.5};
  double x = 200;
  for (int j = 1; j <= 8; ++j) {
    EXPECT_NEAR(r.trajectory[j].wheel_left, expected[j - 1], 1e-12) << "step " << j;
    EXPECT_NEAR(r.trajectory[j].wheel_right, expected[j - 1], 1e-12) << "step " << j;
    x += spec.wheel_radius * expected[j - 1] * spec.dt;
    EXPECT_NEAR(r.trajectory[j].pose.x, x, 1e-6) << "step " << j;
  }
}

TEST(Episode, InstantMotorFollowsEveryCommandAtOnce) {
  const auto maze = arena(400, 100);
  Scripted c({{0.5, 0.5}, {-0.5, -0.5}});
  engine::EpisodeOptions o;
  o.max_steps = 2;
  o.record = true;
  const auto r = engine::run_episode(maze, {}, {200, 50, 0}, c, o);
  EXPECT_EQ(r.trajectory[1].wheel_left, 0.5);
  EXPECT_EQ(r.trajectory[2].wheel_left, -0.5);
  EXPECT_NEAR(r.trajectory[2].pose.x, 200.0, 1e-6);  // shuttled back to the start
}

TEST(Episode, ForwardF1SpeedScoresReversingNothing) {
  // Far from walls (I = 0) and straight (dv = 0): f1 = |wL + wR| / (2 max_wheel) = 1 per step with abs; with
  // forward, the backward steps score 0. Two forward and two backward steps of 4: F1 = 4/4 and 2/4.
  const auto maze = arena(400, 100);
  const std::vector<controllers::Wheels> script = {{0.5, 0.5}, {-0.5, -0.5}, {0.5, 0.5}, {-0.5, -0.5}};
  engine::EpisodeOptions o;
  o.max_steps = 4;
  Scripted a(script), b(script);
  EXPECT_NEAR(engine::run_episode(maze, {}, {200, 50, 0}, a, o).f1, 1.0, 1e-12);
  o.f1_speed = engine::F1Speed::forward;
  EXPECT_NEAR(engine::run_episode(maze, {}, {200, 50, 0}, b, o).f1, 0.5, 1e-12);
  EXPECT_THROW(engine::f1_speed_from_string("backward"), std::invalid_argument);
}

namespace {

// n noisy readings at one pose (each sense() draws anew), with the noiseless reading beside them.
struct NoisySensing {
  controllers::Inputs clean{};
  std::vector<controllers::Inputs> reads;
};
NoisySensing sense_noisy(const engine::RobotSpec& spec, int n, std::uint64_t seed) {
  // A wall 2 cm ahead of the front sensors' rim, a target 50 cm ahead.
  const auto maze = arena(300, 300, {{{152, 100}, {152, 200}}}, {{200, 150}});
  engine::World world(maze, spec);
  NoisySensing out;
  engine::World clean_world(maze, engine::RobotSpec{});
  engine::EpisodeOptions o;
  engine::EpisodeStepper clean(clean_world, o);
  clean.reset({150 - spec.radius, 150, 0});
  out.clean = clean.sense();
  o.noise_seed = seed;
  engine::EpisodeStepper noisy(world, o);
  noisy.reset({150 - spec.radius, 150, 0});
  for (int i = 0; i < n; ++i) out.reads.push_back(noisy.sense());
  return out;
}

double mean_of(const std::vector<controllers::Inputs>& reads, int k) {
  double s = 0;
  for (const auto& x : reads) s += x[k];
  return s / static_cast<double>(reads.size());
}

double sd_of(const std::vector<controllers::Inputs>& reads, int k) {
  const double m = mean_of(reads, k);
  double s = 0;
  for (const auto& x : reads) s += (x[k] - m) * (x[k] - m);
  return std::sqrt(s / static_cast<double>(reads.size()));
}

}  // namespace

TEST(Episode, SensorNoiseHasTheSpecsSpreadAndIsClippedAtZero) {
  engine::RobotSpec spec;
  spec.ir_noise_sd = 0.02;
  spec.target_noise_sd = 0.05;
  const int n = 100000;
  const auto s = sense_noisy(spec, n, 7);
  // Sensors 2 and 3 face the wall (readings well inside (0, 1)); sensor 0 faces sideways and reads 0.
  ASSERT_GT(s.clean[2], 0.2);
  ASSERT_LT(s.clean[2], 0.8);
  ASSERT_EQ(s.clean[0], 0.0);
  ASSERT_GT(s.clean[8 + 2], 0.3);  // the target cones ahead
  // Unclipped: mean = the reading (sd of the mean sigma/sqrt(n)), spread sigma (sd of the sample sd ~sigma/sqrt(2n)).
  for (const auto& [k, sigma] : {std::pair{2, 0.02}, std::pair{3, 0.02}, std::pair{10, 0.05}}) {
    EXPECT_NEAR(mean_of(s.reads, k), s.clean[k], 5 * sigma / std::sqrt(n)) << "sensor " << k;
    EXPECT_NEAR(sd_of(s.reads, k), sigma, 5 * sigma / std::sqrt(2.0 * n)) << "sensor " << k;
  }
  // A reading of 0 plus N(0, sigma), clipped to [0, 1]: half the draws read 0 and the mean is sigma / sqrt(2 pi);
  // the mean of max(0, Z) has variance sigma^2 (1/2 - 1/(2 pi)).
  int zeros = 0;
  for (const auto& x : s.reads) zeros += x[0] == 0.0;
  EXPECT_NEAR(zeros / static_cast<double>(n), 0.5, 5 * std::sqrt(0.25 / n));
  EXPECT_NEAR(mean_of(s.reads, 0), 0.02 / std::sqrt(2 * M_PI), 5 * 0.02 * std::sqrt((0.5 - 0.5 / M_PI) / n));
  for (const auto& x : s.reads) {
    for (double v : x) ASSERT_TRUE(v >= 0.0 && v <= 1.0);
  }
}

TEST(Episode, IrDropoutReadsZeroWithItsProbability) {
  engine::RobotSpec spec;
  spec.ir_dropout = 0.25;
  const int n = 100000;
  const auto s = sense_noisy(spec, n, 8);
  int dropped = 0;
  for (const auto& x : s.reads) {
    ASSERT_TRUE(x[2] == 0.0 || x[2] == s.clean[2]);  // no Gaussian: a reading is kept or dropped
    dropped += x[2] == 0.0;
    ASSERT_EQ(x[10], s.clean[10]);  // the target sensors never drop out
  }
  EXPECT_NEAR(dropped / static_cast<double>(n), 0.25, 5 * std::sqrt(0.25 * 0.75 / n));
}

TEST(Episode, WheelNoiseIsMultiplicativeWithTheSpecsSpread) {
  // Spinning on the spot at 0.2 rad/s: the recorded speeds are 0.2 (1 + N(0, 0.05)), far from the clamp at 0.5.
  engine::RobotSpec spec;
  spec.wheel_noise_sd = 0.05;
  const auto maze = arena(300, 300, {}, {{290, 290}});
  controllers::ConstantController c(0.2, -0.2);
  engine::EpisodeOptions o;
  o.max_steps = 50000;
  o.record = true;
  o.noise_seed = 5;
  const auto r = engine::run_episode(maze, spec, {150, 150, 0}, c, o);
  ASSERT_EQ(r.steps, o.max_steps);
  double sum = 0, sum2 = 0;
  const double n = 2.0 * o.max_steps;
  for (int j = 1; j <= o.max_steps; ++j) {
    for (const double w : {r.trajectory[j].wheel_left / 0.2, -r.trajectory[j].wheel_right / 0.2}) {
      sum += w - 1;
      sum2 += (w - 1) * (w - 1);
    }
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 5 * 0.05 / std::sqrt(n));
  EXPECT_NEAR(sd, 0.05, 5 * 0.05 / std::sqrt(2 * n));
}

TEST(Episode, NoiseIsAPureFunctionOfItsSeedAndZeroSigmaIsNoNoise) {
  const auto maze = mazes::load_maze(evonav::testing::source("mazes/training.json"));
  const auto episode = [&](const engine::RobotSpec& spec, std::uint64_t seed) {
    Scripted c({{0.5, 0.3}, {0.4, 0.5}, {0.5, 0.5}, {0.2, 0.5}});
    engine::EpisodeOptions o;
    o.max_steps = 200;
    o.record = true;
    o.noise_seed = seed;
    const auto r = engine::run_episode(maze, spec, {maze.starts[0].position.x, maze.starts[0].position.y,
                                                    maze.starts[0].heading}, c, o);
    std::vector<double> out = {r.f1, r.f2, static_cast<double>(r.steps)};
    for (const auto& s : r.trajectory) {
      out.insert(out.end(), {s.pose.x, s.pose.y, s.pose.heading, s.wheel_left});
      out.insert(out.end(), s.inputs.begin(), s.inputs.end());
    }
    return out;
  };
  const engine::RobotSpec quiet;
  engine::RobotSpec loud;
  loud.ir_noise_sd = loud.target_noise_sd = 0.02;
  loud.ir_dropout = 0.01;
  loud.wheel_noise_sd = 0.05;
  EXPECT_EQ(episode(quiet, 1), episode(quiet, 2));  // no noise: the seed is unused
  EXPECT_EQ(episode(loud, 3), episode(loud, 3));
  EXPECT_NE(episode(loud, 3), episode(loud, 4));
  EXPECT_NE(episode(loud, 3), episode(quiet, 3));
}
