// `evonav render` and `evonav maze render` end to end, with DISPLAY unset.
#include "evolution/genome_file.hpp"
#include "render/png.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using evonav::testing::run_evonav;
using evonav::testing::source;
namespace fs = std::filesystem;

namespace {

std::string png(const std::string& name) {
  const auto p = ::testing::TempDir() + "evonav_rcli_" + name + ".png";
  fs::remove(p);
  return p;
}

std::string genome(const std::string& kind) {
  const auto p = ::testing::TempDir() + "evonav_rcli_" + kind + ".json";
  auto rng = evonav::evolution::stream(11, "t");
  evonav::evolution::save_genome(p, evonav::evolution::random_genome(kind, {}, rng));
  return p;
}

}  // namespace

TEST(RenderCli, DrawsWithoutADisplay) {
  const auto out = png("path");
  const auto r = run_evonav("render --maze " + source("mazes/testing.json") + " --genome " + genome("cpnc") +
                                " --steps 500 --until-touch --colour class --rays --out " + out,
                            "env -u DISPLAY");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto img = evonav::render::read_png(out);
  EXPECT_EQ(img.width, 70 + 1000 + 270);
  EXPECT_EQ(img.height, 84 + 600 + 60);
}

TEST(RenderCli, ComparisonFigureAndMazeFigure) {
  const auto out = png("compare");
  const auto r = run_evonav("render --maze " + source("mazes/training.json") + " --genome " + genome("cpnc") +
                            " --genome " + genome("ffnc") + " --label A --label B --start 2 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  const auto maze = png("maze");
  ASSERT_EQ(run_evonav("maze render " + source("mazes/training.json") + " --scale 5 --out " + maze).exit_code, 0);
  EXPECT_EQ(evonav::render::read_png(maze).width, 70 + 500 + 270);
}

TEST(RenderCli, BadInputExits2AndLeavesNoPng) {
  const auto out = png("bad");
  const std::string maze = source("mazes/training.json");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"render --maze " + maze + " --genome /nonexistent/g.json --out " + out, "/nonexistent/g.json: cannot open"},
      {"render --maze /nonexistent/m.json --genome " + genome("cpnc") + " --out " + out,
       "/nonexistent/m.json: cannot open"},
      {"render --maze " + maze + " --genome " + genome("ffnc") + " --colour class --out " + out, "has no classes"},
      {"render --maze " + maze + " --genome " + genome("cpnc") + " --colour rainbow --out " + out, "--colour rainbow"},
      {"render --maze " + maze + " --genome " + genome("cpnc") + " --scale 0 --out " + out, "--scale 0"},
      {"render --maze " + maze + " --genome " + genome("cpnc") + " --label A --label B --out " + out,
       "--label given 2 times"},
      {"render --maze " + maze + " --genome " + genome("cpnc") + " --out /nonexistent/dir/x.png", "cannot write"},
      {"maze render /nonexistent/m.json --out " + out, "cannot open"},
  };
  for (const auto& [args, expect] : cases) {
    const auto r = run_evonav(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(expect), std::string::npos) << args << " -> " << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}
