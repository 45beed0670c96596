// Geodesic distance fields against shortest paths worked out by hand: open ground, an L around a wall's end, doors
// wider and narrower than the robot, and a target touched through a mouth narrower than the robot. The field may
// read at most one cell short (a cell's centre stands for its square) and at most 2.75% plus two cells long (the
// 16 directions of the grid, and the lookup from a cell's centre), as mazes/distance_field.hpp states.
#include "mazes/cspace.hpp"
#include "mazes/distance_field.hpp"
#include "mazes/generate.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <queue>
#include <vector>

using namespace evonav::mazes;

namespace {

constexpr double kR = 2.75;  // the robot's radius and touch radius (A5)

// The field's value at p lies within the bounds of its exact geodesic.
void expect_near_geodesic(const DistanceField& f, int t, Vec2 p, double exact) {
  const double h = f.cell(), d = f.distance(t, p);
  EXPECT_GE(d, exact - h) << "at (" << p.x << ", " << p.y << ")";
  EXPECT_LE(d, exact * (1.0 + DistanceField::kDirectionError) + 2.0 * h) << "at (" << p.x << ", " << p.y << ")";
}

}  // namespace

TEST(DistanceField, OpenGroundIsTheStraightLineLessTheTouchRadius) {
  const auto m = evonav::testing::arena(100, 60, {}, {{80, 30}});
  const DistanceField f(m, kR, kR);
  EXPECT_EQ(f.columns(), 200);
  EXPECT_EQ(f.rows(), 120);
  expect_near_geodesic(f, 0, {20, 30}, 60.0 - kR);                      // along a grid axis
  expect_near_geodesic(f, 0, {20, 10}, std::hypot(60.0, 20.0) - kR);    // between grid directions
  expect_near_geodesic(f, 0, {60, 50}, std::hypot(20.0, 20.0) - kR);    // on a diagonal
  EXPECT_EQ(f.distance(0, {80.2, 30.1}), f.distance(0, {80.2, 30.1}));  // the same every time
  EXPECT_LE(f.distance(0, {80.2, 30.1}), f.cell());                     // inside the touch disc
  EXPECT_EQ(f.distance(0, {1.0, 30}), DistanceField::kInfinity);        // the disc would cross the border
  EXPECT_EQ(f.distance(0, {-5.0, 30}), DistanceField::kInfinity);       // off the arena
}

TEST(DistanceField, AnLAroundAWallsEndFollowsTheTangentsAndTheArc) {
  // A wall from (30, 0) up to (30, 40) between S = (10, 10) and T = (50, 10). The way goes round the end C = (30, 40),
  // grown by r: a tangent from S to the circle of radius r about C, the arc over the top, a tangent down towards T,
  // less the touch radius. |SC| = |TC| = sqrt(20^2 + 30^2); each tangent is sqrt(|SC|^2 - r^2); the arc spans
  // 2 pi - (the angle SCT) - 2 acos(r / |SC|).
  const auto m = evonav::testing::arena(60, 60, {{{30, 0}, {30, 40}}}, {{50, 10}});
  const double sc = std::hypot(20.0, 30.0), tangent = std::sqrt(sc * sc - kR * kR);
  const double sct = 2.0 * std::atan(20.0 / 30.0);
  const double arc = kR * (2.0 * std::numbers::pi - sct - 2.0 * std::acos(kR / sc));
  const double exact = 2.0 * tangent + arc - kR;
  EXPECT_NEAR(exact, 74.977, 1e-3);
  // The tangent graph of `maze check` gives the same length.
  auto with_start = m;
  with_start.starts = {{{10, 10}, 0.0}};
  CheckOptions o;
  o.radius = kR;
  EXPECT_NEAR(check_maze(with_start, o).pairs.at(0).shortest_path_cm, exact, 1e-6);
  const DistanceField f(m, kR, kR);
  expect_near_geodesic(f, 0, {10, 10}, exact);
  // The straight line would be 40 - r: the field is nearly twice that, since the wall is in the way.
  EXPECT_GT(f.distance(0, {10, 10}), 1.8 * (40.0 - kR));
}

TEST(DistanceField, ADoorWiderThanTheRobotLetsTheWayThroughAndANarrowerOneDoesNot) {
  // A wall across x = 50 with a door from y = 25 to y = 35 (10 cm); the target straight through it.
  const auto open = evonav::testing::arena(100, 60, {{{50, 0}, {50, 25}}, {{50, 35}, {50, 60}}}, {{90, 30}});
  const DistanceField f(open, kR, kR);
  expect_near_geodesic(f, 0, {10, 30}, 80.0 - kR);
  // From (10, 52) the way bends at the door's upper post, (50, 35) grown by r: a tangent, a short arc, a tangent.
  auto from_corner = open;
  from_corner.starts = {{{10, 52}, 0.0}};
  CheckOptions o;
  o.radius = kR;
  const double exact = check_maze(from_corner, o).pairs.at(0).shortest_path_cm;
  EXPECT_GT(exact, std::hypot(80.0, 22.0) - kR);  // longer than the straight line, which crosses the wall
  expect_near_geodesic(f, 0, {10, 52}, exact);
  // A 4.5 cm door is narrower than the robot (5.5 cm): no way leads to the target.
  const auto shut = evonav::testing::arena(100, 60, {{{50, 0}, {50, 27.75}}, {{50, 32.25}, {50, 60}}}, {{90, 30}});
  const DistanceField g(shut, kR, kR);
  EXPECT_EQ(g.distance(0, {10, 30}), DistanceField::kInfinity);
  EXPECT_LT(g.distance(0, {70, 30}), 20.0);  // on the target's side it is finite
}

TEST(DistanceField, ATargetInAPocketIsReachedByTouchThroughItsMouth) {
  // The pocket of tests/mazes/touch-pocket.json: the target (44, 30) sits inside a 5.2 cm mouth; the robot touches it
  // with its centre at x = 44 + r = 46.75 on y = 30, 23.25 cm from the start (70, 30).
  const auto m = load_maze(evonav::testing::source("tests/mazes/touch-pocket.json"));
  const DistanceField f(m, kR, kR);
  expect_near_geodesic(f, 0, {70, 30}, 70.0 - 46.75);
  EXPECT_FALSE(f.free(static_cast<int>(44.0 / f.cell()), static_cast<int>(30.0 / f.cell())));  // the pocket is shut
}

namespace {

// The field of target t on f's free cells by Dijkstra's algorithm with a binary heap, written out: the 16 moves, a
// knight move only over two free cells, and the cells within two of the touch disc starting at their straight-line
// distance to it.
std::vector<double> heap_field(const DistanceField& f, Vec2 target, double touch) {
  const double h = f.cell();
  const int nx = f.columns(), ny = f.rows();
  const auto at = [nx](int i, int j) { return static_cast<std::size_t>(j) * nx + i; };
  std::vector<double> d(static_cast<std::size_t>(nx) * ny, DistanceField::kInfinity);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const double r = distance(Vec2{(i + 0.5) * h, (j + 0.5) * h}, target);
      if (!f.free(i, j) || r > touch + 2.0 * h) continue;
      d[at(i, j)] = std::max(0.0, r - touch);
      queue.push({d[at(i, j)], at(i, j)});
    }
  }
  const int moves[16][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1}, {1, 1},  {1, -1}, {-1, 1},  {-1, -1},
                            {1, 2}, {2, 1},  {-1, 2}, {-2, 1}, {1, -2}, {2, -1}, {-1, -2}, {-2, -1}};
  while (!queue.empty()) {
    const auto [du, u] = queue.top();
    queue.pop();
    if (du > d[u]) continue;
    const int ui = static_cast<int>(u % nx), uj = static_cast<int>(u / nx);
    for (const auto& mv : moves) {
      const int vi = ui + mv[0], vj = uj + mv[1];
      if (vi < 0 || vj < 0 || vi >= nx || vj >= ny || !f.free(vi, vj)) continue;
      const int steps = std::abs(mv[0]) + std::abs(mv[1]);
      if (steps == 3) {
        const bool tall = std::abs(mv[1]) == 2;
        if (!f.free(ui + (tall ? 0 : mv[0] / 2), uj + (tall ? mv[1] / 2 : 0)) ||
            !f.free(ui + (tall ? mv[0] : mv[0] / 2), uj + (tall ? mv[1] / 2 : mv[1])))
          continue;
      }
      const double dv = du + (steps == 1 ? 1.0 : steps == 2 ? std::sqrt(2.) : std::sqrt(5.)) * h;
      if (dv < d[at(vi, vj)]) {
        d[at(vi, vj)] = dv;
        queue.push({dv, at(vi, vj)});
      }
    }
  }
  return d;
}

}  // namespace

TEST(DistanceField, TheBucketQueueGivesTheHeapsFieldToTheBit) {
  // Every cell of every target's field of generated mazes of each family, and of a hand-made one with three targets,
  // against the binary-heap Dijkstra above: the distances are the one fixed point of the same sums.
  std::vector<Maze> mazes;
  for (const char* family : {"grid", "rooms", "pillars", "corridors"}) {
    for (std::uint64_t seed : {1, 2, 3}) mazes.push_back(generate_maze(family, seed).maze);
  }
  mazes.push_back(evonav::testing::arena(100, 60, {{{50, 0}, {50, 25}}, {{50, 35}, {50, 60}}},
                                         {{90, 30}, {10.3, 7.7}, {71.1, 52.9}}));
  for (const auto& m : mazes) {
    for (const double cell : {0.5, 0.37}) {
      const DistanceField f(m, kR, kR, cell);
      for (int t = 0; t < f.targets(); ++t) {
        const auto want = heap_field(f, m.targets[static_cast<std::size_t>(t)], kR);
        int differ = 0;
        for (int j = 0; j < f.rows(); ++j) {
          for (int i = 0; i < f.columns(); ++i) {
            const double got = f.distance(t, {(i + 0.5) * cell, (j + 0.5) * cell});
            differ += got == want[static_cast<std::size_t>(j) * f.columns() + i] ? 0 : 1;
          }
        }
        EXPECT_EQ(differ, 0) << m.name << " cell " << cell << " target " << t;
      }
    }
  }
}
