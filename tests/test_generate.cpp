// The seeded maze families: the same bytes per seed, every maze valid and reachable, parameters respected.
#include "mazes/cspace.hpp"
#include "mazes/generate.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <mutex>

using namespace evonav;
using evonav::testing::input_error;

namespace {

std::vector<std::string> family_names() {
  std::vector<std::string> v;
  for (const auto& f : mazes::maze_families()) v.push_back(f.name);
  return v;
}

// The files of seeds 1..n, generated on `threads` threads.
std::vector<std::string> texts(const std::string& family, int n, int threads, const mazes::MazeParams& p = {}) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  std::vector<std::string> out(n);
  tbb::parallel_for(0, n, [&](int i) { out[i] = mazes::maze_text(mazes::generate_maze(family, 1 + i, p).maze); });
  return out;
}

}  // namespace

TEST(Generate, TheFourFamiliesExist) {
  EXPECT_EQ(family_names(), (std::vector<std::string>{"grid", "rooms", "pillars", "corridors"}));
}

TEST(Generate, SameSeedSameBytesAtAnyThreadCount) {
  for (const auto& f : family_names()) {
    const auto one = texts(f, 12, 1), two = texts(f, 12, 2);
    EXPECT_EQ(one, two) << f;
    EXPECT_NE(one[0], one[1]) << f << ": two seeds gave the same maze";
  }
}

TEST(Generate, EveryMazeOfTwoHundredSeedsLoadsAndIsReachable) {
  for (const auto& f : family_names()) {
    int retried = 0;
    for (int seed = 0; seed < 200; ++seed) {
      const auto g = mazes::generate_maze(f, seed);
      retried += g.attempt > 0 ? 1 : 0;
      // The file as written reads back through the loader, the same maze.
      const auto text = mazes::maze_text(g.maze);
      const auto back = mazes::parse_maze(nlohmann::json::parse(text), f);
      EXPECT_EQ(mazes::maze_text(back), text) << f << " " << seed;
      const auto c = mazes::check_maze(back);
      ASSERT_TRUE(c.reachable()) << f << " " << seed << ": " << mazes::unreachable_message(c);
      ASSERT_TRUE(back.generator && back.measures);
      EXPECT_EQ(back.generator->family, f);
      EXPECT_EQ(back.generator->seed, static_cast<std::uint64_t>(seed));
      EXPECT_EQ(back.name, f + "-" + std::to_string(seed));
      EXPECT_DOUBLE_EQ(back.measures->shortest_path_cm, c.pair(0, 0).shortest_path_cm);
      EXPECT_EQ(back.measures->wall_count, c.wall_count);
    }
    EXPECT_LT(retried, 100) << f << ": most seeds needed a retry";
  }
}

TEST(Generate, AMazeMadeForItsWallsIsTheMeasuredOneWithoutItsMeasures) {
  // Measured::walls takes the same tries and checks: the same sub-seed and the same file but for "measures", at
  // settings where some seeds need a retry (a 11 cm grid: narrow corridors; four starts and targets in the rooms).
  const std::vector<std::pair<std::string, mazes::MazeParams>> kinds = {{"grid", {}},
                                                                        {"grid", {{"cell", 11}, {"loops", 0.3}}},
                                                                        {"rooms", {}},
                                                                        {"rooms", {{"starts", 2}, {"targets", 2}}},
                                                                        {"pillars", {{"density", 0.3}}},
                                                                        {"corridors", {}}};
  int retried = 0;
  for (const auto& [family, params] : kinds) {
    for (int seed = 0; seed < 40; ++seed) {
      const auto all = mazes::generate_maze(family, seed, params);
      const auto walls = mazes::generate_maze(family, seed, params, mazes::kDefaultClearance, mazes::Measured::walls);
      retried += all.attempt > 0 ? 1 : 0;
      EXPECT_EQ(walls.attempt, all.attempt) << family << " " << seed;
      EXPECT_FALSE(walls.maze.measures) << family << " " << seed;
      auto stripped = all.maze;
      stripped.measures.reset();
      EXPECT_EQ(mazes::maze_text(walls.maze), mazes::maze_text(stripped)) << family << " " << seed;
    }
  }
  EXPECT_GT(retried, 0);  // the retries were taken alike, not only the first tries
}

TEST(Generate, EveryStartIsAtLeastTheLeastPathFromEveryTarget) {
  // Two starts and two targets, where a second start could fall beside a target; 1,000 seeds of every family.
  for (const auto& f : family_names()) {
    std::atomic<int> close{0};
    double least = 1e9;
    std::mutex m;
    tbb::parallel_for(0, 1000, [&](int seed) {
      const auto g = mazes::generate_maze(f, seed, {{"starts", 2}, {"targets", 2}});
      mazes::CheckOptions o;
      o.clearances = mazes::CheckOptions::Clearances::none;
      for (const auto& p : mazes::check_maze(g.maze, o).pairs) {
        if (p.shortest_path_cm < mazes::kMinStartPathCm) ++close;
        std::lock_guard lock(m);
        least = std::min(least, p.shortest_path_cm);
      }
    });
    EXPECT_EQ(close.load(), 0) << f;
    EXPECT_GE(least, 20.0) << f;
  }
}

TEST(Generate, ParametersAreRespected) {
  // A grid of 30 cm cells in a 150 x 90 arena: walls on the 30 cm lines only, two starts and three targets.
  const auto g = mazes::generate_maze("grid", 7, {{"width", 150}, {"height", 90}, {"cell", 30}, {"starts", 2}, {"targets", 3}})
                     .maze;
  EXPECT_EQ(g.width, 150);
  EXPECT_EQ(g.height, 90);
  EXPECT_EQ(g.starts.size(), 2u);
  EXPECT_EQ(g.targets.size(), 3u);
  for (const auto& s : g.segments) {
    for (double v : {s.a.x, s.a.y, s.b.x, s.b.y}) EXPECT_EQ(std::fmod(v, 30.0), 0.0);
  }
  // A perfect maze of 5 x 3 cells has 22 inner edges, 14 of them opened; loops = 1 opens every one.
  double walls = 0;
  for (const auto& s : mazes::generate_maze("grid", 3, {{"cell", 20}}).maze.segments) walls += mazes::distance(s.a, s.b);
  EXPECT_DOUBLE_EQ(walls, (22 - 14) * 20.0);
  EXPECT_TRUE(mazes::generate_maze("grid", 3, {{"loops", 1}}).maze.segments.empty());
  // The default 12 cm cells: 8 x 5 cells of 12.5 x 12 cm, 67 inner edges, 39 of them opened: 28 cell walls.
  double cell_walls = 0;
  for (const auto& s : mazes::generate_maze("grid", 3).maze.segments)
    cell_walls += s.a.x == s.b.x ? std::abs(s.b.y - s.a.y) / 12.0 : std::abs(s.b.x - s.a.x) / 12.5;
  EXPECT_NEAR(cell_walls, 28.0, 1e-9);

  // Doorways of the rooms are the width asked for: every wall gap along a dividing line is 9 cm or a room corner.
  const auto r = mazes::generate_maze("rooms", 5, {{"door", 9}, {"rooms_x", 2}, {"rooms_y", 1}, {"jitter", 0}}).maze;
  ASSERT_EQ(r.segments.size(), 2u);  // one dividing wall at x = 50, split by one door
  EXPECT_EQ(r.segments[0].a.x, 50);
  EXPECT_NEAR(r.segments[1].a.y - r.segments[0].b.y, 9.0, 1e-9);

  // Pillars cover about the density asked for, with sizes in range.
  const auto p = mazes::generate_maze("pillars", 2, {{"density", 0.2}, {"size_min", 5}, {"size_max", 10}}).maze;
  double area = 0;
  for (const auto& b : p.boxes) {
    EXPECT_GE(b.hi.x - b.lo.x, 5 - 1e-9);
    EXPECT_LE(b.hi.x - b.lo.x, 10 + 1e-9);
    area += (b.hi.x - b.lo.x) * (b.hi.y - b.lo.y);
  }
  for (const auto& c : p.circles) {
    EXPECT_GE(2 * c.radius, 5 - 1e-9);
    EXPECT_LE(2 * c.radius, 10 + 1e-9);
    area += std::numbers::pi * c.radius * c.radius;
  }
  EXPECT_GE(area, 0.2 * 6000);
  EXPECT_LT(area, 0.2 * 6000 + 100);  // the last obstacle placed passes the density by at most its own area

  // The corridor: its wall 10 cm below the top, the start inside it.
  const auto c = mazes::generate_maze("corridors", 4, {{"corridor", 12}}).maze;
  EXPECT_EQ(c.segments[0].a.y, 48);
  EXPECT_EQ(c.starts[0].position.y, 54);
}

TEST(Generate, BadParametersNameTheParameterAndTheRange) {
  EXPECT_EQ(input_error([] { mazes::maze_family("spiral"); }),
            "maze family 'spiral' is unknown (allowed: grid, rooms, pillars, corridors)");
  EXPECT_EQ(input_error([] { mazes::generate_maze("grid", 1, {{"cells", 20}}); }),
            "grid: parameter 'cells' is unknown (allowed: width, height, targets, starts, cell, loops)");
  EXPECT_EQ(input_error([] { mazes::generate_maze("grid", 1, {{"cell", 5}}); }), "grid: cell = 5: allowed 11 to 200");
  EXPECT_EQ(input_error([] { mazes::generate_maze("grid", 1, {{"targets", 1.5}}); }),
            "grid: targets = 1.5: allowed whole numbers 1 to 20");
  EXPECT_NE(input_error([] { mazes::generate_maze("grid", 1, {{"width", 30}, {"height", 30}, {"cell", 20}}); })
                .find("1 cells or rooms cannot hold 2 starts and targets"),
            std::string::npos);
  // Small pillars packed so densely that some of 20 targets are cut off from some of 8 starts in every try.
  const auto msg = input_error([] {
    mazes::generate_maze("pillars", 1, {{"width", 40}, {"height", 30}, {"density", 0.35}, {"size_min", 3},
                                        {"size_max", 4}, {"targets", 20}, {"starts", 8}});
  });
  EXPECT_NE(msg.find("in 20 tries"), std::string::npos) << msg;
}
