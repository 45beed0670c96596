#include "engine/sensors.hpp"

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
    double nearest = 1.0;
    for (const auto& dir : places_[k].rays) {
      nearest = std::min(nearest, world.near_ray_fraction(origin, origin + spec_.ir_range * rotate(dir, f.c, f.s)));
    }
    x[k] = 1.0 - nearest;  // 1 - d / ir_range with d = fraction * ir_range
  }
}

void SensorArray::read_targets(const World& world, const TargetField& targets, const Frame& f,
                               controllers::Inputs& x) const {
  const double range2 = spec_.target_range * spec_.target_range;
  const auto& tp = targets.positions();
  // A28 global_nearest: only the remaining target nearest to the centre can be sensed (ties to the lowest index),
  // so the cones look at the index range [first, last) of that one target.
  int first = 0, last = targets.size();
  if (spec_.target_sensing == TargetSensing::global_nearest) {
    int only = -1;
    const mazes::Vec2 centre = world.pose().position();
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
  for (int k = 0; k < kSensorPlaces; ++k) {
    const mazes::Vec2 origin = f.origin[k];
    const mazes::Vec2 facing = rotate(places_[k].facing, f.c, f.s);
    double best2 = std::numeric_limits<double>::infinity();
    for (int i = first; i < last; ++i) {
      if (!targets.present(i)) continue;
      const mazes::Vec2 u = tp[i] - origin;
      const double d2 = mazes::dot(u, u);
      if (d2 > range2 || d2 >= best2) continue;
      // Inside the cone: angle(u, facing) <= span / 2, tested without atan2.
      const double proj = mazes::dot(u, facing);
      const bool in_cone = wide_span_ ? (proj >= 0.0 || proj * proj <= cos_half_span2_ * d2)
                                      : (proj >= 0.0 && proj * proj >= cos_half_span2_ * d2);
      if (!in_cone && d2 > 0.0) continue;
      if (spec_.target_occlusion && world.ray_fraction(origin, tp[i]) < 1.0) continue;  // A4 switch
      best2 = d2;
    }
    x[kSensorPlaces + k] = std::isinf(best2) ? 0.0 : 1.0 - std::sqrt(best2) / spec_.target_range;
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
