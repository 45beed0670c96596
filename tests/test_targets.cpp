#include "engine/targets.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

using namespace evonav;

TEST(Targets, TouchWithinRadiusConsumes) {
  engine::TargetField t({{10, 0}, {20, 0}}, 2.75);
  EXPECT_EQ(t.update({7.0, 0}), 0);  // 3.0 away
  EXPECT_EQ(t.update({7.3, 0}), 1);  // 2.7 away <= 2.75
  EXPECT_EQ(t.touched(), std::vector<int>{0});
}

TEST(Targets, TouchBoundaryIsInclusive) {
  engine::TargetField t({{10, 0}, {20, 0}}, 2.5);
  EXPECT_EQ(t.update({7.0, 0}), 0);  // 3.0 away
  EXPECT_EQ(t.update({7.5, 0}), 1);  // exactly 2.5 away (A5: at most R)
  EXPECT_EQ(t.touched(), std::vector<int>{0});
  EXPECT_FALSE(t.present(0));
  EXPECT_TRUE(t.present(1));
  EXPECT_EQ(t.update({7.5, 0}), 0);                      // consumed: not touched again
  EXPECT_DOUBLE_EQ(t.nearest_distance({7.5, 0}), 12.5);  // only target 1 remains
}

TEST(Targets, AllConsumedReappearAndRearmOnlyAfterLeaving) {
  engine::TargetField t({{10, 0}}, 2.75);
  EXPECT_EQ(t.update({10, 1}), 1);
  EXPECT_TRUE(t.reappeared());
  EXPECT_TRUE(t.present(0));
  EXPECT_EQ(t.update({10, 1}), 0);  // A6: still within R since the reappearance
  EXPECT_EQ(t.update({10, 2.7}), 0);
  EXPECT_FALSE(t.reappeared());
  EXPECT_EQ(t.update({10, 2.8}), 0);  // leaves: re-armed
  EXPECT_EQ(t.update({10, 2.0}), 1);  // touched again
}

TEST(Targets, ReappearedFarTargetsAreArmed) {
  engine::TargetField t({{10, 0}, {50, 0}}, 2.75);
  EXPECT_EQ(t.update({10, 0}), 1);
  EXPECT_EQ(t.update({50, 0}), 1);  // last one: all reappear
  EXPECT_TRUE(t.reappeared());
  EXPECT_EQ(t.update({10, 0}), 1);  // target 0 was far at reappearance: armed
}

TEST(Targets, ConsumeRejectsEmptyingTheField) {
  engine::TargetField t({{10, 0}, {20, 0}}, 2.75);
  t.consume(1);
  EXPECT_FALSE(t.present(1));
  EXPECT_THROW(t.consume(0), std::invalid_argument);
  EXPECT_THROW(t.consume(7), std::out_of_range);
}

TEST(Targets, UpdateGivesTheNearestDistanceToTheBit) {
  // update() computes the distance to the nearest target it leaves present (the episode's f2 term reads
  // it instead of a second pass); after every update that touches none it is nearest_distance() of that centre,
  // including targets consumed earlier (absent), disarmed ones (present, not touchable) and a reappearance before.
  engine::TargetField t({{10, 10}, {30, 12}, {18, 40}, {45, 45}}, 2.75);
  std::uint64_t state = 5;
  const auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  mazes::Vec2 c{0, 0};
  std::size_t goal = 0;
  int checked = 0, touches = 0;
  for (int step = 0; step < 20000; ++step) {
    // A walk toward one target after another (a new one when touched or every 100 steps), with noise.
    if (step % 100 == 0) goal = static_cast<std::size_t>(next() * 4);
    const mazes::Vec2 to = t.positions()[goal] - c;
    c = c + (1.0 / (std::sqrt(mazes::dot(to, to)) + 1.0)) * to + mazes::Vec2{next() - 0.5, next() - 0.5};
    if (t.update(c) > 0) {
      ++touches;
      goal = static_cast<std::size_t>(next() * 4);
      continue;
    }
    ASSERT_EQ(t.nearest_distance_after_update(), t.nearest_distance(c)) << "step " << step;
    ++checked;
  }
  EXPECT_GT(touches, 50);
  EXPECT_GT(checked, 10000);
}
