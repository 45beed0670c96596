// Animations: which steps get frames, where the robot, its rays and cones land in a frame, the GIF's frames, size,
// delays and bytes, and the MP4 encoder's failure modes.
#include "io/json_fields.hpp"
#include "render/animation.hpp"
#include "render/gif.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

using namespace evonav;
namespace fs = std::filesystem;
using evonav::testing::kDeg;

namespace {

class NoDisplay : public ::testing::Environment {
 public:
  void SetUp() override { ::unsetenv("DISPLAY"); }
};
const auto* const kNoDisplay = ::testing::AddGlobalTestEnvironment(new NoDisplay);

// An empty 100 x 60 cm arena without targets.
mazes::Maze empty_arena() {
  auto m = evonav::testing::arena(100, 60);
  m.targets.clear();
  return m;
}

// A straight path from (10, 30) heading east, 2.5 cm per step; every step's inputs are `x`.
render::AnimationSpec straight(int steps, controllers::Inputs x = {}) {
  render::AnimationSpec spec;
  for (int i = 0; i <= steps; ++i) {
    engine::StepRecord s;
    s.step = i;
    s.pose = {10.0 + 2.5 * i, 30.0, 0.0};
    if (i > 0) s.inputs = x, s.controller_class = i % 3, s.f1_term = 0.5, s.wheel_left = s.wheel_right = 0.5;
    spec.episode.trajectory.push_back(s);
  }
  spec.episode.steps = steps;
  spec.episode.final_pose = spec.episode.trajectory.back().pose;
  spec.max_steps = steps;
  return spec;
}

std::string out(const std::string& name) { return ::testing::TempDir() + "evonav_animation_" + name; }

const std::uint8_t* pixel_at(const render::Image& im, const render::Frame& f, mazes::Vec2 w) {
  const auto px = f.pixel(w);
  return im.at(px[0], px[1]);
}

// The robot disc's fill colour, within `tolerance` per channel (a GIF maps it to its nearest palette entry).
bool is_robot_fill(const std::uint8_t* p, int tolerance) {
  return std::abs(p[0] - 204) <= tolerance && std::abs(p[1] - 219) <= tolerance && std::abs(p[2] - 242) <= tolerance;
}

render::AnimationOptions no_panel() {
  render::AnimationOptions o;
  o.width = 800;
  o.height = 500;
  o.panel = false;
  return o;
}

}  // namespace

TEST(Animation, FramesEveryKStepsAndAlwaysTheLast) {
  EXPECT_EQ(render::animation_steps(10, 3), (std::vector<int>{0, 3, 6, 9, 10}));
  EXPECT_EQ(render::animation_steps(9, 3), (std::vector<int>{0, 3, 6, 9}));
  EXPECT_EQ(render::animation_steps(0, 5), (std::vector<int>{0}));
  EXPECT_EQ(render::animation_steps(4, 1), (std::vector<int>{0, 1, 2, 3, 4}));
}

TEST(Animation, ArenaFitsTheFrameBesideThePanel) {
  const auto maze = empty_arena();
  render::AnimationOptions o;  // 720 x 400 with the 210-pixel panel
  const auto f = render::animation_frame_geometry(maze, o);
  // Width left for the arena: 720 - 210 - 24 = 486 px; height: 400 - 24 - 24 = 352 px; 100 x 60 cm fits 4.86 px/cm.
  EXPECT_NEAR(f.scale, 4.86, 1e-9);
  EXPECT_LE(f.left + maze.width * f.scale, 720 - 210);
  EXPECT_GE(f.bottom, 12);
}

TEST(Animation, RobotDiscSitsAtThePoseOfItsStep) {
  const auto maze = empty_arena();
  const auto spec = straight(20);
  const auto o = no_panel();
  const auto f = render::animation_frame_geometry(maze, o);
  for (int step : {0, 7, 20}) {
    const auto im = render::animation_frame(maze, spec, o, step);
    ASSERT_EQ(im.width, 800);
    ASSERT_EQ(im.height, 500);
    const mazes::Vec2 at{10.0 + 2.5 * step, 30.0};
    // Half a radius behind the centre (the heading line runs ahead of it): the disc's fill.
    EXPECT_TRUE(is_robot_fill(pixel_at(im, f, at - mazes::Vec2{0.5 * 2.75, 0}), 2)) << "step " << step;
    // 10 cm ahead of the robot, on the way it has not gone yet: the arena's floor, no robot.
    EXPECT_FALSE(is_robot_fill(pixel_at(im, f, at + mazes::Vec2{10, 0}), 20)) << "step " << step;
  }
}

TEST(Animation, IrRayEndsWhereItsReadingPutsTheWall) {
  const auto maze = empty_arena();
  controllers::Inputs x{};
  x[2] = 0.6;  // sensor 2 (phi 13 deg, psi 10 deg) reads 0.6: a wall 2 cm away, of its 5 cm range
  const auto spec = straight(4, x);
  const auto o = no_panel();
  const auto f = render::animation_frame_geometry(maze, o);
  const auto im = render::animation_frame(maze, spec, o, 2);  // pose (15, 30), heading 0
  const mazes::Vec2 origin{15 + 2.75 * std::cos(13 * kDeg), 30 + 2.75 * std::sin(13 * kDeg)};
  const mazes::Vec2 dir{std::cos(10 * kDeg), std::sin(10 * kDeg)};
  const auto* mid = pixel_at(im, f, origin + 1.0 * dir);
  EXPECT_GT(mid[0], 150);  // the strong red of a ray that sees something
  EXPECT_LT(mid[1], 90);
  const auto* beyond = pixel_at(im, f, origin + 3.5 * dir);
  EXPECT_GT(beyond[1], 150) << "the ray must stop at 2 cm";
}

TEST(Animation, TargetConeReachesTheDistanceItsReadingImplies) {
  const auto maze = empty_arena();
  controllers::Inputs x{};
  x[8 + 2] = 0.5;  // target sensor 2 sees a target 50 cm away, in its 30-degree cone about psi = 10 deg
  const auto spec = straight(4, x);
  const auto o = no_panel();
  const auto f = render::animation_frame_geometry(maze, o);
  const auto im = render::animation_frame(maze, spec, o, 2);
  const mazes::Vec2 origin{15 + 2.75 * std::cos(13 * kDeg), 30 + 2.75 * std::sin(13 * kDeg)};
  const mazes::Vec2 dir{std::cos(10 * kDeg), std::sin(10 * kDeg)};
  const auto* inside = pixel_at(im, f, origin + 25.0 * dir);
  const auto* outside = pixel_at(im, f, origin + 60.0 * dir);
  EXPECT_LT(inside[2], 215) << "tinted by the cone";
  EXPECT_GT(outside[2], 240) << "past the target's distance: the floor";
  EXPECT_GT(inside[0], inside[2] + 20) << "the targets' orange";
}

TEST(Animation, GifHasAFrameEveryKStepsItsSizeAndTheRobotWhereTheTrajectorySays) {
  const auto maze = empty_arena();
  const auto spec = straight(20);
  auto o = no_panel();
  o.frame_every = 4;
  o.fps = 5;
  const auto path = out("straight.gif");
  render::write_animation(maze, spec, o, path);
  const auto gif = render::read_gif(path);
  ASSERT_EQ(gif.frames.size(), 6u);  // steps 0, 4, 8, 12, 16, 20
  for (const auto& fr : gif.frames) {
    EXPECT_EQ(fr.width, 800);
    EXPECT_EQ(fr.height, 500);
  }
  EXPECT_EQ(gif.delays_cs, std::vector<int>(6, 20));  // 5 frames per second
  const auto f = render::animation_frame_geometry(maze, o);
  const mazes::Vec2 first{10 - 0.5 * 2.75, 30}, last{60 - 0.5 * 2.75, 30};
  EXPECT_TRUE(is_robot_fill(pixel_at(gif.frames.front(), f, first), 26));
  EXPECT_FALSE(is_robot_fill(pixel_at(gif.frames.front(), f, last), 26));
  EXPECT_TRUE(is_robot_fill(pixel_at(gif.frames.back(), f, last), 26));
  EXPECT_FALSE(is_robot_fill(pixel_at(gif.frames.back(), f, first), 26));
}

TEST(Animation, SameEpisodeSameGifBytes) {
  const auto maze = evonav::testing::arena(100, 60);
  const auto spec = straight(12);
  render::AnimationOptions o;
  o.frame_every = 3;
  render::write_animation(maze, spec, o, out("a.gif"));
  render::write_animation(maze, spec, o, out("b.gif"));
  EXPECT_EQ(evonav::testing::slurp(out("a.gif")), evonav::testing::slurp(out("b.gif")));
  EXPECT_EQ(fs::status(out("a.gif")).permissions() & fs::perms::others_read, fs::perms::others_read);
}

TEST(Animation, OtherExtensionsAndUnwritablePathsLeaveNothing) {
  const auto maze = empty_arena();
  const auto spec = straight(3);
  const auto o = no_panel();
  EXPECT_NE(evonav::testing::input_error([&] {
              render::write_animation(maze, spec, o, out("x.png"));
            }).find("an animation is a .gif or a .mp4 file"),
            std::string::npos);
  const std::string missing = out("no-such-folder") + "/x.gif";
  EXPECT_NE(evonav::testing::input_error([&] { render::write_animation(maze, spec, o, missing); }).find(missing),
            std::string::npos);
  EXPECT_FALSE(fs::exists(fs::path(missing).parent_path()));
}

TEST(Animation, Mp4WithoutFfmpegSaysWhatToInstallAndLeavesNothing) {
  const auto maze = empty_arena();
  const auto spec = straight(3);
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", ::testing::TempDir().c_str(), 1);  // a folder without ffmpeg
  const auto path = out("none.mp4");
  const auto message = evonav::testing::input_error([&] { render::write_animation(maze, spec, no_panel(), path); });
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_NE(message.find("apt-get install ffmpeg"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(path));
}

TEST(Animation, Mp4ThroughFfmpeg) {
  if (!render::ffmpeg_available()) {
    // CI installs ffmpeg (tools/setup.sh): there a missing encoder is a failure.
    if (std::getenv("CI") != nullptr && std::string(std::getenv("CI")) == "true") FAIL() << "ffmpeg is not installed";
    GTEST_SKIP() << "ffmpeg is not installed";
  }
  const auto maze = empty_arena();
  auto o = no_panel();
  o.width = 401;  // odd: padded to even for yuv420p
  o.height = 301;
  const auto path = out("straight.mp4");
  render::write_animation(maze, straight(10), o, path);
  const auto bytes = evonav::testing::slurp(path);
  ASSERT_GT(bytes.size(), 100u);
  EXPECT_EQ(bytes.substr(4, 4), "ftyp");
  for (const auto& e : fs::directory_iterator(fs::path(path).parent_path())) {
    EXPECT_EQ(e.path().string().find("straight.mp4.tmp"), std::string::npos) << e.path();
  }
}

TEST(Animation, AStopBetweenFramesLeavesNoFile) {
  const auto maze = empty_arena();
  const auto spec = straight(20);
  for (const char* ext : {".gif", ".mp4"}) {
    if (std::string(ext) == ".mp4" && !render::ffmpeg_available()) continue;
    auto o = no_panel();
    int polls = 0;
    o.should_stop = [&] { return ++polls > 3; };
    const auto dir = out(std::string("stopped") + (ext + 1));
    fs::remove_all(dir);
    fs::create_directories(dir);
    EXPECT_FALSE(render::write_animation(maze, spec, o, dir + "/a" + ext)) << ext;
    EXPECT_GT(polls, 3);
    EXPECT_TRUE(fs::is_empty(dir)) << ext << ": a stopped animation leaves nothing, no temporary file either";
  }
}
