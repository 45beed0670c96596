#include "engine/targets.hpp"

#include <gtest/gtest.h>

using namespace evonav;

TEST(Targets, TouchWithinRadiusConsumes) {
  engine::TargetField t({{10, 0}, {20, 0}}, 2.75);
  EXPECT_EQ(t.update({7.0, 0}), 0);  // 3.0 away
  EXPECT_EQ(t.update({7.3, 0}), 1);  // 2.7 away <= 2.75
  EXPECT_EQ(t.touched(), std::vector<int>{0});
}

TEST(Targets, TouchBoundaryIsInclusive) {
  engine::TargetField t({{10, 0}, {20, 0}}, 2.5);
  EXPECT_EQ(t.update({7.0, 0}), 0);   // 3.0 away
  EXPECT_EQ(t.update({7.5, 0}), 1);   // exactly 2.5 away (A5: at most R)
  EXPECT_EQ(t.touched(), std::vector<int>{0});
  EXPECT_FALSE(t.present(0));
  EXPECT_TRUE(t.present(1));
  EXPECT_EQ(t.update({7.5, 0}), 0);   // consumed: not touched again
  EXPECT_DOUBLE_EQ(t.nearest_distance({7.5, 0}), 12.5);  // only target 1 remains
}

TEST(Targets, AllConsumedReappearAndRearmOnlyAfterLeaving) {
  engine::TargetField t({{10, 0}}, 2.75);
  EXPECT_EQ(t.update({10, 1}), 1);
  EXPECT_TRUE(t.reappeared());
  EXPECT_TRUE(t.present(0));
  EXPECT_EQ(t.update({10, 1}), 0);    // A6: still within R since the reappearance
  EXPECT_EQ(t.update({10, 2.7}), 0);
  EXPECT_FALSE(t.reappeared());
  EXPECT_EQ(t.update({10, 2.8}), 0);  // leaves: re-armed
  EXPECT_EQ(t.update({10, 2.0}), 1);  // touched again
}

TEST(Targets, ReappearedFarTargetsAreArmed) {
  engine::TargetField t({{10, 0}, {50, 0}}, 2.75);
  EXPECT_EQ(t.update({10, 0}), 1);
  EXPECT_EQ(t.update({50, 0}), 1);    // last one: all reappear
  EXPECT_TRUE(t.reappeared());
  EXPECT_EQ(t.update({10, 0}), 1);    // target 0 was far at reappearance: armed
}

TEST(Targets, ConsumeRejectsEmptyingTheField) {
  engine::TargetField t({{10, 0}, {20, 0}}, 2.75);
  t.consume(1);
  EXPECT_FALSE(t.present(1));
  EXPECT_THROW(t.consume(0), std::invalid_argument);
  EXPECT_THROW(t.consume(7), std::out_of_range);
}
