// The OSMesa renderer: PNG size and decoding, where walls, start and end markers land, determinism, one context.
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "render/figure.hpp"
#include "render/png.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace evonav;
namespace fs = std::filesystem;
using evonav::testing::slurp;

namespace {

// No display anywhere in this test binary: OSMesa must not need one.
class NoDisplay : public ::testing::Environment {
 public:
  void SetUp() override { ::unsetenv("DISPLAY"); }
};
const auto* const kNoDisplay = ::testing::AddGlobalTestEnvironment(new NoDisplay);

mazes::Maze testing_maze() { return mazes::load_maze(evonav::testing::source("mazes/testing.json")); }

// A hand-made straight path from (10, 30) heading east, 2.5 cm per step, ending as `end`.
engine::EpisodeResult straight(int steps, engine::EndReason end, double y = 30.0) {
  engine::EpisodeResult r;
  for (int i = 0; i <= steps; ++i) {
    engine::StepRecord s;
    s.step = i;
    s.pose = {10.0 + 2.5 * i, y, 0.0};
    s.controller_class = i % 3;
    r.trajectory.push_back(s);
  }
  r.start = r.trajectory.front().pose;
  r.final_pose = r.trajectory.back().pose;
  r.steps = steps;
  r.end = end;
  return r;
}

std::string out(const std::string& name) { return ::testing::TempDir() + "evonav_render_" + name + ".png"; }

int brightness(const render::Image& img, std::array<int, 2> px) {
  const auto* p = img.at(px[0], px[1]);
  return (p[0] + p[1] + p[2]) / 3;
}

}  // namespace

TEST(Render, MazeFigureHasTheFrameSizeAndWallsWhereTheMazeSays) {
  const auto maze = testing_maze();
  render::FigureOptions o;
  const auto f = render::render_maze(maze, o, out("maze"));
  const auto img = render::read_png(out("maze"));
  EXPECT_EQ(img.width, f.width);
  EXPECT_EQ(img.height, f.height);
  EXPECT_EQ(img.width, static_cast<int>(70 + 100 * 10 + 270));
  // On the corridor wall (0,50)-(45,50), inside the solid box and disc: dark. Free space: near white.
  EXPECT_LT(brightness(img, f.pixel({20, 50})), 60);
  EXPECT_LT(brightness(img, f.pixel({67, 37})), 140);
  EXPECT_LT(brightness(img, f.pixel({45, 22})), 140);
  EXPECT_LT(brightness(img, f.pixel({100, 30})), 60);  // the border
  EXPECT_GT(brightness(img, f.pixel({25.5, 35.5})), 240);
  EXPECT_GT(brightness(img, f.pixel({90.5, 45.5})), 240);
  // The target dot is orange: red channel high, blue low.
  const auto* t = img.at(f.pixel({80, 10})[0], f.pixel({80, 10})[1]);
  EXPECT_GT(t[0], 180);
  EXPECT_LT(t[2], 80);
}

TEST(Render, StartArrowAndEndMarkerLandWhereTheTrajectorySays) {
  const auto maze = testing_maze();
  render::FigureOptions o;
  o.body_every = 0;
  render::PathSpec p;
  p.episode = straight(12, engine::EndReason::collision);  // ends at (40, 30)
  const auto f = render::render_paths(maze, {p}, o, out("markers"));
  const auto img = render::read_png(out("markers"));
  // The start arrow's shaft (ink) just ahead of (10, 30), the red collision cross on (40, 30).
  EXPECT_LT(brightness(img, f.pixel({12, 30})), 90);
  const auto* e = img.at(f.pixel({40, 30})[0], f.pixel({40, 30})[1]);
  EXPECT_GT(e[0], 150);
  EXPECT_LT(e[1], 80);
  // Far from the path: untouched background.
  EXPECT_GT(brightness(img, f.pixel({25.5, 15.5})), 240);
  // A reached target gets a star (gold: red and green high, blue low).
  p.episode = straight(12, engine::EndReason::reached);
  render::render_paths(maze, {p}, o, out("reached"));
  const auto r = render::read_png(out("reached"));
  const auto* s = r.at(f.pixel({40, 30})[0], f.pixel({40, 30})[1]);
  EXPECT_GT(s[0], 200);
  EXPECT_GT(s[1], 140);
  EXPECT_LT(s[2], 80);
}

TEST(Render, ClassColouringUsesOneColourPerClass) {
  const auto maze = testing_maze();
  render::FigureOptions o;
  o.body_every = 0;
  render::PathSpec p;
  p.episode = straight(12, engine::EndReason::budget);
  p.colour = render::PathColour::klass;
  const auto f = render::render_paths(maze, {p}, o, out("class"));
  const auto img = render::read_png(out("class"));
  // Segment j-1 -> j is drawn in the colour of step j's class (j % 3): segment 4 -> 5 in class 2, 6 -> 7 in
  // class 1 (both beyond the start arrow, which covers the first 6 cm).
  const auto c2 = render::categorical(2);
  const auto* px = img.at(f.pixel({10 + 2.5 * 4.5, 30})[0], f.pixel({10 + 2.5 * 4.5, 30})[1]);
  const auto c1 = render::categorical(1);
  const auto* q = img.at(f.pixel({10 + 2.5 * 6.5, 30})[0], f.pixel({10 + 2.5 * 6.5, 30})[1]);
  EXPECT_NEAR(q[0], c1.r * 255, 12);
  EXPECT_NEAR(q[1], c1.g * 255, 12);
  EXPECT_NEAR(px[0], c2.r * 255, 12);
  EXPECT_NEAR(px[1], c2.g * 255, 12);
  EXPECT_NEAR(px[2], c2.b * 255, 12);
}

TEST(Render, SameInputSameBytesAndTwoPathsDifferFromOne) {
  const auto maze = testing_maze();
  render::FigureOptions o;
  render::PathSpec a, b;
  a.episode = straight(20, engine::EndReason::budget);
  b.episode = straight(20, engine::EndReason::collision, 15.0);
  b.dashed = true;
  render::render_paths(maze, {a}, o, out("one_a"));
  render::render_paths(maze, {a}, o, out("one_b"));
  render::render_paths(maze, {a, b}, o, out("two"));
  EXPECT_EQ(slurp(out("one_a")), slurp(out("one_b")));
  EXPECT_NE(slurp(out("one_a")), slurp(out("two")));
  EXPECT_EQ(render::context_creations(), 1);  // one OSMesa context for every figure of the process
}

TEST(Render, ScaleChangesTheImageSize) {
  const auto maze = testing_maze();
  render::FigureOptions o;
  o.scale = 5;
  const auto f = render::render_maze(maze, o, out("small"));
  EXPECT_EQ(render::read_png(out("small")).width, f.width);
  EXPECT_EQ(f.width, static_cast<int>(70 + 100 * 5 + 270));
}

TEST(Render, UnwritablePathLeavesNothing) {
  const auto maze = testing_maze();
  EXPECT_THROW(render::render_maze(maze, {}, "/nonexistent/dir/m.png"), io::InputError);
  EXPECT_FALSE(fs::exists("/nonexistent/dir/m.png"));
}
