#include "mazes/geometry.hpp"

#include <gtest/gtest.h>

using namespace evonav::mazes;

TEST(Geometry, DistanceToSegmentInteriorAndEnds) {
  const Segment s{{0, 0}, {10, 0}};
  EXPECT_DOUBLE_EQ(distance_to_segment({5, 3}, s), 3.0);    // perpendicular foot inside
  EXPECT_DOUBLE_EQ(distance_to_segment({-3, 4}, s), 5.0);   // nearest is end a
  EXPECT_DOUBLE_EQ(distance_to_segment({13, -4}, s), 5.0);  // nearest is end b
  EXPECT_DOUBLE_EQ(distance_to_segment({7, 0}, s), 0.0);
}

TEST(Geometry, DegenerateSegmentIsAPoint) {
  EXPECT_DOUBLE_EQ(distance_to_segment({3, 4}, Segment{{0, 0}, {0, 0}}), 5.0);
}

TEST(Geometry, SignedDistanceToBox) {
  const Box b{{0, 0}, {10, 4}};
  EXPECT_DOUBLE_EQ(signed_distance_to_box({5, 7}, b), 3.0);     // above
  EXPECT_DOUBLE_EQ(signed_distance_to_box({13, 8}, b), 5.0);    // off the corner (3-4-5)
  EXPECT_DOUBLE_EQ(signed_distance_to_box({5, 1}, b), -1.0);    // inside, nearest side is the bottom
  EXPECT_DOUBLE_EQ(signed_distance_to_box({9.5, 2}, b), -0.5);  // inside, nearest side is the right
}

TEST(Geometry, SignedDistanceToCircle) {
  const Circle c{{1, 1}, 2};
  EXPECT_DOUBLE_EQ(signed_distance_to_circle({4, 5}, c), 3.0);
  EXPECT_DOUBLE_EQ(signed_distance_to_circle({1, 1}, c), -2.0);
}
