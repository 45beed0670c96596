// Poses: wrap_angle's fast path gives std::remainder(a, 2 pi) bit for bit, at the edges (pi, 2 pi and their
// neighbours, zeros, NaN, infinities) and over a million random angles.
#include "engine/pose.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

using evonav::engine::wrap_angle;

namespace {

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

void expect_remainder(double a) {
  const double want = std::remainder(a, 2.0 * std::numbers::pi);
  const double got = wrap_angle(a);
  if (std::isnan(want)) {
    EXPECT_TRUE(std::isnan(got)) << a;
  } else {
    EXPECT_EQ(bits(got), bits(want)) << std::hexfloat << a << " -> " << got << ", remainder " << want;
  }
}

}  // namespace

TEST(Pose, WrapAngleIsTheRemainderAtTheEdges) {
  const double pi = std::numbers::pi, inf = std::numeric_limits<double>::infinity();
  std::vector<double> edges = {0.0,
                               -0.0,
                               inf,
                               -inf,
                               std::numeric_limits<double>::quiet_NaN(),
                               1e300,
                               -1e300,
                               std::numeric_limits<double>::denorm_min()};
  for (const double e : {pi, 2 * pi, 3 * pi, 1.5 * 2 * pi, 0.5 * pi}) {
    for (const double s : {1.0, -1.0}) {
      double v = s * e;
      for (int k = 0; k < 4; ++k) v = std::nextafter(v, -inf);
      for (int k = 0; k < 9; ++k, v = std::nextafter(v, inf)) edges.push_back(v);
    }
  }
  for (const double a : edges) expect_remainder(a);
  EXPECT_EQ(wrap_angle(pi), pi);  // a tie: the quotient 0.5 rounds to the even 0
  EXPECT_EQ(wrap_angle(-pi), -pi);
}

TEST(Pose, WrapAngleIsTheRemainderForRandomAngles) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> wide(-20.0, 20.0), near(-7.0, 7.0);
  for (int i = 0; i < 1'000'000; ++i) expect_remainder(i % 2 ? wide(rng) : near(rng));
}
