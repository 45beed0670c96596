#include "engine/sensors.hpp"

#include "io/lanes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <type_traits>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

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
  for (int k = 0; k < kSensorPlaces; ++k)
    f.origin[k] = pose.position() + spec_.radius * rotate(places_[k].rim, f.c, f.s);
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
  if (spec_.target_sensing == TargetSensing::per_cone && !spec_.target_occlusion) {
    read_targets_by_lanes(targets, f, x);
    return;
  }
  // The other readings, one cone and one target at a time, with the scan's operations.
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
    x[kSensorPlaces + k] = target_value(best2);
  }
}

double SensorArray::target_value(double best2) const {
  return std::isinf(best2) ? 0.0 : 1.0 - std::sqrt(best2) / spec_.target_range;
}

namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();  // no target seen: the squared distance

// The inputs of the vector scan of the target cones.
struct TargetLanes {
  alignas(64) double ox[kSensorPlaces], oy[kSensorPlaces];  // the places' origins, world frame
  alignas(64) double fx[kSensorPlaces], fy[kSensorPlaces];  // their facings
  const mazes::Vec2* targets = nullptr;                     // the present ones
  int count = 0;
  double range = 0.0, range2 = 0.0, cos_half_span2 = 0.0;
  bool wide = false;
};

// The default reading (per cone, no occlusion): every present target against all cones, kWidth cones per vector and
// without branches on the outcome. The same operations per (target, cone) as SensorArray::read_targets' loop (no fused
// multiply-add, -ffp-contract=off) and a minimum does not depend on the order, so the values are the same to the bit
// at every width. Writes best2[k], the squared distance of cone k's nearest seen target (infinity: none).
template <int kWidth, bool kWide>
[[gnu::always_inline]] inline void scan_cones(const TargetLanes& in, double* best2) {
  using Lanes = typename io::Vectors<kWidth>::Lanes;
  using Bits = typename io::Vectors<kWidth>::Bits;
  static_assert(sizeof(Lanes) == 8 * kWidth);
  constexpr int kGroups = kSensorPlaces / kWidth;
  Lanes ox[kGroups], oy[kGroups], fx[kGroups], fy[kGroups], best[kGroups];
  for (int g = 0; g < kGroups; ++g) {
    std::memcpy(&ox[g], in.ox + g * kWidth, sizeof(Lanes));
    std::memcpy(&oy[g], in.oy + g * kWidth, sizeof(Lanes));
    std::memcpy(&fx[g], in.fx + g * kWidth, sizeof(Lanes));
    std::memcpy(&fy[g], in.fy + g * kWidth, sizeof(Lanes));
    best[g] = ox[g] * 0.0 + kNone;
  }
  for (int i = 0; i < in.count; ++i) {
    const double tx = in.targets[i].x, ty = in.targets[i].y;
    for (int g = 0; g < kGroups; ++g) {
      const Lanes ux = tx - ox[g], uy = ty - oy[g];
      const Lanes d2 = ux * ux + uy * uy;
      const Lanes proj = ux * fx[g] + uy * fy[g];
      const Bits ahead = proj >= 0.0;
      const Bits cone = kWide ? (ahead | Bits(proj * proj <= in.cos_half_span2 * d2))
                              : (ahead & Bits(proj * proj >= in.cos_half_span2 * d2));
      const Bits take = (cone | Bits(d2 == 0.0)) & Bits(d2 <= in.range2) & Bits(d2 < best[g]);
      best[g] = (Lanes)(((Bits)d2 & take) | ((Bits)best[g] & ~take));  // same-size vector casts keep the bits
    }
  }
  std::memcpy(best2, best, sizeof best);
}

template <int kWidth>
[[gnu::always_inline]] inline void scan_cones(const TargetLanes& in, double* best2) {
  if (in.wide)
    scan_cones<kWidth, true>(in, best2);
  else
    scan_cones<kWidth, false>(in, best2);
}

// The scan, then each cone's reading from its best2 as SensorArray::target_value computes it, in every lane with the
// same operations (a square root and a division are correctly rounded in any lane): value[k] for cone k.
void scan_cones_sse2(const TargetLanes& in, double* value) {
  scan_cones<2>(in, value);
#if defined(__x86_64__)
  for (int k = 0; k < kSensorPlaces; k += 2) {
    const __m128d b = _mm_loadu_pd(value + k);
    const __m128d v = _mm_sub_pd(_mm_set1_pd(1.0), _mm_div_pd(_mm_sqrt_pd(b), _mm_set1_pd(in.range)));
    _mm_storeu_pd(value + k, _mm_andnot_pd(_mm_cmpeq_pd(b, _mm_set1_pd(kNone)), v));  // none seen: +0.0
  }
#else
  for (int k = 0; k < kSensorPlaces; ++k) value[k] = value[k] == kNone ? 0.0 : 1.0 - std::sqrt(value[k]) / in.range;
#endif
}
#if defined(__x86_64__)
[[gnu::target("avx2")]] void scan_cones_avx2(const TargetLanes& in, double* value) {
  scan_cones<4>(in, value);
  for (int k = 0; k < kSensorPlaces; k += 4) {
    const __m256d b = _mm256_loadu_pd(value + k);
    const __m256d v = _mm256_sub_pd(_mm256_set1_pd(1.0), _mm256_div_pd(_mm256_sqrt_pd(b), _mm256_set1_pd(in.range)));
    _mm256_storeu_pd(value + k, _mm256_andnot_pd(_mm256_cmp_pd(b, _mm256_set1_pd(kNone), _CMP_EQ_OQ), v));
  }
}
#endif

}  // namespace

void SensorArray::read_targets_by_lanes(const TargetField& targets, const Frame& f, controllers::Inputs& x) const {
#if defined(__x86_64__)
  const auto scan = io::vector_width() == 4 ? scan_cones_avx2 : scan_cones_sse2;
#else
  const auto scan = scan_cones_sse2;
#endif
  TargetLanes in;
  for (int k = 0; k < kSensorPlaces; ++k) {
    const mazes::Vec2 facing = rotate(places_[k].facing, f.c, f.s);
    in.ox[k] = f.origin[k].x;
    in.oy[k] = f.origin[k].y;
    in.fx[k] = facing.x;
    in.fy[k] = facing.y;
  }
  in.range = spec_.target_range;
  in.range2 = spec_.target_range * spec_.target_range;
  in.cos_half_span2 = cos_half_span2_;
  in.wide = wide_span_;
  in.targets = targets.present_positions().data();
  in.count = static_cast<int>(targets.present_positions().size());
  scan(in, x.data() + kSensorPlaces);
}

std::vector<std::array<mazes::Vec2, 2>> SensorArray::ir_rays(const Pose& pose) const {
  const Frame f = frame(pose);
  std::vector<std::array<mazes::Vec2, 2>> out;
  for (int k = 0; k < kSensorPlaces; ++k) {
    for (const auto& dir : places_[k].rays)
      out.push_back({f.origin[k], f.origin[k] + spec_.ir_range * rotate(dir, f.c, f.s)});
  }
  return out;
}

controllers::Inputs sense_at(const mazes::Maze& maze, const RobotSpec& robot, const Pose& pose,
                             const std::vector<int>& consumed) {
  TargetField targets(maze.targets, robot.touch_radius);
  for (int i : consumed) {
    if (i < 0 || i >= targets.size()) {
      throw std::invalid_argument(
          fmt::format("target {} does not exist (maze '{}' has targets 0..{})", i, maze.name, targets.size() - 1));
    }
    targets.consume(i);  // throws when none would be left
  }
  World world(maze, robot);
  world.place(pose);
  controllers::Inputs x{};
  SensorArray(robot).read(world, targets, x);
  return x;
}

}  // namespace evonav::engine
