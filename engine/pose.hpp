// Robot pose and the differential-drive kinematics (SPEC 2).
#pragma once

#include "mazes/geometry.hpp"

#include <cmath>
#include <numbers>

namespace evonav::engine {

struct Pose {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;  // radians, 0 faces +x, counter-clockwise positive
  mazes::Vec2 position() const { return {x, y}; }
};

// Wraps an angle to [-pi, pi]: std::remainder(a, 2 pi), bit for bit. The common cases skip the library call:
// |a| <= pi is its own remainder (a tie at pi rounds the quotient to the even 0), and for
// pi < |a| <= 2 pi the quotient is +-1 and a -+ 2 pi is exact (Sterbenz: the operands lie within a factor of 2).
inline double wrap_angle(double a) {
  constexpr double kTurn = 2.0 * std::numbers::pi, kHalf = std::numbers::pi;  // kHalf == kTurn / 2 exactly
  if (a >= -kHalf && a <= kHalf) return a;
  if (a > kHalf && a <= kTurn) return a - kTurn;
  if (a < -kHalf && a > -kTurn) return a + kTurn;  // at -2 pi the remainder is -0, a + 2 pi would be +0
  return std::remainder(a, kTurn);
}

// Exact end pose after moving for time t at linear speed v (cm/s) and turn rate omega (rad/s): the arc end.
// Written as chord length v t sinc(omega t / 2) along the mean heading, which is exact and stable as omega -> 0.
inline Pose arc_pose(const Pose& p, double v, double omega, double t) {
  const double half = 0.5 * omega * t;
  const double sinc = std::abs(half) < 1e-9 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  const double chord = v * t * sinc;
  const double mid = p.heading + half;
  return {p.x + chord * std::cos(mid), p.y + chord * std::sin(mid), wrap_angle(p.heading + omega * t)};
}

}  // namespace evonav::engine
