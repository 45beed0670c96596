// Physics against hand geometry: exact arc poses, collision steps, never crossing walls.
#include "engine/world.hpp"

#include "test_util.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

using namespace evonav;
using engine::Pose;
using evonav::testing::arena;
using evonav::testing::kDeg;

namespace {

// The textbook closed form of the differential drive over time T (omega != 0 branch).
Pose closed_form(const Pose& p, double wl, double wr, double T) {
  const engine::RobotSpec s;
  const double v = s.wheel_radius * (wl + wr) / 2, w = s.wheel_radius * (wr - wl) / s.axle;
  if (w == 0) return {p.x + v * T * std::cos(p.heading), p.y + v * T * std::sin(p.heading), p.heading};
  const double R = v / w;
  return {p.x + R * (std::sin(p.heading + w * T) - std::sin(p.heading)),
          p.y - R * (std::cos(p.heading + w * T) - std::cos(p.heading)), p.heading + w * T};
}

double angle_diff(double a, double b) { return std::remainder(a - b, 2 * std::numbers::pi); }

}  // namespace

TEST(World, FullSpeedStepMovesExactly2_5cm) {
  const auto maze = arena(200, 200);
  engine::World w(maze, {});
  for (double heading : {0.0, 30.0, 90.0, 180.0, -135.0}) {
    w.place({100, 100, heading * kDeg});
    ASSERT_FALSE(w.step(0.5, 0.5));
    EXPECT_NEAR(mazes::distance(w.pose().position(), {100, 100}), 2.5, 1e-12) << heading;
    EXPECT_NEAR(w.pose().x, 100 + 2.5 * std::cos(heading * kDeg), 1e-12);
    EXPECT_NEAR(w.pose().y, 100 + 2.5 * std::sin(heading * kDeg), 1e-12);
  }
}

TEST(World, FreeStepEndsOnTheExactArc) {
  const auto maze = arena(200, 200);
  engine::World w(maze, {});
  const std::vector<std::pair<double, double>> wheels = {{0.5, 0.3},  {0.3, 0.5},   {0.0, 0.5},    {-0.5, 0.5},
                                                         {0.5, -0.5}, {-0.2, -0.4}, {0.5, 0.4999}, {0.1, 0.0}};
  for (const auto& [wl, wr] : wheels) {
    const Pose start{100, 100, 20 * kDeg};
    w.place(start);
    ASSERT_FALSE(w.step(wl, wr));
    const Pose expect = closed_form(start, wl, wr, 5.0);
    EXPECT_NEAR(w.pose().x, expect.x, 1e-9) << wl << "," << wr;
    EXPECT_NEAR(w.pose().y, expect.y, 1e-9) << wl << "," << wr;
    EXPECT_NEAR(angle_diff(w.pose().heading, expect.heading), 0.0, 1e-12) << wl << "," << wr;
  }
}

TEST(World, SpinInPlaceTurnsWithoutMoving) {
  const auto maze = arena(200, 200);
  engine::World w(maze, {});
  w.place({100, 100, 0});
  ASSERT_FALSE(w.step(-0.5, 0.5));
  EXPECT_DOUBLE_EQ(w.pose().x, 100);
  EXPECT_DOUBLE_EQ(w.pose().y, 100);
  EXPECT_NEAR(w.pose().heading, 5.0 * 1.0 / 5.3, 1e-15);  // omega = r (wR - wL) / L = 1 / 5.3 rad/s
}

TEST(World, ManyStepsAccumulateTheArcExactly) {
  // A full circle of the same arc, step by step, against the closed form over the total time.
  const auto maze = arena(200, 200);
  engine::World w(maze, {});
  const Pose start{100, 100, 0};
  w.place(start);
  for (int i = 0; i < 40; ++i) ASSERT_FALSE(w.step(0.3, 0.5));
  const Pose expect = closed_form(start, 0.3, 0.5, 200.0);
  EXPECT_NEAR(w.pose().x, expect.x, 1e-9);
  EXPECT_NEAR(w.pose().y, expect.y, 1e-9);
}

TEST(World, WheelCommandsAreClamped) {
  const auto maze = arena(200, 200);
  engine::World w(maze, {});
  w.place({100, 100, 0});
  ASSERT_FALSE(w.step(3.0, 7.0));
  EXPECT_NEAR(w.pose().x, 102.5, 1e-12);
}

TEST(World, LongStepsAreSplitNotClipped) {
  // A fast robot: 10 cm per step, beyond Box2D's per-step translation limit.
  engine::RobotSpec fast;
  fast.dt = 20.0;
  const auto maze = arena(200, 200);
  engine::World w(maze, fast);
  w.place({50, 100, 0});
  ASSERT_FALSE(w.step(0.5, 0.5));
  EXPECT_NEAR(w.pose().x, 60.0, 1e-12);
  // and it still stops at a wall it would jump over in one Box2D step
  const auto walled = arena(200, 200, {{{70, 50}, {70, 150}}});
  engine::World v(walled, fast);
  v.place({60, 100, 0});
  EXPECT_TRUE(v.step(0.5, 0.5));
  EXPECT_LT(v.pose().x, 70.0 - 2.7);
}

// Drive straight at the left border from distance D (centre to wall) at angle a to its normal:
// the disc overlaps when D - k * 2.5 cos(a) < R, so the first colliding step is the smallest such k.
TEST(World, CollisionStepMatchesHandComputation) {
  const auto maze = arena(300, 300);
  engine::World w(maze, {});
  const double R = 2.75;
  int checked = 0;
  for (double D : {3.0, 3.5, 5.2, 7.9, 12.0, 20.3, 33.3, 50.1}) {
    for (double a_deg : {0.0, 10.0, 25.0, 40.0, 55.0, 70.0, -30.0}) {
      const double a = a_deg * kDeg;
      const double per_step = 2.5 * std::cos(a);
      const double k_real = (D - R) / per_step;
      if (std::abs(k_real - std::round(k_real)) < 1e-3) continue;  // too close to touching exactly
      const int expect = static_cast<int>(std::floor(k_real)) + 1;
      w.place({D, 150, std::numbers::pi + a});
      int collided_at = -1;
      for (int k = 1; k <= expect + 2; ++k) {
        if (w.step(0.5, 0.5)) {
          collided_at = k;
          break;
        }
      }
      EXPECT_EQ(collided_at, expect) << "D=" << D << " a=" << a_deg;
      EXPECT_GT(w.pose().x, R - 0.05) << "crossed the wall: D=" << D << " a=" << a_deg;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(World, TwoSidedWallsStopTheRobotFromBothSides) {
  const auto maze = arena(200, 100, {{{100, 10}, {100, 90}}});
  engine::World w(maze, {});
  for (int side : {-1, 1}) {
    for (double a_deg : {0.0, 20.0, -45.0}) {
      const double heading = (side < 0 ? 0.0 : std::numbers::pi) + a_deg * kDeg;
      w.place({100 + side * 20.0, 50, heading});
      bool hit = false;
      for (int k = 0; k < 30 && !hit; ++k) hit = w.step(0.5, 0.5);
      ASSERT_TRUE(hit) << side << " " << a_deg;
      EXPECT_GT(side * (w.pose().x - 100), 2.7) << "crossed from side " << side;
    }
  }
}

TEST(World, SolidBoxesAndDiscsStopTheRobot) {
  const auto maze = arena(200, 100, {}, {}, {{{100, 40}, {120, 60}}}, {{{50, 50}, 5}});
  engine::World w(maze, {});
  w.place({80, 50, 0});  // box face at x = 100: contact when x > 97.25, i.e. after step 7 (97.5)
  int k = 0;
  while (!w.step(0.5, 0.5)) ++k;
  EXPECT_EQ(k + 1, 7);
  EXPECT_LT(w.pose().x, 100 - 2.7);
  w.place({80, 50, std::numbers::pi});  // disc edge at x = 55: contact when x < 57.75, i.e. step 9 (57.5)
  k = 0;
  while (!w.step(0.5, 0.5)) ++k;
  EXPECT_EQ(k + 1, 9);
  EXPECT_GT(w.pose().x, 57.7);
}

TEST(World, GrazingAWallEndMidStepIsDetected) {
  // The tip (100, 97.3) passes 2.7 cm from the centre line y = 100: the disc overlaps it only in the middle
  // of step 11 (98.75 -> 101.25); both end poses of that step are 2.975 cm from the tip.
  const auto maze = arena(200, 200, {{{100, 50}, {100, 97.3}}});
  engine::World w(maze, {});
  w.place({73.75, 100, 0});
  int k = 0;
  while (!w.step(0.5, 0.5) && k < 20) ++k;
  EXPECT_EQ(k + 1, 11);
  // A tip 2.8 cm away is passed without touching.
  const auto clear = arena(200, 200, {{{100, 50}, {100, 97.2}}});
  engine::World c(clear, {});
  c.place({73.75, 100, 0});
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(c.step(0.5, 0.5)) << i;
}

TEST(World, SpinningAgainstAWallNeverCollides) {
  const auto maze = arena(200, 200);
  engine::World w(maze, {});
  w.place({2.80, 100, 0});
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(w.step(0.5, -0.5));
}

TEST(World, PlaceRejectsOverlappingPoses) {
  const auto maze = arena(200, 200, {}, {}, {{{100, 100}, {120, 120}}});
  engine::World w(maze, {});
  EXPECT_THROW(w.place({2.0, 50, 0}), std::invalid_argument);
  EXPECT_THROW(w.place({110, 110, 0}), std::invalid_argument);
  EXPECT_NO_THROW(w.place({2.76, 50, 0}));
}

TEST(World, RayFractionAgainstAKnownWall) {
  const auto maze = arena(200, 200, {{{100, 0}, {100, 200}}});
  engine::World w(maze, {});
  w.place({50, 50, 0});
  EXPECT_NEAR(w.ray_fraction({60, 80}, {110, 80}), 0.8, 1e-6);
  EXPECT_NEAR(w.ray_fraction({110, 80}, {60, 80}), 0.2, 1e-6);  // two-sided
  EXPECT_EQ(w.ray_fraction({60, 80}, {90, 80}), 1.0);
}

TEST(World, PlaceRefusesExactlyThePosesWithinRadiusOfAWall) {
  // The clearance check goes through Box2D's tree; it must refuse the same poses as the exhaustive
  // mazes::clearance, and report the same clearance, in every bundled maze, including near walls.
  for (const char* name : {"mazes/training.json", "mazes/testing.json"}) {
    const auto maze = mazes::load_maze(evonav::testing::source(name));
    engine::World w(maze, {});
    std::uint64_t state = 12345;
    const auto next = [&] {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      return static_cast<double>(state >> 11) / 9007199254740992.0;
    };
    int refused = 0;
    for (int i = 0; i < 3000; ++i) {
      const Pose p{next() * maze.width, next() * maze.height, 0.0};
      const double c = mazes::clearance(maze, p.position());
      bool threw = false;
      try {
        w.place(p);
      } catch (const std::invalid_argument& e) {
        threw = true;
        EXPECT_NE(std::string(e.what()).find(fmt::format("clearance {:.4g} cm", c)), std::string::npos) << e.what();
      }
      EXPECT_EQ(threw, c <= 2.75) << name << " at (" << p.x << ", " << p.y << "), clearance " << c;
      refused += threw;
    }
    EXPECT_GT(refused, 100) << name;  // the sample does reach the walls
  }
}

TEST(World, NearbyWallsByScanAreThoseOfBox2DsTreeQuery) {
  // Small mazes find the walls near the robot by testing each wall's box in Box2D's tree; larger ones
  // query the tree. At random poses in the bundled mazes and in one of segments, boxes and a disc, both must find
  // the same walls, and a step from there must end at the same pose to the bit.
  const int limit = engine::World::nearby_scan_limit();
  const std::vector<mazes::Maze> all = {
      mazes::load_maze(evonav::testing::source("mazes/training.json")),
      mazes::load_maze(evonav::testing::source("mazes/testing.json")),
      arena(200, 150, {{{30, 30}, {90, 42}}, {{120, 20}, {120, 80}}, {{150, 100}, {180, 140}}}, {},
            {{{70, 50}, {85, 62}}, {{140, 30}, {160, 45}}}, {{{100, 90}, 6}})};
  std::uint64_t state = 777;
  const auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (const auto& maze : all) {
    engine::World w(maze, {});
    const std::size_t walls = maze.all_segments().size() + maze.boxes.size() + maze.circles.size();
    int some = 0;  // poses near some walls but not all
    for (int i = 0; i < 3000; ++i) {
      const Pose p{next() * maze.width, next() * maze.height, 6.3 * next()};
      if (mazes::clearance(maze, p.position()) <= 2.75 + 1e-9) continue;
      const double left = 2 * next() - 1, right = 2 * next() - 1;
      engine::World::set_nearby_scan_limit(0);
      w.place(p);
      const auto tree = w.nearby_walls();
      const bool tree_hit = w.step(left, right);
      const Pose tree_end = w.pose();
      engine::World::set_nearby_scan_limit(1 << 30);
      w.place(p);
      const auto scan = w.nearby_walls();
      ASSERT_EQ(scan, tree) << maze.name << " at (" << p.x << ", " << p.y << ")";
      EXPECT_EQ(w.step(left, right), tree_hit);
      EXPECT_EQ(w.pose().x, tree_end.x);
      EXPECT_EQ(w.pose().y, tree_end.y);
      EXPECT_EQ(w.pose().heading, tree_end.heading);
      some += !tree.empty() && tree.size() < walls;
    }
    EXPECT_GT(some, 100) << maze.name;
  }
  engine::World::set_nearby_scan_limit(limit);
}

TEST(World, NearRaysEqualBox2DsOwnRayCastToTheBit) {
  // near_ray_fraction casts segments and boxes with its own copy of Box2D's float operations; ray_fraction is
  // Box2D's b2World::RayCast through its tree. IR-length rays from the robot's rim near walls, boxes and a disc -
  // in random directions, aimed exactly at vertices and corners (and beyond them), and along walls and box sides -
  // must give the same fraction to the bit.
  const auto maze = arena(200, 150,
                          {{{30, 30}, {90, 42}},
                           {{120, 20}, {120, 80}},
                           {{40, 110}, {100, 110}},
                           {{150, 100}, {180, 140}},
                           {{60, 70}, {61, 71}}},
                          {}, {{{70, 50}, {85, 62}}, {{140, 30}, {160, 45}}, {{20, 80}, {32, 95}}}, {{{100, 90}, 6}});
  engine::World w(maze, {});
  const engine::RobotSpec spec;
  std::vector<mazes::Vec2> aims;  // every vertex and corner, and the disc's centre
  for (const auto& s : maze.all_segments()) aims.insert(aims.end(), {s.a, s.b, 0.5 * (s.a + s.b)});
  for (const auto& b : maze.boxes) aims.insert(aims.end(), {b.lo, b.hi, {b.lo.x, b.hi.y}, {b.hi.x, b.lo.y}});
  aims.push_back(maze.circles[0].centre);
  std::uint64_t state = 12345;
  const auto uniform = [&] {  // SplitMix64, top 53 bits
    state += 0x9e3779b97f4a7c15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  const auto pick = [&] { return aims[static_cast<std::size_t>(uniform() * static_cast<double>(aims.size()))]; };
  const auto unit = [](double angle) { return mazes::Vec2{std::cos(angle), std::sin(angle)}; };
  int rays = 0, hits = 0;
  for (int pose = 0; pose < 6000; ++pose) {
    // Within a few cm of a vertex, a corner, a wall's middle or the disc, the rays mostly toward it.
    const mazes::Vec2 aim = pick();
    const double away = 2 * std::numbers::pi * uniform();
    const mazes::Vec2 c = aim + (3 + 4 * uniform()) * unit(away);
    if (mazes::clearance(maze, c) <= spec.radius + 1e-9) continue;
    w.place({c.x, c.y, 0});
    for (int k = 0; k < 8; ++k) {
      const mazes::Vec2 a = c + spec.radius * unit(2 * std::numbers::pi * uniform());
      mazes::Vec2 b = a + spec.ir_range * unit(away + std::numbers::pi + 2.5 * (uniform() - 0.5));
      if (k % 4 == 3) b = a + spec.ir_range * unit(2 * std::numbers::pi * uniform());
      if (k % 4 == 1) {  // at a vertex or corner, or half as far again
        const mazes::Vec2 v = pick();
        const double d = std::hypot(v.x - a.x, v.y - a.y);
        if (d > spec.ir_range / 1.5) continue;
        b = k % 8 == 1 ? v : a + 1.5 * (v - a);
      } else if (k % 4 == 2) {  // in a wall's or a side's direction
        b = uniform() < 0.5 ? mazes::Vec2{a.x + (uniform() < 0.5 ? -1 : 1) * spec.ir_range, a.y}
                            : mazes::Vec2{a.x, a.y + (uniform() < 0.5 ? -1 : 1) * spec.ir_range};
      }
      const double near = w.near_ray_fraction(a, b), box2d = w.ray_fraction(a, b);
      ASSERT_EQ(near, box2d) << fmt::format("ray ({}, {}) -> ({}, {}) from pose ({}, {})", a.x, a.y, b.x, b.y, c.x,
                                            c.y);
      ++rays;
      hits += box2d < 1.0;
    }
  }
  EXPECT_GT(rays, 15000);
  EXPECT_GT(hits, 2000);  // the test sees hits, not only misses
}

TEST(World, RaysAlongAWallAndThroughItsEndsEqualBox2D) {
  // A horizontal wall y = 50 from x = 40 to 80 and a box [100, 110] x [20, 30]: rays in the wall's line from
  // both sides, rays ending exactly on its ends, a ray grazing an end, and rays through and onto a box corner.
  const auto maze = arena(150, 100, {{{40, 50}, {80, 50}}}, {}, {{{100, 20}, {110, 30}}});
  engine::World w(maze, {});
  struct Case {
    Pose robot;
    mazes::Vec2 a, b;
  };
  const std::vector<Case> cases = {{{36, 50, 0}, {38.75, 50}, {43.75, 50}},
                                   {{84, 50, 0}, {81.25, 50}, {76.25, 50}},
                                   {{42, 54, 0}, {42, 51.25}, {40, 50}},
                                   {{78, 54, 0}, {78, 51.25}, {80, 50}},
                                   {{42, 54, 0}, {42, 51.25}, {38, 48.75}},
                                   {{36, 53, 0}, {38.75, 53}, {40, 50}},
                                   {{96, 16, 0}, {97.9445, 17.9445}, {101.5, 21.5}},
                                   {{96, 16, 0}, {97.9445, 17.9445}, {100, 20}},
                                   {{96, 34, 0}, {98.75, 34}, {100, 30}},
                                   {{60, 54, 0}, {60, 51.25}, {60, 46.25}}};
  for (const auto& [robot, a, b] : cases) {
    w.place(robot);
    EXPECT_EQ(w.near_ray_fraction(a, b), w.ray_fraction(a, b))
        << fmt::format("({}, {}) -> ({}, {})", a.x, a.y, b.x, b.y);
  }
  w.place({60, 54, 0});
  EXPECT_EQ(w.near_ray_fraction({60, 51.25}, {60, 46.25}), w.ray_fraction({60, 51.25}, {60, 46.25}));
  EXPECT_LT(w.ray_fraction({60, 51.25}, {60, 46.25}), 1.0);  // that one hits, at 1.25 of 5 cm
}
