// `evonav render` and `evonav maze render` end to end, with DISPLAY unset.
#include "evolution/genome_file.hpp"
#include "render/gif.hpp"
#include "render/png.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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

TEST(RenderCli, AGenomeRunsForTheStepsItWasEvolvedWith) {
  // A genome that records max_steps 9 draws a 9-step episode unless --steps says otherwise.
  const auto g = ::testing::TempDir() + "evonav_rcli_steps.json";
  auto rng = evonav::evolution::stream(11, "t");
  auto genome = evonav::evolution::random_genome("ffnc", {}, rng);
  evonav::evolution::Environment e;
  e.episode.max_steps = 9;
  genome.environment = e;
  evonav::evolution::save_genome(g, genome);
  const auto own = run_evonav("render --maze " + source("mazes/training.json") + " --genome " + g + " --start 0 --out " +
                              png("steps_own"));
  ASSERT_EQ(own.exit_code, 0) << own.err;
  EXPECT_NE(own.err.find(" 9 steps  end budget"), std::string::npos) << own.err;
  const auto given = run_evonav("render --maze " + source("mazes/training.json") + " --genome " + g +
                                " --start 0 --steps 12 --out " + png("steps_given"));
  ASSERT_EQ(given.exit_code, 0) << given.err;
  EXPECT_NE(given.err.find(" 12 steps  end budget"), std::string::npos) << given.err;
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

TEST(RenderCli, AnimateWritesAGifWithoutAPngAndMatchesTheSteps) {
  const auto gif = ::testing::TempDir() + "evonav_rcli_anim.gif";
  fs::remove(gif);
  const auto r = run_evonav("render --maze " + source("mazes/training.json") + " --genome " + genome("cpnc") +
                                " --steps 30 --animate " + gif + " --frame-every 10 --fps 4 --size 480x300",
                            "env -u DISPLAY");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto frames = evonav::render::read_gif(gif);
  ASSERT_FALSE(frames.frames.empty());
  EXPECT_EQ(frames.frames.front().width, 480);
  EXPECT_EQ(frames.frames.front().height, 300);
  EXPECT_EQ(frames.delays_cs.front(), 25);
  // 30 steps unless a collision ended it sooner: steps 0, 10, 20 and the last.
  EXPECT_LE(frames.frames.size(), 4u);
  EXPECT_NE(r.err.find(std::to_string(frames.frames.size()) + " frames"), std::string::npos) << r.err;
}

TEST(RenderCli, BadAnimationOptionsExit2AndLeaveNothing) {
  const auto gif = ::testing::TempDir() + "evonav_rcli_bad.gif";
  fs::remove(gif);
  const std::string base = "render --maze " + source("mazes/training.json") + " --genome " + genome("cpnc");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {base, "give --out PNG, --animate GIF|MP4, or both"},
      {base + " --animate " + gif + " --size 100x100", "--size 100x100: allowed WIDTHxHEIGHT from 400x240"},
      {base + " --animate " + gif + " --size wide", "--size wide"},
      {base + " --animate " + gif + " --fps 0", "--fps 0: allowed 1..50"},
      {base + " --animate " + gif + " --frame-every 0", "--frame-every 0: allowed"},
      {base + " --genome " + genome("ffnc") + " --animate " + gif, "--animate draws one episode"},
      {base + " --animate " + ::testing::TempDir() + "evonav_rcli_bad.avi", "an animation is a .gif or a .mp4"},
  };
  for (const auto& [args, expect] : cases) {
    const auto r = run_evonav(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_NE(r.err.find(expect), std::string::npos) << args << " -> " << r.err;
    EXPECT_FALSE(fs::exists(gif)) << args;
  }
}

TEST(RenderCli, TestAnimatesItsFiguredTrials) {
  const auto out = ::testing::TempDir() + "evonav_rcli_test_anim";
  fs::remove_all(out);
  const auto r =
      run_evonav("test --genomes " + genome("ffnc") + " --maze " + source("mazes/testing.json") +
                 " --steps 40 --figures --animate --frame-every 20 --no-panel --size 320x200 --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto gif = out + "/figures/0000-evonav_rcli_ffnc-testing-0.gif";
  ASSERT_TRUE(fs::exists(gif));
  EXPECT_EQ(evonav::render::read_gif(gif).frames.front().width, 320);
  const auto bad = run_evonav("test --genomes " + genome("ffnc") + " --maze " + source("mazes/testing.json") +
                              " --animate --out " + out + "-bad");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--animate goes with --figures"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(out + "-bad"));
}

TEST(RenderCli, TestLearnTrainingUsesTheGenomesOwnTrainingMazeFromAnyFolder) {
  const auto d = ::testing::TempDir() + "evonav_rcli_own";
  fs::remove_all(d);
  fs::create_directories(d + "/work/mazes");
  fs::copy_file(source("mazes/suite/cross.json"), d + "/work/mazes/mine.json");
  ASSERT_EQ(run_evonav("evolve --controller cpnc --mode soop-f2 --generations 1+1 --seed 2 --maze mazes/mine.json "
                       "--quiet --out run",
                       "cd " + d + "/work &&")
                .exit_code,
            0);
  const std::string args = "render --maze " + source("mazes/testing.json") + " --genome " + d +
                           "/work/run/best_f2.json --test-learn training --steps 100 --out ";
  const auto own = run_evonav(args + d + "/own.png", "cd / &&");
  ASSERT_EQ(own.exit_code, 0) << own.err;
  ASSERT_EQ(run_evonav(args + d + "/given.png --training-maze " + d + "/work/mazes/mine.json").exit_code, 0);
  // The recorded maze (mazes/mine.json, relative to where the run started) was found and learnt in.
  EXPECT_EQ(evonav::testing::slurp(d + "/own.png"), evonav::testing::slurp(d + "/given.png"));
  // Without it, the command says so rather than learning in another maze.
  fs::remove(d + "/work/mazes/mine.json");
  const auto gone = run_evonav(args + d + "/gone.png", "cd / &&");
  EXPECT_EQ(gone.exit_code, 2);
  EXPECT_NE(gone.err.find("mazes/mine.json"), std::string::npos) << gone.err;
  EXPECT_FALSE(fs::exists(d + "/gone.png"));
}

TEST(RenderCli, AMazeOfASetSplitAndAMemberOfAPopulationFileAreNamedAsGenomesRecordThem) {
  const auto dir = ::testing::TempDir() + "evonav_rcli_set";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir + "/s.json")
      << R"({"name": "s", "parts": [{"family": "rooms", "splits": {"test": [2000, 2001]}}]})";
  const auto g = evonav::evolution::load_genome(genome("ffnc"));
  std::ofstream(dir + "/front.json") << "{\"generation\": 1, \"case\": \"ffnc-moop\", \"individuals\": ["
                                     << evonav::evolution::to_json(g).dump() << "]}";
  const auto out = png("set");
  const auto r = run_evonav("render --maze '" + dir + "/s.json:test#rooms-2001' --genome " + dir + "/front.json#0" +
                            " --steps 50 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out));
  // The same maze as the set makes it, and the same episode as the genome file's: one figure's bytes.
  ASSERT_EQ(run_evonav("maze set --split test --out " + dir + "/files " + dir + "/s.json").exit_code, 0);
  const auto same = png("set-file");
  ASSERT_EQ(run_evonav("render --maze " + dir + "/files/rooms-2001.json --genome " + genome("ffnc") +
                       " --steps 50 --out " + same)
                .exit_code,
            0);
  EXPECT_EQ(evonav::testing::slurp(out), evonav::testing::slurp(same));
  const auto bad = run_evonav("render --maze '" + dir + "/s.json:test#rooms-7' --genome " + genome("ffnc") + " --out " +
                              png("set-bad"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("'rooms-7' is not a maze of"), std::string::npos) << bad.err;
}
