#include "engine/sensors.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>

namespace evonav::engine {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

mazes::Vec2 unit(double a) { return {std::cos(a), std::sin(a)}; }

// Body-frame vector v rotated into the world by heading (c, s) = (cos, sin).
mazes::Vec2 rotate(mazes::Vec2 v, double c, double s) { return {c * v.x - s * v.y, s * v.x + c * v.y}; }

}  // namespace

SensorArray::SensorArray(const RobotSpec& spec) : spec_(spec) {
  for (int k = 0; k < kSensorPlaces; ++k) {
    Place& p = places_[k];
    const double phi = spec.places[k].phi_deg * kDeg, psi = spec.places[k].psi_deg * kDeg;
    const double span = spec.ir_span_deg * kDeg;
    p.rim = unit(phi);
    p.facing = unit(psi);
    for (int r = 0; r < spec.ir_rays; ++r) {
      const double offset = spec.ir_rays == 1 ? 0.0 : -0.5 * span + span * r / (spec.ir_rays - 1);
      p.rays.push_back(unit(psi + offset));
    }
  }
  const double c = std::cos(0.5 * spec.target_span_deg * kDeg);
  cos_half_span2_ = c * c;
  wide_span_ = c < 0.0;
  // A target at distance D >= 4 R from the centre is seen from any place on the rim within asin(R / D) of its
  // bearing from the centre; 1 degree more covers the rounding of the octant tests many times over.
  near2_ = (4 * spec.radius) * (4 * spec.radius);
  far2_ = (10 * spec.radius) * (10 * spec.radius);
  // (The constructor runs for every episode: no library calls in the loops over octants.)
  static const double widen[2] = {std::asin(0.25) / kDeg, std::asin(0.1) / kDeg};
  constexpr double margin = 1.0;
  std::array<double, kSensorPlaces> axis;  // each cone's axis in [0, 360) degrees
  for (int k = 0; k < kSensorPlaces; ++k) {
    const double a = std::fmod(spec.places[k].psi_deg, 360.0);
    axis[k] = a < 0.0 ? a + 360.0 : a;
  }
  for (int band = 0; band < 2; ++band) {
    const double half = 0.5 * spec.target_span_deg + widen[band] + margin;
    for (int o = 0; o < 8; ++o) {
      unsigned mask = 0;
      for (int k = 0; k < kSensorPlaces; ++k) {
        // Circular distance from the cone's axis to the octant [45 o, 45 o + 45].
        double a = axis[k] - 45.0 * o;
        if (a < 0.0) a += 360.0;
        const double gap = a <= 45.0 ? 0.0 : std::min(a - 45.0, 360.0 - a);
        if (half >= 180.0 || gap <= half) mask |= 1u << k;
      }
      // candidate_cones' index of the octant: 4 (by < 0) + 2 (bx < 0) + (|by| > |bx|).
      static constexpr int kIndex[8] = {0, 1, 3, 2, 6, 7, 5, 4};
      cones_[band][kIndex[o]] = mask;
    }
  }
}

SensorArray::Frame SensorArray::frame(const Pose& pose) const {
  Frame f;
  f.c = std::cos(pose.heading);
  f.s = std::sin(pose.heading);
  for (int k = 0; k < kSensorPlaces; ++k) f.origin[k] = pose.position() + spec_.radius * rotate(places_[k].rim, f.c, f.s);
  return f;
}

void SensorArray::read(const World& world, const TargetField& targets, controllers::Inputs& x) const {
  const Frame f = frame(world.pose());
  read_ir(world, f, x);
  read_targets(world, targets, f, x);
}

void SensorArray::read_ir(const World& world, controllers::Inputs& x) const { read_ir(world, frame(world.pose()), x); }

void SensorArray::read_targets(const World& world, const TargetField& targets, controllers::Inputs& x) const {
  read_targets(world, targets, frame(world.pose()), x);
}

void SensorArray::read_ir(const World& world, const Frame& f, controllers::Inputs& x) const {
  for (int k = 0; k < kSensorPlaces; ++k) {
    const mazes::Vec2 origin = f.origin[k];
    const double nearest = world.near_fan_fraction(origin, f.c, f.s, spec_.ir_range, places_[k].rays);
    x[k] = 1.0 - nearest;  // 1 - d / ir_range with d = fraction * ir_range
  }
}

void SensorArray::read_targets(const World& world, const TargetField& targets, const Frame& f,
                               controllers::Inputs& x) const {
  const double range2 = spec_.target_range * spec_.target_range;
  const auto& tp = targets.positions();
  const mazes::Vec2 centre = world.pose().position();
  // A28 global_nearest: only the remaining target nearest to the centre can be sensed (ties to the lowest index),
  // so the cones look at the index range [first, last) of that one target.
  int first = 0, last = targets.size();
  if (spec_.target_sensing == TargetSensing::global_nearest) {
    int only = -1;
    double nearest2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < targets.size(); ++i) {
      const mazes::Vec2 u = tp[i] - centre;
      if (targets.present(i) && mazes::dot(u, u) < nearest2) {
        nearest2 = mazes::dot(u, u);
        only = i;
      }
    }
    first = only < 0 ? 0 : only;
    last = only < 0 ? 0 : only + 1;
  }
  std::array<mazes::Vec2, kSensorPlaces> facing;
  std::array<double, kSensorPlaces> best2;
  for (int k = 0; k < kSensorPlaces; ++k) {
    facing[k] = rotate(places_[k].facing, f.c, f.s);
    best2[k] = std::numeric_limits<double>::infinity();
  }
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = first; i < last; ++i) {
    if (!targets.present(i)) continue;
    // The cones that can hold the target, from its octant around the heading (issue 12): the rest are not tested.
    const mazes::Vec2 w = tp[i] - centre;
    unsigned cones = candidate_cones(f.c * w.x + f.s * w.y, f.c * w.y - f.s * w.x, mazes::dot(w, w));
    while (cones != 0) {
      const int k = std::countr_zero(cones);
      cones &= cones - 1;
      const mazes::Vec2 u = tp[i] - f.origin[k];
      const double d2 = mazes::dot(u, u);
      // Without branches on the (unpredictable) outcome: & and | evaluate both sides.
      bool seen = (d2 <= range2) & in_cone(mazes::dot(u, facing[k]), d2);
      if (spec_.target_occlusion && seen && d2 < best2[k]) {
        seen = world.ray_fraction(f.origin[k], tp[i]) >= 1.0;  // A4 switch
      }
      best2[k] = std::min(best2[k], seen ? d2 : inf);
    }
  }
  for (int k = 0; k < kSensorPlaces; ++k) {
    x[kSensorPlaces + k] = std::isinf(best2[k]) ? 0.0 : 1.0 - std::sqrt(best2[k]) / spec_.target_range;
  }
}

std::vector<std::array<mazes::Vec2, 2>> SensorArray::ir_rays(const Pose& pose) const {
  const Frame f = frame(pose);
  std::vector<std::array<mazes::Vec2, 2>> out;
  for (int k = 0; k < kSensorPlaces; ++k) {
    for (const auto& dir : places_[k].rays) out.push_back({f.origin[k], f.origin[k] + spec_.ir_range * rotate(dir, f.c, f.s)});
  }
  return out;
}

}  // namespace evonav::engine
