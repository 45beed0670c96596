// Sensors against hand geometry (SPEC 3).
#include "engine/sensors.hpp"
#include "engine/targets.hpp"
#include "engine/world.hpp"
#include "io/lanes.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

using namespace evonav;
using engine::Pose;
using evonav::testing::arena;
using evonav::testing::kDeg;

namespace {

const double kPhi[] = {68, 43, 13, -13, -43, -68, -158, 158};
const double kPsi[] = {90, 45, 10, -10, -45, -90, 180, 180};
constexpr double R = 2.75;

controllers::Inputs read(const mazes::Maze& maze, const Pose& pose, const engine::RobotSpec& spec = {},
                         const std::vector<int>& consumed = {}) {
  engine::World w(maze, spec);
  w.place(pose);
  engine::TargetField t(maze.targets, spec.radius);
  for (int i : consumed) t.consume(i);
  controllers::Inputs x{};
  engine::SensorArray(spec).read(w, t, x);
  return x;
}

// The pose that puts sensor k's origin at (ox, oy) facing world angle `facing`.
Pose pose_for_sensor(int k, double ox, double oy, double facing) {
  const double heading = facing - kPsi[k] * kDeg;
  return {ox - R * std::cos(heading + kPhi[k] * kDeg), oy - R * std::sin(heading + kPhi[k] * kDeg), heading};
}

}  // namespace

TEST(Sensors, EmptySpaceReadsZero) {
  const auto maze = arena(400, 400, {}, {{395, 395}});  // the only target is ~346 cm away
  const auto x = read(maze, {100, 100, 0.3});
  for (int i = 0; i < 16; ++i) EXPECT_EQ(x[i], 0.0) << i;
}

TEST(Sensors, WallInFrontOfEachSensorReadsOneMinusDOver5) {
  // The left border x = 0, sensor k facing it squarely (-x) with its origin at distance d.
  const auto maze = arena(200, 200, {}, {{195, 195}});
  for (int k = 0; k < 8; ++k) {
    for (double d : {0.5, 1.0, 2.5, 4.0, 4.9}) {
      const Pose p = pose_for_sensor(k, d, 100, std::numbers::pi);
      const auto x = read(maze, p);
      EXPECT_NEAR(x[k], 1.0 - d / 5.0, 2e-6) << "sensor " << k << " d=" << d;
    }
  }
}

TEST(Sensors, FanEdgeRaySeesWhatTheCentreRayMisses) {
  // A short wall 3 cm ahead of sensor 2, just below its centre ray: only the +3 degree ray (pointing
  // 183 degrees, i.e. down-left) reaches it, at distance 3 / cos(3 deg).
  for (double sign : {1.0, -1.0}) {
    const double y0 = 100;
    const double ox = 50;
    const auto maze = arena(200, 200, {{{ox - 3, y0 - sign * 0.3}, {ox - 3, y0 - sign * 0.1}}}, {{195, 195}});
    const auto x = read(maze, pose_for_sensor(2, ox, y0, std::numbers::pi));
    EXPECT_NEAR(x[2], 1.0 - 3.0 / std::cos(3 * kDeg) / 5.0, 2e-6) << sign;
    // One ray only: the same wall out of the fan's reach is unseen.
    const auto off = arena(200, 200, {{{ox - 3, y0 - sign * 0.5}, {ox - 3, y0 - sign * 0.2}}}, {{195, 195}});
    EXPECT_EQ(read(off, pose_for_sensor(2, ox, y0, std::numbers::pi))[2], 0.0) << sign;
  }
}

TEST(Sensors, SingleRayFanSeesOnlyAlongTheFacing) {
  engine::RobotSpec one;
  one.ir_rays = 1;
  const auto maze = arena(200, 200, {{{47, 99.7}, {47, 99.9}}}, {{195, 195}});
  EXPECT_EQ(read(maze, pose_for_sensor(2, 50, 100, std::numbers::pi), one)[2], 0.0);
  EXPECT_GT(read(maze, pose_for_sensor(2, 50, 100, std::numbers::pi))[2], 0.0);
}

TEST(Sensors, WallExactlyAtRangeReadsZero) {
  const auto maze = arena(200, 200, {}, {{195, 195}});
  const auto at = read(maze, pose_for_sensor(3, 5.0, 100, std::numbers::pi));
  EXPECT_NEAR(at[3], 0.0, 2e-6);
  EXPECT_GE(at[3], 0.0);
  const auto beyond = read(maze, pose_for_sensor(3, 5.2, 100, std::numbers::pi));
  EXPECT_EQ(beyond[3], 0.0);
}

TEST(Sensors, TargetInsideConeAndRange) {
  // Sensor 1 (facing 45 degrees left of the heading) at (150, 150) facing +x; targets placed around it.
  const double ox = 150, oy = 150;
  const Pose p = pose_for_sensor(1, ox, oy, 0.0);
  const auto at = [&](double dist, double deg) {
    return mazes::Vec2{ox + dist * std::cos(deg * kDeg), oy + dist * std::sin(deg * kDeg)};
  };
  struct Case {
    double dist, deg, expect;
  };
  const std::vector<Case> cases = {
      {50, 0, 0.5},         {50, 14.9, 0.5}, {50, -14.9, 0.5}, {50, 15.2, 0.0}, {50, -15.2, 0.0},
      {99.9, 5, 1 - 0.999}, {100.1, 5, 0.0}, {20, 180, 0.0},   {10, 90, 0.0},
  };
  for (const auto& c : cases) {
    const auto maze = arena(400, 400, {}, {at(c.dist, c.deg)});
    EXPECT_NEAR(read(maze, p)[8 + 1], c.expect, 1e-12) << c.dist << " at " << c.deg;
  }
}

TEST(Sensors, NearestTargetInTheConeWins) {
  const double ox = 150, oy = 150;
  const Pose p = pose_for_sensor(4, ox, oy, 0.0);
  const auto maze = arena(400, 400, {}, {{ox + 80, oy}, {ox + 30, oy + 5}, {ox + 10, oy + 50}});
  // In the cone: 80 cm at 0 deg and 30.4 cm at 9.5 deg; (ox+10, oy+50) is at 78.7 deg, outside.
  EXPECT_NEAR(read(maze, p)[8 + 4], 1.0 - std::hypot(30.0, 5.0) / 100.0, 1e-12);
}

TEST(Sensors, ConsumedTargetsAreUnseen) {
  const double ox = 150, oy = 150;
  const Pose p = pose_for_sensor(0, ox, oy, 0.0);
  const auto maze = arena(400, 400, {}, {{ox + 40, oy}, {ox + 60, oy}, {350, 50}});
  EXPECT_NEAR(read(maze, p)[8], 0.6, 1e-12);
  EXPECT_NEAR(read(maze, p, {}, {0})[8], 0.4, 1e-12);
  EXPECT_EQ(read(maze, p, {}, {0, 1})[8], 0.0);
}

TEST(Sensors, OcclusionIsASwitch) {
  const double ox = 150, oy = 150;
  const Pose p = pose_for_sensor(3, ox, oy, 0.0);
  const auto maze = arena(400, 400, {{{ox + 20, oy - 10}, {ox + 20, oy + 10}}}, {{ox + 40, oy}});
  EXPECT_NEAR(read(maze, p)[8 + 3], 0.6, 1e-12);  // A4 default: walls do not hide targets
  engine::RobotSpec occluding;
  occluding.target_occlusion = true;
  EXPECT_EQ(read(maze, p, occluding)[8 + 3], 0.0);
}

TEST(Sensors, InputOrderIsIrThenTarget) {
  // Wall close on the robot's left (sensor 0 faces +90 deg), a target straight behind (sensors 6, 7).
  const auto maze = arena(200, 200, {{{0, 104}, {200, 104}}}, {{50, 100}});
  const auto x = read(maze, {100, 100, 0});
  const double oy0 = 100 + R * std::sin(68 * kDeg);
  EXPECT_NEAR(x[0], 1.0 - (104 - oy0) / 5.0, 2e-6);
  EXPECT_EQ(x[5], 0.0);  // right side sees nothing
  const double ox6 = 100 + R * std::cos(-158 * kDeg), oy6 = 100 + R * std::sin(-158 * kDeg);
  EXPECT_NEAR(x[8 + 6], 1.0 - std::hypot(ox6 - 50, oy6 - 100) / 100.0, 1e-12);
  EXPECT_EQ(x[8 + 2], 0.0);  // front target sensors see nothing
}

TEST(Sensors, IrRaysForDrawingStartOnTheRim) {
  const engine::SensorArray s{engine::RobotSpec{}};
  const auto rays = s.ir_rays({10, 20, 0.4});
  ASSERT_EQ(rays.size(), 24u);
  for (const auto& r : rays) {
    EXPECT_NEAR(mazes::distance(r[0], {10, 20}), R, 1e-12);
    EXPECT_NEAR(mazes::distance(r[0], r[1]), 5.0, 1e-12);
  }
}

TEST(Sensors, GlobalNearestSensesOnlyTheNearestTargetOverall) {
  // Robot at (150, 150) heading +x. Target A 30 cm straight ahead (the front cones 2 and 3 see it), target B
  // 20 cm behind (cones 6 and 7). Per cone each sees its own; with global_nearest only B, the nearer to the
  // centre, is sensed, so the front cones read 0.
  const Pose p{150, 150, 0};
  const auto maze = arena(400, 400, {}, {{180, 150}, {130, 150}});
  const auto per_cone = read(maze, p);
  EXPECT_GT(per_cone[8 + 2], 0.0);
  EXPECT_GT(per_cone[8 + 6], 0.0);
  engine::RobotSpec nearest;
  nearest.target_sensing = engine::TargetSensing::global_nearest;
  const auto x = read(maze, p, nearest);
  EXPECT_EQ(x[8 + 2], 0.0);
  EXPECT_EQ(x[8 + 3], 0.0);
  // Sensor 6 sits at body angle -158 deg on the rim: its distance to B (130, 150) by hand.
  const double ox = 150 + R * std::cos(-158 * kDeg), oy = 150 + R * std::sin(-158 * kDeg);
  EXPECT_NEAR(x[8 + 6], 1.0 - std::hypot(130 - ox, 150 - oy) / 100.0, 1e-12);
  EXPECT_EQ(x[8 + 6], per_cone[8 + 6]);
  // Consumed B: A becomes the nearest and the front cones see it again.
  const auto y = read(maze, p, nearest, {1});
  EXPECT_EQ(y[8 + 2], per_cone[8 + 2]);
  EXPECT_EQ(y[8 + 6], 0.0);
}

TEST(Sensors, RobotSpecReadsTheNewReadings) {
  const auto s = engine::parse_robot_spec(nlohmann::json::parse(R"({"radius": 3, "target_sensing": "global_nearest"})"),
                                          "robot.json");
  EXPECT_EQ(s.target_sensing, engine::TargetSensing::global_nearest);
  EXPECT_EQ(s.touch_radius, 3.0);  // A27: defaults to this spec's R
  const auto t = engine::parse_robot_spec(nlohmann::json::parse(R"({"touch_radius": 5})"), "robot.json");
  EXPECT_EQ(t.touch_radius, 5.0);
  try {
    engine::parse_robot_spec(nlohmann::json::parse(R"({"target_sensing": "all"})"), "robot.json");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("robot.json: target_sensing: 'all' is unknown (allowed: "
                                         "per_cone, global_nearest)"),
              std::string::npos)
        << e.what();
  }
}

namespace {

// A small deterministic generator of doubles in [0, 1) (SplitMix64).
struct Uniform {
  std::uint64_t state;
  double uniform() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) / 9007199254740992.0;
  }
};

// SPEC 3's target reading written out one target at a time, with the engine's operations in the engine's order:
// the reference for the four-targets-at-a-time loop, which must give the same values to the bit.
controllers::Inputs targets_by_definition(const mazes::Maze& maze, const Pose& pose, const engine::RobotSpec& spec,
                                          const std::vector<int>& consumed) {
  constexpr double deg = std::numbers::pi / 180.0;
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  const auto rotate = [&](mazes::Vec2 v) { return mazes::Vec2{c * v.x - s * v.y, s * v.x + c * v.y}; };
  const double half = std::cos(0.5 * spec.target_span_deg * deg);
  const double half2 = half * half;
  controllers::Inputs x{};
  for (int k = 0; k < 8; ++k) {
    const double phi = spec.places[k].phi_deg * deg, psi = spec.places[k].psi_deg * deg;
    const mazes::Vec2 origin = pose.position() + spec.radius * rotate({std::cos(phi), std::sin(phi)});
    const mazes::Vec2 facing = rotate({std::cos(psi), std::sin(psi)});
    double best2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(maze.targets.size()); ++i) {
      if (std::find(consumed.begin(), consumed.end(), i) != consumed.end()) continue;
      const mazes::Vec2 u = maze.targets[i] - origin;
      const double d2 = u.x * u.x + u.y * u.y, proj = u.x * facing.x + u.y * facing.y;
      const bool cone =
          half < 0.0 ? (proj >= 0.0 || proj * proj <= half2 * d2) : (proj >= 0.0 && proj * proj >= half2 * d2);
      if (d2 <= spec.target_range * spec.target_range && (cone || d2 == 0.0)) best2 = std::min(best2, d2);
    }
    x[8 + k] = std::isinf(best2) ? 0.0 : 1.0 - std::sqrt(best2) / spec.target_range;
  }
  return x;
}

}  // namespace

TEST(Sensors, TargetReadingsEqualTheDefinitionToTheBit) {
  // At every vector width this processor has (the default per-cone reading scans all cones at once), and
  // through the one-cone-at-a-time loop of the other readings (global_nearest with a single target is per_cone).
  const int native = io::vector_width();
  for (int width : {2, 4}) {
    if (!io::set_vector_width(width)) {
      EXPECT_EQ(width, 4) << "SSE2 is always there";
      continue;
    }
    Uniform rng{3};
    // 1 to 300 targets: whole and partial vectors.
    for (int targets : {1, 3, 4, 5, 6, 13, 300}) {
      for (double span : {30.0, 250.0}) {  // a cone narrower and one wider than 180 degrees
        engine::RobotSpec spec;
        spec.target_span_deg = span;
        for (int trial = 0; trial < 200; ++trial) {
          const Pose pose{20 + 260 * rng.uniform(), 20 + 260 * rng.uniform(), -3.1 + 6.2 * rng.uniform()};
          std::vector<mazes::Vec2> at;
          for (int i = 0; i < targets; ++i) {
            // Half of them near the robot, so that many are in range and some in more than one cone.
            const double r = i % 2 ? 150 * rng.uniform() : 3 + 47 * rng.uniform(), a = 6.3 * rng.uniform();
            at.push_back(
                {std::clamp(pose.x + r * std::cos(a), 1.0, 299.0), std::clamp(pose.y + r * std::sin(a), 1.0, 299.0)});
          }
          if (trial == 0) {  // a target exactly at sensor 2's origin (distance 0: seen)
            const double c = std::cos(pose.heading), s = std::sin(pose.heading), phi = 13 * kDeg;
            at[0] = pose.position() +
                    R * mazes::Vec2{c * std::cos(phi) - s * std::sin(phi), s * std::cos(phi) + c * std::sin(phi)};
          }
          std::vector<int> consumed;
          for (int i = trial == 0 ? 1 : 0; i + 1 < targets; ++i) {  // never the last (all gone), nor trial 0's first
            if (rng.uniform() < 0.3) consumed.push_back(i);
          }
          const auto maze = arena(300, 300, {}, at);
          const auto got = read(maze, pose, spec, consumed);
          const auto want = targets_by_definition(maze, pose, spec, consumed);
          for (int k = 8; k < 16; ++k) {
            EXPECT_EQ(got[k], want[k]) << targets << " targets, span " << span << ", trial " << trial << ", input "
                                       << k;
          }
          if (targets == 1) {  // the loop of the other readings
            engine::RobotSpec one = spec;
            one.target_sensing = engine::TargetSensing::global_nearest;
            const auto scalar = read(maze, pose, one, consumed);
            for (int k = 8; k < 16; ++k) EXPECT_EQ(scalar[k], want[k]) << "span " << span << ", trial " << trial;
          }
          if (trial == 0) {
            EXPECT_EQ(got[8 + 2], 1.0) << targets << " targets, span " << span;
          }
        }
      }
    }
  }
  EXPECT_TRUE(io::set_vector_width(native));
  EXPECT_FALSE(io::set_vector_width(3));
}

TEST(Sensors, FanReadingsEqualTheNearestOfTheirRaysToTheBit) {
  // Walls, a box and a disc around the robot's area; every IR value against the smallest near_ray_fraction of its
  // fan's rays (the fan's shared bounding box only skips work). 3 rays, and 21 (more than one batch).
  const auto maze = arena(60, 60, {{{20, 10}, {20, 45}}, {{25, 48}, {50, 30}}}, {{55, 55}}, {{{35, 12}, {42, 20}}},
                          {{{30, 30}, 2.0}});
  Uniform rng{5};
  for (int rays : {3, 21}) {
    engine::RobotSpec spec;
    spec.ir_rays = rays;
    spec.ir_span_deg = rays == 3 ? 6.0 : 40.0;
    engine::World w(maze, spec);
    const engine::SensorArray sensors(spec);
    engine::TargetField t(maze.targets, spec.radius);
    int seen = 0;
    for (int trial = 0; trial < 400; ++trial) {
      const Pose pose{4 + 52 * rng.uniform(), 4 + 52 * rng.uniform(), -3.1 + 6.2 * rng.uniform()};
      try {
        w.place(pose);
      } catch (const std::invalid_argument&) {
        continue;  // against a wall
      }
      controllers::Inputs x{};
      sensors.read(w, t, x);
      const auto ends = sensors.ir_rays(pose);
      for (int k = 0; k < 8; ++k) {
        double nearest = 1.0;
        for (int r = 0; r < rays; ++r) {
          const auto& ray = ends[k * rays + r];
          nearest = std::min(nearest, w.near_ray_fraction(ray[0], ray[1]));
        }
        EXPECT_EQ(x[k], 1.0 - nearest) << rays << " rays, trial " << trial << ", sensor " << k;
        seen += x[k] > 0.0;
      }
    }
    EXPECT_GT(seen, 100) << "the poses should see walls often";
  }
}

TEST(Sensors, SenseAtReadsWithTheConsumedTargetsGone) {
  // Two targets ahead in sensor 2's cone: consuming the nearer leaves the farther one as its reading.
  const auto m = arena(100, 60, {}, {{80, 30}, {90, 30}});
  const Pose p{40, 30, 0.0};
  const engine::RobotSpec robot;
  const auto both = engine::sense_at(m, robot, p, {});
  const auto far = engine::sense_at(m, robot, p, {0});
  // Sensor 2 sits on the rim at 13 deg and faces 10 deg; both targets lie within its 15 deg half-span.
  const double rx = 40 + 2.75 * std::cos(13 * kDeg), ry = 30 + 2.75 * std::sin(13 * kDeg);
  EXPECT_NEAR(both[8 + 2], 1.0 - std::hypot(80 - rx, 30 - ry) / 100.0, 1e-12);
  EXPECT_NEAR(far[8 + 2], 1.0 - std::hypot(90 - rx, 30 - ry) / 100.0, 1e-12);
  EXPECT_THROW(engine::sense_at(m, robot, p, {2}), std::invalid_argument);          // no target 2
  EXPECT_THROW(engine::sense_at(m, robot, p, {0, 1}), std::invalid_argument);       // every target consumed
  EXPECT_THROW(engine::sense_at(m, robot, {1, 30, 0}, {}), std::invalid_argument);  // against the border
}
