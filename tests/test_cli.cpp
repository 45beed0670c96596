// The `evonav` command line end to end: output formats and bad-input handling (exit code 2).
#include "engine/sensors.hpp"
#include "engine/targets.hpp"
#include "engine/world.hpp"
#include "evolution/genome_file.hpp"

#include "test_util.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace evonav;
using evonav::testing::run_evonav;
using evonav::testing::source;

namespace {
const std::string kTraining = source("mazes/training.json");
}

TEST(Cli, SenseMatchesTheLibraryBitForBit) {
  const auto r = run_evonav("sense --maze " + kTraining + " --pose 60,30,-90 --consumed 2,6");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["ir"].size(), 8u);
  ASSERT_EQ(j["target"].size(), 8u);
  const auto maze = mazes::load_maze(kTraining);
  engine::World w(maze, {});
  w.place({60, 30, -90 * evonav::testing::kDeg});
  engine::TargetField t(maze.targets, 2.75);
  t.consume(2);
  t.consume(6);
  controllers::Inputs x{};
  engine::SensorArray(engine::RobotSpec{}).read(w, t, x);
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(j["ir"][k].get<double>(), x[k]) << k;
    EXPECT_EQ(j["target"][k].get<double>(), x[8 + k]) << k;
  }
}

TEST(Cli, DriveWritesCsvWithEventsAndScores) {
  const auto r = run_evonav("drive --maze " + kTraining + " --start 0 --wheels 0.5,0.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "step,x,y,heading_deg,wl,wr,f1_term,f2_term,event");
  std::getline(in, line);
  EXPECT_EQ(line.rfind("0,95,5,180,", 0), 0u) << line;
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_GE(rows.size(), 2u);
  // From (95, 5) facing left, the robot touches target 0 (90, 6) at step 1 (centre (92.5, 5), 2.69 cm away)
  // and hits the left wall at step 37 (x = 2.5 < R).
  EXPECT_NE(rows[0].find(",touch:0"), std::string::npos) << rows[0];
  EXPECT_NE(rows[rows.size() - 2].rfind("37,", 0), std::string::npos) << rows[rows.size() - 2];
  EXPECT_NE(rows[rows.size() - 2].find("collision"), std::string::npos);
  EXPECT_EQ(rows.back().rfind("# F1=", 0), 0u) << rows.back();
  EXPECT_NE(rows.back().find("end=collision"), std::string::npos);
}

TEST(Cli, DriveUnderNoiseIsAFunctionOfItsNoiseSeed) {
  const auto robot = ::testing::TempDir() + "evonav_noisy_robot.json";
  std::ofstream(robot) << R"({"wheel_noise_sd": 0.1, "ir_noise_sd": 0.05})";
  const std::string cmd = "drive --maze " + kTraining + " --start 0 --wheels 0.5,0.4 --robot " + robot;
  const auto a = run_evonav(cmd + " --noise-seed 1"), b = run_evonav(cmd + " --noise-seed 1"),
             c = run_evonav(cmd + " --noise-seed 2"), quiet = run_evonav("drive --maze " + kTraining +
                                                                           " --start 0 --wheels 0.5,0.4 --noise-seed 2");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
  EXPECT_NE(a.out, quiet.out);
  EXPECT_EQ(quiet.out, run_evonav("drive --maze " + kTraining + " --start 0 --wheels 0.5,0.4").out);  // no noise
}

TEST(Cli, DriveToFileReportsWhereItWent) {
  const std::string out = ::testing::TempDir() + "drive_out.csv";
  const auto r = run_evonav("drive --maze " + kTraining + " --start 2 --wheels 0.5,0.4 --steps 20 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find(out), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out));
}

struct BadCall {
  const char* name;
  std::string args;
  std::string expect;  // substring of stderr
};

class CliRejects : public ::testing::TestWithParam<BadCall> {};

void PrintTo(const BadCall& c, std::ostream* os) { *os << c.name; }

TEST_P(CliRejects, WithExitCode2AndAClearMessage) {
  const auto r = run_evonav(GetParam().args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().expect), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliRejects,
    ::testing::Values(
        BadCall{"unknown_option", "sense --maze " + kTraining + " --pose 50,30,0 --colour red", "--colour"},
        BadCall{"unknown_command", "fly", "fly"}, BadCall{"no_command", "", "subcommand"},
        BadCall{"pose_short", "sense --maze " + kTraining + " --pose 50,30", "expected 3"},
        BadCall{"pose_text", "sense --maze " + kTraining + " --pose 50,abc,0", "'abc' is not a number"},
        BadCall{"pose_nan", "sense --maze " + kTraining + " --pose nan,30,0", "not a finite number"},
        BadCall{"pose_heading_overflows", "sense --maze " + kTraining + " --pose 60,30,1e308",
                "--pose '60,30,1e308': heading 1e+308 degrees is too large (allowed: |heading| < 1e300 degrees)"},
        BadCall{"pose_far_outside", "drive --maze " + kTraining + " --pose 1e41,30,0 --wheels 0,0",
                "lies outside maze 'training'"},
        BadCall{"empty_maze", "sense --maze '' --pose 60,30,0", "--maze '': empty; expected: maze file (JSON)"},
        BadCall{"empty_genomes", "test --genomes '' --maze " + kTraining + " --out /tmp/evonav_never",
                "--genomes '': empty"},
        BadCall{"empty_plan", "study --plan '' --out /tmp/evonav_never", "--plan '': empty"},
        BadCall{"maze_device", "sense --maze /dev/zero --pose 60,30,0",
                "/dev/zero: is not a regular file (a device, pipe or socket); evonav reads regular files only"},
        BadCall{"plan_device", "study --plan /dev/zero --out /tmp/evonav_never", "/dev/zero: is not a regular file"},
        BadCall{"pose_inf", "sense --maze " + kTraining + " --pose 50,inf,0", "not a finite number"},
        BadCall{"pose_in_wall", "sense --maze " + kTraining + " --pose 45,20,0", "overlaps or touches"},
        BadCall{"pose_outside", "sense --maze " + kTraining + " --pose 150,20,0",
                "lies outside maze 'training' (allowed: x in 0..100"},
        BadCall{"consumed_bad", "sense --maze " + kTraining + " --pose 60,30,0 --consumed 1,x", "not a non-negative"},
        BadCall{"consumed_range", "sense --maze " + kTraining + " --pose 60,30,0 --consumed 13", "targets 0..12"},
        BadCall{"missing_maze", "sense --maze /nonexistent.json --pose 50,30,0", "/nonexistent.json: cannot open"},
        BadCall{"start_range", "drive --maze " + kTraining + " --start 4 --wheels 0.5,0.5", "starts 0..3"},
        BadCall{"start_and_pose", "drive --maze " + kTraining + " --start 1 --pose 60,30,0 --wheels 0,0",
                "exactly one"},
        BadCall{"wheels_range", "drive --maze " + kTraining + " --start 1 --wheels 0.5,0.7", "allowed [-0.5, 0.5]"},
        BadCall{"wheels_nan", "drive --maze " + kTraining + " --start 1 --wheels 0.5,nan", "not a finite"},
        BadCall{"steps_zero", "drive --maze " + kTraining + " --start 1 --wheels 0.5,0.5 --steps 0", "--steps 0"},
        BadCall{"steps_text", "drive --maze " + kTraining + " --start 1 --wheels 0.5,0.5 --steps many", "--steps"},
        BadCall{"genome_kind", "genome random --kind som --seed 1 --out /tmp/x.json", "unknown controller kind 'som'"},
        BadCall{"genome_neurons", "genome random --kind cpnc --neurons 0 --seed 1 --out /tmp/x.json", "neurons = 0"},
        BadCall{"genome_no_sub", "genome", "subcommand"},
        BadCall{"genome_missing", "genome eval --genome /nonexistent/g.json --input 0",
                "/nonexistent/g.json: cannot open"},
        BadCall{"drive_both", "drive --maze " + kTraining + " --start 1 --wheels 0,0 --genome /tmp/g.json", "excludes"},
        BadCall{"save_without_learn", "drive --maze " + kTraining + " --start 1 --wheels 0,0 --save-learnt /tmp/l.json",
                "--save-learnt needs --learn"},
        BadCall{"out_unwritable",
                "drive --maze " + kTraining + " --start 1 --wheels 0.5,0.5 --out /nonexistent/d/x.csv",
                "cannot write"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Cli, BadMazeFileIsReportedWithField) {
  const std::string path = ::testing::TempDir() + "cli_bad_maze.json";
  std::ofstream(path) << R"({"name": "x", "size": [100, 60], "segments": [[0, 0, 200, 0]], "targets": [[5,5]],
                            "starts": [{"x": 50, "y": 30, "heading_deg": 0}]})";
  const auto r = run_evonav("drive --maze " + path + " --start 0 --wheels 0.5,0.5");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(path + ": segments[0]"), std::string::npos) << r.err;
}

TEST(Cli, FailedRunLeavesNoOutputFile) {
  const std::string out = ::testing::TempDir() + "never.csv";
  std::filesystem::remove(out);
  const auto r = run_evonav("drive --maze " + kTraining + " --start 9 --wheels 0.5,0.5 --out " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, HelpAndVersionExitZero) {
  EXPECT_EQ(run_evonav("--help").exit_code, 0);
  const auto v = run_evonav("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.out.find("evonav"), std::string::npos);
}

namespace {

// A two-neuron CPNC whose outputs are easy to compute by hand: W0 = 0.2, W1 = 0.8, G0 = (0.3, -0.6),
// G1 = (1, 0.5), slope 2.
std::string two_neuron_genome() {
  evolution::Genome g;
  g.kind = "cpnc";
  g.params.neurons = 2;
  g.genes.assign(37, 0.2);
  for (int i = 16; i < 32; ++i) g.genes[i] = 0.8;
  g.genes[32] = 0.3;
  g.genes[33] = -0.6;
  g.genes[34] = 1.0;
  g.genes[35] = 0.5;
  g.genes[36] = 2.0;
  const std::string path = ::testing::TempDir() + "two_neuron.json";
  evolution::save_genome(path, g);
  return path;
}

}  // namespace

TEST(Cli, GenomeEvalMatchesAHandComputation) {
  const auto path = two_neuron_genome();
  const auto r = run_evonav("genome eval --genome " + path +
                            " --input 0.9,0.9,0.9,0.9,0.9,0.9,0.9,0.9,0.9,0.9,0.9,0.9,0.9,0.9,0.9,0.9");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["winner"], 1);
  EXPECT_DOUBLE_EQ(j["wheels"][0].get<double>(), 1 / (1 + std::exp(-2.0)) - 0.5);
  EXPECT_DOUBLE_EQ(j["wheels"][1].get<double>(), 1 / (1 + std::exp(-1.0)) - 0.5);
  const auto bad = run_evonav("genome eval --genome " + path + " --input 0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1.5");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("value 15 = 1.5 is out of range"), std::string::npos) << bad.err;
  const auto short_input = run_evonav("genome eval --genome " + path + " --input 0,0");
  EXPECT_EQ(short_input.exit_code, 2);
  EXPECT_NE(short_input.err.find("expected 16"), std::string::npos) << short_input.err;
}

TEST(Cli, GenomeRandomIsSeededAndValid) {
  const std::string a = ::testing::TempDir() + "ga.json", b = ::testing::TempDir() + "gb.json",
                    c = ::testing::TempDir() + "gc.json";
  ASSERT_EQ(run_evonav("genome random --kind ffnc --seed 5 --out " + a).exit_code, 0);
  ASSERT_EQ(run_evonav("genome random --kind ffnc --seed 5 --out " + b).exit_code, 0);
  ASSERT_EQ(run_evonav("genome random --kind ffnc --seed 6 --out " + c).exit_code, 0);
  const auto ga = evolution::load_genome(a), gb = evolution::load_genome(b), gc = evolution::load_genome(c);
  EXPECT_EQ(ga.genes, gb.genes);
  EXPECT_NE(ga.genes, gc.genes);
  EXPECT_EQ(ga.kind, "ffnc");
}

TEST(Cli, DriveWithGenomeLearnsAndSavesTheLamarckianGenome) {
  const auto path = two_neuron_genome();
  const std::string learnt = ::testing::TempDir() + "learnt.json";
  std::filesystem::remove(learnt);
  const auto r =
      run_evonav("drive --maze " + kTraining + " --start 3 --genome " + path + " --learn --save-learnt " + learnt);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "step,x,y,heading_deg,wl,wr,f1_term,f2_term,event,class");
  const auto before = evolution::load_genome(path);
  const auto after = evolution::load_genome(learnt);
  EXPECT_NE(std::vector<double>(after.genes.begin(), after.genes.begin() + 32),
            std::vector<double>(before.genes.begin(), before.genes.begin() + 32));  // Kohonen layer learnt
  EXPECT_EQ(std::vector<double>(after.genes.begin() + 32, after.genes.end()),
            std::vector<double>(before.genes.begin() + 32, before.genes.end()));  // Grossberg and slope kept
}

TEST(Cli, GenomeInspectCountsTheWinnersOfTheDriveEpisode) {
  // The classes inspect reports are the `class` column of `drive --genome` on the same episode.
  const std::string g = ::testing::TempDir() + "inspect_g.json";
  ASSERT_EQ(run_evonav("genome random --kind cpnc --seed 5 --out " + g).exit_code, 0);
  const auto d = run_evonav("drive --maze " + kTraining + " --start 1 --genome " + g);
  ASSERT_EQ(d.exit_code, 0) << d.err;
  std::vector<int> won(9, 0);
  std::istringstream lines(d.out);
  std::string line;
  std::getline(lines, line);  // header
  int steps = 0;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] == '#') continue;
    const int cls = std::stoi(line.substr(line.rfind(',') + 1));
    if (cls >= 0 && line.rfind("0,", 0) != 0) {
      ++won[cls];
      ++steps;
    }
  }
  const auto r = run_evonav("genome inspect --json --maze " + kTraining + " --start 1 --genome " + g);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["neurons"].size(), 9u);
  int used = 0, dead = 0;
  for (int k = 0; k < 9; ++k) {
    EXPECT_EQ(j["neurons"][k]["steps_won"].get<int>(), won[k]) << k;
    EXPECT_EQ(j["neurons"][k]["dead"].get<bool>(), won[k] == 0) << k;
    EXPECT_EQ(j["neurons"][k]["ir"].size(), 8u);
    EXPECT_EQ(j["neurons"][k]["target"].size(), 8u);
    used += won[k] > 0;
    dead += won[k] == 0;
  }
  EXPECT_EQ(j["steps"].get<int>(), steps);
  EXPECT_EQ(j["classes_used"].get<int>(), used);
  EXPECT_EQ(j["dead_prototypes"].get<int>(), dead);
  // The table form names the same figures.
  const auto t = run_evonav("genome inspect --maze " + kTraining + " --start 1 --genome " + g);
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(t.out.find(fmt::format("classes used {}", used)), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("dead"), std::string::npos);
}

namespace {

// A random FFNC genome (seed 3) recorded as evolved in environment `e`, saved as NAME in the test's folder.
std::string genome_in(const evolution::Environment& e, const std::string& name) {
  const std::string g = ::testing::TempDir() + name;
  EXPECT_EQ(run_evonav("genome random --kind ffnc --seed 3 --out " + g).exit_code, 0);
  auto genome = evolution::load_genome(g);
  genome.environment = e;
  evolution::save_genome(g, genome);
  return g;
}

}  // namespace

TEST(Cli, DriveUsesTheGenomesOwnEnvironment) {
  // A genome evolved with a 40 cm touch radius drives under it unless --robot says otherwise: from start 2 (15, 5)
  // target 9 (51, 15) is 37.4 cm away, so after one step (at most 2.5 cm) it is within 40 cm and touched; with the
  // default R = 2.75 it cannot be.
  evolution::Environment e;
  e.robot.touch_radius = 40.0;
  const auto g = genome_in(e, "env_genome.json");
  const auto own = run_evonav("drive --maze " + kTraining + " --start 2 --steps 1 --genome " + g);
  ASSERT_EQ(own.exit_code, 0) << own.err;
  EXPECT_NE(own.out.find("touch:9"), std::string::npos) << own.out;
  const std::string robot = ::testing::TempDir() + "env_robot.json";
  std::ofstream(robot) << "{}";
  const auto given =
      run_evonav("drive --maze " + kTraining + " --start 2 --steps 1 --genome " + g + " --robot " + robot);
  ASSERT_EQ(given.exit_code, 0) << given.err;
  EXPECT_EQ(given.out.find("touch:"), std::string::npos) << given.out;
}

TEST(Cli, DriveRunsForTheStepsTheGenomeWasEvolvedWith) {
  // A genome that records max_steps 7 drives 7 steps unless --steps says otherwise (straight ahead from start 0,
  // nothing is hit in 7 steps).
  evolution::Environment e;
  e.episode.max_steps = 7;
  const auto g = genome_in(e, "steps_genome.json");
  const auto own = run_evonav("drive --maze " + kTraining + " --start 0 --genome " + g);
  ASSERT_EQ(own.exit_code, 0) << own.err;
  const auto given = run_evonav("drive --maze " + kTraining + " --start 0 --steps 7 --genome " + g);
  EXPECT_EQ(own.out, given.out);
  EXPECT_NE(own.out.find(" steps=7 "), std::string::npos) << own.out.substr(own.out.rfind('#'));
  const auto longer = run_evonav("drive --maze " + kTraining + " --start 0 --steps 8 --genome " + g);
  EXPECT_NE(own.out, longer.out);
}

TEST(Cli, AHugeHeadingIsWrappedBeforeBox2DSeesIt) {
  // 1e41 degrees was cast to float unwrapped and aborted in a Box2D assertion; now it is a heading like any other.
  const auto r = run_evonav("sense --maze " + kTraining + " --pose 60,30,1e41");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j.at("ir").size(), 8u);
  for (const auto& v : j.at("ir")) EXPECT_TRUE(std::isfinite(v.get<double>()));
  const auto d = run_evonav("drive --maze " + kTraining + " --pose 60,30,1e41 --wheels 0.3,0.2 --steps 5");
  EXPECT_EQ(d.exit_code, 0) << d.err;
}
