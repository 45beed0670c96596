// Reachability and shortest paths in configuration space, against geometry computed by hand.
#include "mazes/cspace.hpp"
#include "mazes/generate.hpp"
#include "mazes/tangent_graph.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

using namespace evonav;
using evonav::testing::arena;
using mazes::Vec2;

namespace {

constexpr double r = mazes::kDefaultClearance;  // 2.75 cm

mazes::Maze with_start(mazes::Maze m, Vec2 start) {
  m.starts = {{start, 0.0}};
  return m;
}

// Tangent length from a point at distance d from a circle of radius rho.
double tangent(double d, double rho) { return std::sqrt(d * d - rho * rho); }

// A wall across x = 50 with a door of width w centred at y = 30.
mazes::Maze door(double w) {
  return with_start(arena(100, 60, {{{50, 0}, {50, 30 - w / 2}}, {{50, 30 + w / 2}, {50, 60}}}, {{90, 30}}), {10, 30});
}

}  // namespace

TEST(Cspace, StraightCorridorIsTheDistanceLessTheTouchRadius) {
  const auto c = mazes::check_maze(with_start(arena(100, 20, {}, {{90, 10}}), {10, 10}));
  ASSERT_TRUE(c.reachable());
  const auto& p = c.pair(0, 0);
  EXPECT_NEAR(p.shortest_path_cm, 80.0 - r, 1e-9);
  EXPECT_TRUE(p.line_of_sight);
  EXPECT_EQ(p.turns, 0);
  EXPECT_NEAR(p.min_clearance_cm, 20.0, 1e-9);  // the corridor's width, wall to wall
  EXPECT_EQ(c.wall_count, 0);
  // The centre may be anywhere in [r, 100 - r] x [r, 20 - r]; the grid of points is 0.25 cm.
  EXPECT_NEAR(c.free_area_fraction, (100 - 2 * r) * (20 - 2 * r) / 2000.0, 1e-12);
}

TEST(Cspace, DiagonalIsNotOverstated) {
  const auto c = mazes::check_maze(with_start(arena(100, 60, {}, {{90, 50}}), {10, 10}));
  EXPECT_NEAR(c.pair(0, 0).shortest_path_cm, std::hypot(80, 40) - r, 1e-9);
}

TEST(Cspace, PathOverAWallEndWrapsItsCircle) {
  // A wall from (20, 0) up to (20, 40): from (10, 10) to (30, 10) the centre climbs round the wall's top end.
  const auto c = mazes::check_maze(with_start(arena(60, 60, {{{20, 0}, {20, 40}}}, {{30, 10}}), {10, 10}));
  const auto& p = c.pair(0, 0);
  ASSERT_TRUE(p.reachable);
  const double d = std::hypot(10, 30);
  const double sweep = 2 * std::numbers::pi - 2 * std::atan(10.0 / 30.0) - 2 * std::acos(r / d);
  EXPECT_NEAR(p.shortest_path_cm, 2 * tangent(d, r) + r * sweep - r, 1e-6);
  EXPECT_EQ(p.turns, 1);
  EXPECT_FALSE(p.line_of_sight);
  EXPECT_EQ(c.wall_count, 1);
}

TEST(Cspace, LCorridorAgainstHandGeometry) {
  // An L: up a corridor x in [0, 10] and right along y in [50, 60]; the inner corner is the box's (10, 50).
  auto m = arena(60, 60, {}, {{55, 55}}, {{{10, 0}, {60, 50}}});
  m.starts = {{{5, 5}, 0.0}};
  const auto c = mazes::check_maze(m);
  const auto& p = c.pair(0, 0);
  ASSERT_TRUE(p.reachable);
  // From (5, 5) tangent to the circle round (10, 50), its arc, and the tangent to (55, 55).
  const Vec2 corner{10, 50};
  const double d1 = std::hypot(5, 45), d2 = std::hypot(45, 5);
  const double a1 = std::atan2(5 - 50, 5 - 10), a2 = std::atan2(55 - 50, 55 - 10);  // directions from the corner
  const double t1 = a1 - std::acos(r / d1), t2 = a2 + std::acos(r / d2);          // tangent points' angles
  const double sweep = std::abs(std::remainder(t1 - t2, 2 * std::numbers::pi));
  (void)corner;
  EXPECT_NEAR(p.shortest_path_cm, tangent(d1, r) + tangent(d2, r) + r * sweep - r, 1e-6);
  EXPECT_EQ(p.turns, 1);
  // The corridors are 10 cm wide; the path crosses them at a slight slant.
  EXPECT_GE(p.min_clearance_cm, 10.0 - 1e-9);
  EXPECT_LE(p.min_clearance_cm, 10.05);
}

TEST(Cspace, PathRoundADiscAndRoundABox) {
  auto disc = arena(100, 60, {}, {{90, 30}}, {}, {{{50, 30}, 10}});
  disc.starts = {{{10, 30}, 0.0}};
  const double rho = 10 + r;
  const double sweep = std::numbers::pi - 2 * std::acos(rho / 40);
  EXPECT_NEAR(mazes::check_maze(disc).pair(0, 0).shortest_path_cm, 2 * tangent(40, rho) + rho * sweep - r, 1e-6);

  auto box = arena(100, 60, {}, {{90, 30}}, {{{40, 20}, {60, 40}}});
  box.starts = {{{10, 30}, 0.0}};
  const double d = std::hypot(30, 10);
  const double bend = std::atan2(10, 30) + std::asin(r / d);  // the tangent's slope, turned at each corner
  const auto& p = mazes::check_maze(box).pair(0, 0);
  EXPECT_NEAR(p.shortest_path_cm, 2 * tangent(d, r) + 20 + 2 * r * bend - r, 1e-6);
  EXPECT_EQ(p.turns, 2);  // 25 degrees at each corner
}

TEST(Cspace, ADoorJustWiderThanTheRobotPassesAndJustNarrowerDoesNot) {
  const auto wide = mazes::check_maze(door(2 * r + 0.1));
  ASSERT_TRUE(wide.reachable());
  EXPECT_NEAR(wide.pair(0, 0).shortest_path_cm, 80 - r, 1e-9);
  EXPECT_NEAR(wide.pair(0, 0).min_clearance_cm, 2 * r + 0.1, 1e-6);  // the door is the narrowest gap
  const auto narrow = mazes::check_maze(door(2 * r - 0.1));
  EXPECT_FALSE(narrow.reachable());
  EXPECT_EQ(narrow.sealed_starts(), std::vector<int>{0});
  // Off the door's axis the path bends through it.
  auto m = door(2 * r + 0.1);
  m.targets = {{90, 50}};
  m.starts = {{{10, 10}, 0.0}};
  const auto bent = mazes::check_maze(m);
  ASSERT_TRUE(bent.reachable());
  // The straight line passes 2.5 cm from a jamb, so the path is longer; through (40, 30) and (60, 30) is longer still.
  EXPECT_GT(bent.pair(0, 0).shortest_path_cm, std::hypot(80, 40) - r + 1e-3);
  EXPECT_LT(bent.pair(0, 0).shortest_path_cm, 2 * std::hypot(30, 20) + 20 - r);
  EXPECT_EQ(bent.pair(0, 0).turns, 0);  // it bends by less than 20 degrees at each jamb
  mazes::CheckOptions fine;
  fine.turn_threshold_deg = 1.0;
  EXPECT_EQ(mazes::check_maze(m, fine).pair(0, 0).turns, 2);
  // A larger robot does not fit the door that the Khepera passes.
  mazes::CheckOptions big;
  big.radius = 3.0;
  EXPECT_FALSE(mazes::check_maze(door(2 * r + 0.1), big).reachable());
}

TEST(Cspace, SealedStartAndTargetBehindAGap) {
  // The start inside a closed square of walls.
  auto sealed = arena(100, 60, {{{5, 5}, {25, 5}}, {{25, 5}, {25, 25}}, {{25, 25}, {5, 25}}, {{5, 25}, {5, 5}}},
                      {{50, 50}});
  sealed.starts = {{{15, 15}, 0.0}};
  const auto c = mazes::check_maze(sealed);
  EXPECT_FALSE(c.reachable());
  EXPECT_EQ(c.sealed_starts(), std::vector<int>{0});
  EXPECT_EQ(mazes::unreachable_message(c), "start 0 reaches no target");

  // Two targets: one in the open, one in a room whose only gap is 5 cm (narrower than the robot), then 8 cm.
  auto room = arena(100, 60, {{{70, 0}, {70, 20}}, {{70, 25}, {70, 60}}}, {{20, 40}, {85, 24}});
  room.starts = {{{10, 24}, 0.0}};
  const auto shut = mazes::check_maze(room);
  EXPECT_FALSE(shut.reachable());
  EXPECT_TRUE(shut.sealed_starts().empty());
  EXPECT_EQ(shut.unreachable_targets(), std::vector<int>{1});
  EXPECT_EQ(mazes::unreachable_message(shut), "target 1 cannot be reached from start 0");
  room.segments[1] = {{70, 28}, {70, 60}};
  const auto open = mazes::check_maze(room);
  EXPECT_TRUE(open.reachable());
  EXPECT_TRUE(open.pair(0, 1).line_of_sight);
  EXPECT_NEAR(open.pair(0, 1).shortest_path_cm, 75 - r, 1e-9);
  EXPECT_NEAR(open.pair(0, 1).min_clearance_cm, 8.0, 1e-6);
}

TEST(Cspace, ATargetInAPocketNarrowerThanTheRobotIsReachedByTouch) {
  // A pocket x in [40, 45], y in [26.5, 33.5] whose mouth at x = 45 is 32.6 - 27.4 = 5.2 cm, narrower than the robot.
  auto m = arena(80, 60,
                 {{{40, 26.5}, {40, 33.5}}, {{40, 33.5}, {45, 33.5}}, {{40, 26.5}, {45, 26.5}}, {{45, 33.5}, {45, 32.6}},
                  {{45, 26.5}, {45, 27.4}}},
                 {{44, 30}});
  m.starts = {{{70, 30}, std::numbers::pi}};
  const auto c = mazes::check_maze(m);
  ASSERT_TRUE(c.reachable()) << mazes::unreachable_message(c);
  const auto& p = c.pair(0, 0);
  // Driving along y = 30 the robot touches the target with its centre at x = 44 + r = 46.75, where the mouth's
  // jambs (45, 32.6) and (45, 27.4) are hypot(1.75, 2.6) = 3.13 cm > r away.
  const double touch_x = 44 + r;
  ASSERT_GT(std::hypot(touch_x - 45, 2.6), r);
  EXPECT_NEAR(p.shortest_path_cm, 70 - touch_x, 1e-9);  // 23.25
  EXPECT_EQ(p.turns, 0);
  EXPECT_NEAR(p.path.back().x, touch_x, 1e-9);
  // The widest way is capped where it touches: the centre at (46.75, 30) is 3.13 cm from the jambs.
  EXPECT_NEAR(p.min_clearance_cm, 2 * std::hypot(touch_x - 45, 2.6), 1e-5);
  // Random starts are checked by the same rule: a point outside the pocket reaches the target by touch.
  EXPECT_EQ(mazes::reachable_points(m, {{70, 30}, {60, 10}}), (std::vector<bool>{true, true}));
}

TEST(Cspace, ATargetBehindAWallEndIsEnteredAtTheTouchCircleCorner) {
  // A wall along y = 30 from x = 0 to 50; the target (48, 27) sits under its end, 3 cm below it: its touch circle is
  // cut by the wall's grown boundary (y = 30 - r). From (48, 50) above the wall the centre rounds the wall end's
  // circle and enters the touch disc where that circle meets the touch circle, not on the way to the target's centre.
  auto m = arena(100, 60, {{{0, 30}, {50, 30}}}, {{48, 27}});
  m.starts = {{{48, 50}, 0.0}};
  const auto c = mazes::check_maze(m);
  ASSERT_TRUE(c.reachable());
  // The corner: on the circle of radius r round (50, 30) and at r from (48, 27), on the far side from the wall.
  const Vec2 e{50, 30}, t{48, 27};
  const double d = std::hypot(2, 3), a = d / 2, h = std::sqrt(r * r - a * a);
  const Vec2 mid{(e.x + t.x) / 2, (e.y + t.y) / 2}, n{3 / d, -2 / d};  // normal of e-t, pointing right and down
  const Vec2 corner{mid.x + h * n.x, mid.y + h * n.y};
  // The way: the tangent from the start to the end's circle, then its arc to the corner.
  const double ds = std::hypot(48 - 50, 50 - 30);
  const double ts = std::atan2(50 - 30, 48 - 50) - std::acos(r / ds);  // tangent point's angle, on the right side
  const double tc = std::atan2(corner.y - 30, corner.x - 50);
  const double expect = tangent(ds, r) + r * std::abs(std::remainder(ts - tc, 2 * std::numbers::pi));
  EXPECT_NEAR(c.pair(0, 0).shortest_path_cm, expect, 1e-6);
  EXPECT_NEAR(c.pair(0, 0).path.back().x, corner.x, 1e-6);
  EXPECT_NEAR(c.pair(0, 0).path.back().y, corner.y, 1e-6);
}

TEST(Cspace, ADoorCrossedAtAnAngleIsItsWidthFromEveryApproach) {
  // A 10 cm door in a wall at x = 50 (y in [25, 35]); starts far from it on both sides of its axis.
  auto m = arena(100, 60, {{{50, 0}, {50, 25}}, {{50, 35}, {50, 60}}}, {{90, 8}});
  m.starts = {{{10, 52}, 0.0}, {{10, 8}, 0.0}, {{20, 40}, 0.0}, {{10, 30}, 0.0}};
  const auto c = mazes::check_maze(m);
  ASSERT_TRUE(c.reachable());
  // Every start and the target's touch region keep more than 8 cm from the walls, so the door is the narrowest point:
  // a disc wider than 10 cm cannot pass between the jambs (50, 25) and (50, 35).
  for (int s = 0; s < 4; ++s) EXPECT_NEAR(c.pair(s, 0).min_clearance_cm, 10.0, 1e-6) << "start " << s;
  // The maze's own measure is that of start 0.
  EXPECT_NEAR(mazes::measures_of(c, r).min_clearance_cm, 10.0, 1e-6);
  // A start in a corridor narrower than the door: the corridor is the narrowest point.
  auto corridor = m;
  corridor.segments.push_back({{0, 44}, {30, 44}});
  corridor.segments.push_back({{0, 52}, {30, 52}});
  corridor.starts = {{{10, 48}, 0.0}};
  EXPECT_NEAR(mazes::check_maze(corridor).pair(0, 0).min_clearance_cm, 8.0, 1e-6);
}

TEST(Cspace, TheBundledMazesAreReachable) {
  for (const auto* f : {"mazes/training.json", "mazes/testing.json"}) {
    const auto c = mazes::check_maze(mazes::load_maze(evonav::testing::source(f)));
    EXPECT_TRUE(c.reachable()) << f << ": " << mazes::unreachable_message(c);
  }
}

TEST(Cspace, TheFreeAreaCountedRowByRowIsThePointByPointCount) {
  // free_grid_points against free_point at every point of the grid: generated mazes of each family (walls level and
  // upright, boxes, discs), the bundled mazes (oblique walls among them), and an arena whose walls, box and disc put
  // grid points exactly on the grown boundaries and rows on their tangents.
  std::vector<mazes::Maze> all;
  for (const char* family : {"grid", "rooms", "pillars", "corridors"}) {
    for (std::uint64_t seed = 0; seed < 6; ++seed) all.push_back(mazes::generate_maze(family, seed).maze);
  }
  for (const char* file : {"mazes/training.json", "mazes/testing.json", "mazes/suite/zigzag.json",
                           "mazes/suite/cross.json", "tests/mazes/diagonal-door.json"})
    all.push_back(mazes::load_maze(evonav::testing::source(file)));
  // The limit is r - 1e-7 and the points lie at 0.125 + 0.25 k: the upright wall's stretch ends 1e-7 from points, and
  // the level wall's rows at y = 10.125 and the disc's at y = 45.375 pass it a hair inside the limit (a tangent).
  const double hair = 2.75 - 1.000001e-7;
  all.push_back(arena(100, 60, {{{22.875, 10}, {22.875, 40}}, {{40, 10.125 + hair}, {70, 10.125 + hair}}}, {{90, 30}},
                      {{{60.0, 30.0}, {64.0, 34.0}}}, {{{30.125, 45.375 + 2.0 + hair}, 2.0}}));
  for (const auto& m : all) {
    const mazes::TangentGraph g(m, r);
    for (const auto& [nx, ny] : std::vector<std::pair<int, int>>{{400, 240}, {397, 251}, {64, 41}}) {
      long want = 0;
      for (int i = 0; i < nx; ++i) {
        for (int j = 0; j < ny; ++j) want += g.free_point({(i + 0.5) * m.width / nx, (j + 0.5) * m.height / ny});
      }
      EXPECT_EQ(g.free_grid_points(nx, ny), want) << m.name << " " << nx << "x" << ny;
    }
  }
}
