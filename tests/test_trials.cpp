// `evonav test` and the trials behind it: hand-made genomes with outcomes computed from the geometry, the
// environment a genome carries, the Wilson interval, and the files written.
#include "controllers/layout.hpp"
#include "evolution/config_file.hpp"
#include "evolution/epochs.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/random.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"
#include "study/viewer.hpp"
#include "trials/trials.hpp"

#include "test_util.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <map>
#include <thread>

using namespace evonav;
using evonav::testing::run_evonav;
using evonav::testing::slurp;
namespace fs = std::filesystem;

namespace {

// An FFNC whose first layer is 0: every hidden unit is sigmoid(0) = 0.5 whatever it senses, so both wheels get
// sigmoid(s * 0.5 * 9) - 0.5 at every step, straight ahead.
evolution::Genome constant_forward() {
  evolution::Genome g;
  g.kind = "ffnc";
  const controllers::Layout l{9};
  g.genes.assign(l.count(), 0.0);
  for (int j = 0; j < 9; ++j) g.genes[l.second(j, 0)] = g.genes[l.second(j, 1)] = 1.0;
  g.genes[l.slope()] = 5.0;
  g.origin = evolution::Origin{"hand/run-01", "ffnc-hand", 0, 7, 0};
  return g;
}

double forward_step_cm(const engine::RobotSpec& r) {
  const double w = controllers::sigmoid(5.0 * 0.5 * 9.0) - 0.5;
  return r.wheel_radius * w * r.dt;
}

mazes::Maze corridor(bool wall) {
  // 100 x 40, start (10, 20) facing +x, target (50, 20); optionally a wall across at x = 30.
  auto m = evonav::testing::arena(
      100, 40, wall ? std::vector<mazes::Segment>{{{30, 0}, {30, 40}}} : std::vector<mazes::Segment>{}, {{50, 20}});
  m.name = wall ? "blocked" : "open";
  m.starts = {{{10, 20}, 0.0}};
  return m;
}

std::string dir(const std::string& name) {
  const auto d = ::testing::TempDir() + "evonav_trials_" + name + "_" + std::to_string(::getpid());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(Trials, ConstantControllerReachesATargetStraightAhead) {
  const engine::RobotSpec robot;
  // Reached when the centre is within the touch radius R of (50, 20): the first step n with 10 + n d >= 50 - R.
  const int expected = static_cast<int>(std::ceil((50.0 - robot.touch_radius - 10.0) / forward_step_cm(robot)));
  const auto trials =
      trials::run_trials({{"g.json", constant_forward()}}, {{"open.json", corridor(false), {}, {}}}, {});
  ASSERT_EQ(trials.size(), 1u);
  EXPECT_TRUE(trials[0].reached());
  EXPECT_EQ(trials[0].episode.steps, expected);
  EXPECT_EQ(trials[0].episode.first_touch_step, expected);
}

TEST(Trials, ConstantControllerCollidesWithAWallAcrossItsWay) {
  const engine::RobotSpec robot;
  // The body (radius R) meets the wall at x = 30 on the first step n with 10 + n d + R > 30.
  const int expected = static_cast<int>(std::floor((30.0 - robot.radius - 10.0) / forward_step_cm(robot))) + 1;
  const auto trials =
      trials::run_trials({{"g.json", constant_forward()}}, {{"blocked.json", corridor(true), {}, {}}}, {});
  ASSERT_EQ(trials.size(), 1u);
  EXPECT_EQ(trials[0].episode.end, engine::EndReason::collision);
  EXPECT_EQ(trials[0].episode.steps, expected);
  EXPECT_EQ(trials[0].episode.first_touch_step, -1);
}

TEST(Trials, EachGenomeRunsUnderItsOwnEnvironment) {
  // With on_contact = stop recorded in the genome, the blocked robot stays at the wall for the whole budget.
  auto g = constant_forward();
  evolution::Environment e;
  e.episode.on_contact = engine::OnContact::stop;
  g.environment = e;
  trials::TrialOptions o;
  o.steps = 40;
  auto t = trials::run_trials({{"g.json", g}}, {{"blocked.json", corridor(true), {}, {}}}, o);
  EXPECT_EQ(t[0].episode.end, engine::EndReason::budget);
  EXPECT_EQ(t[0].episode.steps, 40);
  // An override replaces it.
  o.environment = evolution::Environment{};
  t = trials::run_trials({{"g.json", g}}, {{"blocked.json", corridor(true), {}, {}}}, o);
  EXPECT_EQ(t[0].episode.end, engine::EndReason::collision);
}

TEST(Trials, WilsonIntervalMatchesTheFormula) {
  // 0 of 10: [0, z^2 / (n + z^2)]; 5 of 10: the textbook [0.2366, 0.7634].
  const double z = 1.959963984540054;
  auto [lo, hi] = trials::wilson_interval(0, 10);
  EXPECT_EQ(lo, 0.0);
  EXPECT_NEAR(hi, z * z / (10 + z * z), 1e-12);
  std::tie(lo, hi) = trials::wilson_interval(5, 10);
  EXPECT_NEAR(lo, 0.2366, 1e-4);
  EXPECT_NEAR(hi, 0.7634, 1e-4);
  std::tie(lo, hi) = trials::wilson_interval(0, 0);
  EXPECT_EQ(hi, 0.0);
}

TEST(Trials, CommandWritesOneRowPerTrialAndTheReachSummary) {
  const auto d = dir("cli");
  evolution::save_genome(d + "/fwd.json", constant_forward());
  io::write_file_atomic(d + "/open.json", mazes::to_json(corridor(false)).dump());
  io::write_file_atomic(d + "/blocked.json", mazes::to_json(corridor(true)).dump());
  const auto r =
      run_evonav(fmt::format("test --genomes {0}/fwd.json --maze {0}/open.json --maze {0}/blocked.json "
                             "--threads 2 --out {0}/out",
                             d));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto trials = slurp(d + "/out/trials.csv");
  EXPECT_EQ(trials.substr(0, trials.find('\n')),
            "genome,kind,case,run,seed,maze,start,end,steps,first_touch_step,f1,f2,classes_used,path_length");
  EXPECT_NE(trials.find(fmt::format("{0}/fwd.json,ffnc,ffnc-hand,hand/run-01,7,{0}/open.json,\"0\",reached,", d)),
            std::string::npos)
      << trials;
  EXPECT_NE(trials.find(fmt::format("{0}/blocked.json,\"0\",collision,", d)), std::string::npos) << trials;
  const auto summary = slurp(d + "/out/summary.csv");
  EXPECT_NE(summary.find(fmt::format("ffnc-hand,{}/open.json,1,1,1,", d)), std::string::npos) << summary;
  EXPECT_NE(summary.find(fmt::format("ffnc-hand,{}/blocked.json,1,0,0,0,", d)), std::string::npos) << summary;
  EXPECT_NE(slurp(d + "/out/summary.md").find("| ffnc-hand |"), std::string::npos);
  // The same trials at 1 thread give the same bytes.
  ASSERT_EQ(run_evonav(fmt::format("test --genomes {0} --maze {0}/open.json --maze {0}/blocked.json --threads 1 "
                                   "--out {0}/one",
                                   d))
                .exit_code,
            2);  // the folder holds maze files, not genomes
  ASSERT_EQ(run_evonav(fmt::format("test --genomes {0}/fwd.json --maze {0}/open.json --maze {0}/blocked.json "
                                   "--threads 1 --out {0}/one",
                                   d))
                .exit_code,
            0);
  EXPECT_EQ(slurp(d + "/one/trials.csv"), trials);
}

TEST(Trials, CommandRefusesBadInputWithoutOutput) {
  const auto d = dir("bad");
  evolution::save_genome(d + "/fwd.json", constant_forward());
  const std::string maze = evonav::testing::source("mazes/testing.json");
  for (const auto& args :
       {fmt::format("test --genomes {0}/missing.json --maze {1} --out {0}/o", d, maze),
        fmt::format("test --genomes {0}/fwd.json --maze {0}/nomaze.json --out {0}/o", d),
        fmt::format("test --genomes {0}/fwd.json --maze {1} --learn sometimes --out {0}/o", d, maze),
        fmt::format("test --genomes {0}/fwd.json --maze {1} --start 3 --out {0}/o", d, maze),
        fmt::format("test --genomes {0}/fwd.json --maze {1} --start 0 --pose 5,55,0 --out {0}/o", d, maze),
        fmt::format("test --genomes {0}/fwd.json --maze {1} --noise ir=2 --out {0}/o", d, maze),
        fmt::format("test --genomes {0}/fwd.json --maze {1} --noise loud --out {0}/o", d, maze),
        fmt::format("test --genomes {0}/fwd.json --maze {1} --noise-sweep ir=0:0.1 --out {0}/o", d, maze),
        fmt::format("test --genomes {0}/fwd.json --maze {1} --noise-sweep colour=0:1:3 --out {0}/o", d, maze)}) {
    const auto r = run_evonav(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty());
    EXPECT_FALSE(fs::exists(d + "/o")) << args;
  }
}

namespace {

// A maze set of `n` grid mazes in its test split, and two genomes: the straight runner and a random FFNC.
std::string set_and_genomes(const std::string& d, int n) {
  evolution::save_genome(d + "/fwd.json", constant_forward());
  EXPECT_EQ(run_evonav("genome random --kind ffnc --seed 4 --out " + d + "/rnd.json").exit_code, 0);
  io::write_file_atomic(d + "/set.json",
                        fmt::format(R"({{"name": "s", "family": "grid", "params": {{"cell": 12, "starts": 2}},
                                        "splits": {{"train": [0, 9], "test": [100, {}]}}}})",
                                    99 + n));
  return fmt::format("test --genomes {0}/fwd.json --genomes {0}/rnd.json --maze-set {0}/set.json:test --quiet", d);
}

}  // namespace

TEST(Trials, AMazeSetTestGivesTheSameBytesAtOneAndTwoThreadsAndGroupedReach) {
  const auto d = dir("set");
  const auto cmd = set_and_genomes(d, 40);
  ASSERT_EQ(run_evonav(cmd + " --threads 2 --out " + d + "/two").exit_code, 0);
  ASSERT_EQ(run_evonav(cmd + " --threads 1 --out " + d + "/one").exit_code, 0);
  for (const auto* f : {"trials.csv", "summary.csv", "summary.md", "figures/reach-vs-path-ffnc.csv"})
    EXPECT_EQ(slurp(d + "/one/" + f), slurp(d + "/two/" + f)) << f;
  // 2 genomes x 40 mazes x 2 starts; each row carries its maze's family and difficulty.
  const auto trials = io::read_csv(d + "/two/trials.csv");
  ASSERT_EQ(trials.rows(), 160u);
  EXPECT_EQ(trials.header().back(), "free_area_fraction");
  EXPECT_EQ(trials.cell(0, 14), "grid");
  int reached = 0;
  for (std::size_t r = 0; r < trials.rows(); ++r) reached += trials.cell(r, 7) == "reached" ? 1 : 0;
  // Every grouping counts every trial once: the rows of each grouping add up to the trials and the reached ones.
  const auto summary = io::read_csv(d + "/two/summary.csv");
  std::map<std::string, std::pair<int, int>> sums;
  for (std::size_t r = 0; r < summary.rows(); ++r) {
    sums[summary.cell(r, 0)].first += std::stoi(summary.cell(r, 4));
    sums[summary.cell(r, 0)].second += std::stoi(summary.cell(r, 5));
  }
  ASSERT_EQ(sums.size(), 4u);
  for (const auto& [grouping, nr] : sums) {
    EXPECT_EQ(nr.first, 160) << grouping;
    EXPECT_EQ(nr.second, reached) << grouping;
  }
}

TEST(Trials, NoiseIsTheSameAtOneAndTwoThreadsAndNoneIsTheNoiselessTest) {
  const auto d = dir("noise");
  const auto cmd = set_and_genomes(d, 20);
  const std::string noise = " --noise ir=0.05,target=0.05,wheel=0.1,dropout=0.05 --seed 5";
  ASSERT_EQ(run_evonav(cmd + noise + " --threads 1 --out " + d + "/one").exit_code, 0);
  ASSERT_EQ(run_evonav(cmd + noise + " --threads 2 --out " + d + "/two").exit_code, 0);
  EXPECT_EQ(slurp(d + "/one/trials.csv"), slurp(d + "/two/trials.csv"));
  ASSERT_EQ(
      run_evonav(cmd + " --noise ir=0.05,target=0.05,wheel=0.1,dropout=0.05 --seed 6 --out " + d + "/six").exit_code,
      0);
  EXPECT_NE(slurp(d + "/one/trials.csv"), slurp(d + "/six/trials.csv"));  // another seed, other noise
  ASSERT_EQ(run_evonav(cmd + " --out " + d + "/quiet").exit_code, 0);
  ASSERT_EQ(run_evonav(cmd + " --noise none --seed 9 --out " + d + "/none").exit_code, 0);
  EXPECT_EQ(slurp(d + "/quiet/trials.csv"), slurp(d + "/none/trials.csv"));
  EXPECT_NE(slurp(d + "/quiet/trials.csv"), slurp(d + "/one/trials.csv"));
}

TEST(Trials, ANoiseSweepCountsEveryLevelsTrials) {
  const auto d = dir("sweep");
  const auto cmd = set_and_genomes(d, 10);
  ASSERT_EQ(run_evonav(cmd + " --noise-sweep wheel=0:0.2:3 --out " + d + "/s").exit_code, 0);
  const auto sweep = io::read_csv(d + "/s/sweep.csv");
  EXPECT_EQ(sweep.header()[0], "channel");
  ASSERT_EQ(sweep.rows(), 3u);  // 3 levels x one kind (ffnc)
  EXPECT_EQ(sweep.cell(1, 1), "0.1");
  for (std::size_t r = 0; r < 3; ++r) EXPECT_EQ(sweep.cell(r, 3), "40");  // 2 genomes x 10 mazes x 2 starts
  // Level 0 is the noiseless test: its reached trials are those of trials.csv.
  const auto trials = io::read_csv(d + "/s/trials.csv");
  int reached = 0;
  for (std::size_t r = 0; r < trials.rows(); ++r) reached += trials.cell(r, 7) == "reached" ? 1 : 0;
  EXPECT_EQ(sweep.cell(0, 4), std::to_string(reached));
  EXPECT_TRUE(fs::exists(d + "/s/figures/reach-vs-noise-ffnc.csv"));
  EXPECT_FALSE(fs::exists(d + "/s/.partial"));
}

TEST(Trials, AnInterruptedTestGoesOnWhereItStopped) {
  const auto d = dir("resume");
  const auto cmd = set_and_genomes(d, 300) + " --threads 2";  // 1200 trials in blocks of 256
  ASSERT_EQ(run_evonav(cmd + " --out " + d + "/ref").exit_code, 0);
  bool resumed = false;
  for (int attempt = 0; attempt < 3 && !resumed; ++attempt) {
    const auto out = fmt::format("{}/cut{}", d, attempt);
    const pid_t pid = evonav::testing::spawn(cmd + " --out " + out);
    while (!fs::exists(out + "/.partial/block-000000000.json")) {
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) break;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    ::kill(pid, SIGINT);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 130) continue;  // it had finished
    EXPECT_FALSE(fs::exists(out + "/trials.csv"));
    EXPECT_TRUE(fs::exists(out + "/.partial/block-000000000.json"));  // kept for the next run to read back
    const auto r = run_evonav(cmd + " --out " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    resumed = true;
    for (const auto* f : {"trials.csv", "summary.csv", "summary.md"})
      EXPECT_EQ(slurp(out + "/" + f), slurp(d + "/ref/" + f)) << f;
    EXPECT_FALSE(fs::exists(out + "/.partial"));
  }
  EXPECT_TRUE(resumed) << "every run finished before it could be interrupted";
}

TEST(Trials, RunFoldersAndPopulationFilesAreGenomes) {
  const auto d = dir("runs");
  ASSERT_EQ(run_evonav("evolve --controller ffnc --mode moop --generations 1+2 --seed 5 --quiet --out " + d + "/moop")
                .exit_code,
            0);
  ASSERT_EQ(
      run_evonav("evolve --controller cpnc --mode soop-f2 --generations 1+1 --seed 5 --quiet --out " + d + "/soop")
          .exit_code,
      0);
  // A MOOP run folder is its final front, under the run's environment; a SOOP run folder its two best genomes.
  const auto front = trials::collect_trial_genomes(d + "/moop");
  const auto members = nlohmann::json::parse(slurp(d + "/moop/front.json"))["individuals"].size();
  ASSERT_EQ(front.size(), members);
  EXPECT_EQ(front[0].file, d + "/moop/front.json#0");
  ASSERT_TRUE(front[0].genome.environment.has_value());
  EXPECT_EQ(front[0].genome.environment->config_hash,
            evolution::load_genome(d + "/moop/best_f1.json").environment->config_hash);
  const auto soop = trials::collect_trial_genomes(d + "/soop");
  ASSERT_EQ(soop.size(), 2u);
  EXPECT_EQ(soop[1].file, d + "/soop/best_f2.json");
  // population.json as a file; a folder of run folders takes each run's controllers, not its other files.
  EXPECT_EQ(trials::collect_trial_genomes(d + "/moop/population.json").size(), 56u);
  EXPECT_EQ(trials::collect_trial_genomes(d).size(), members + 2);
  const auto r = run_evonav("test --genomes " + d + " --maze " + evonav::testing::source("mazes/testing.json") +
                            " --quiet --out " + d + "/t");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(io::read_csv(d + "/t/trials.csv").rows(), members + 2);
}

TEST(Trials, ReachByRunKeepsTwoSeedsOfACaseApart) {
  const auto genome = [](const std::string& run, std::uint64_t seed) {
    evolution::Genome g;
    g.kind = "ffnc";
    g.origin = evolution::Origin{run, "ffnc-moop", 10, seed, 0};
    return g;
  };
  const std::vector<trials::TrialGenome> genomes = {
      {"a.json", genome("run", 3)}, {"b.json", genome("run", 4)}, {"c.json", genome("run", 4)}};
  std::vector<trials::Trial> trials(6);
  for (std::size_t i = 0; i < trials.size(); ++i) {
    trials[i].genome = i / 2;
    trials[i].episode.end = i == 3 || i == 4 ? engine::EndReason::reached : engine::EndReason::budget;
  }
  const auto rows = trials::reach_by_run(genomes, trials);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].run, "run (seed 3)");
  EXPECT_EQ(rows[0].trials, 2);
  EXPECT_EQ(rows[0].reached, 0);
  EXPECT_EQ(rows[1].run, "run (seed 4)");
  EXPECT_EQ(rows[1].trials, 4);
  EXPECT_EQ(rows[1].reached, 2);
  const auto [lo, hi] = trials::wilson_interval(2, 4);
  EXPECT_DOUBLE_EQ(rows[1].low, lo);
  EXPECT_DOUBLE_EQ(rows[1].high, hi);
  EXPECT_TRUE(trials::cases_span_runs(rows));
  EXPECT_FALSE(trials::cases_span_runs({rows[0]}));
  EXPECT_NE(trials::run_reach_markdown(rows).find("| ffnc-moop | run (seed 4) | 4 | 2 | 50.0% |"), std::string::npos);
}

TEST(Trials, TestTablesRunsApartAndFindsTheTrainingMazeFromAnyFolder) {
  const auto d = dir("by-run");
  fs::create_directories(d + "/work/mazes");
  fs::copy_file(evonav::testing::source("mazes/training.json"), d + "/work/mazes/training.json");
  // Two runs of one case, started in d/work with a relative maze path.
  for (int seed : {3, 4}) {
    const auto r = run_evonav(fmt::format("evolve --controller cpnc --mode soop-f1 --generations 1+1 --seed {} --maze "
                                          "mazes/training.json --quiet --out runs/s{}",
                                          seed, seed),
                              "cd " + d + "/work &&");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  // Tested from another folder, learning first in each genome's own training maze: found beside the runs.
  const auto out = d + "/test";
  const auto t =
      run_evonav("test --genomes " + d + "/work/runs/s3 --genomes " + d + "/work/runs/s4 --maze " +
                     evonav::testing::source("mazes/testing.json") + " --learn training --quiet --out " + out,
                 "cd / &&");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto md = slurp(out + "/summary.md");
  EXPECT_NE(md.find("## By run"), std::string::npos) << md;
  EXPECT_NE(md.find("| cpnc-soop-f1 | run (seed 3) | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| cpnc-soop-f1 | run (seed 4) | 2 |"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(out + "/summary-runs.csv"));
}

namespace {

// A set of four small grid mazes for training, two for validation and three for testing.
std::string small_set(const std::string& d) {
  io::write_file_atomic(d + "/myset.json", R"({"name": "myset", "parts": [{"family": "grid", "params": {"cell": 12},
    "splits": {"train": [0, 3], "validation": [100, 101], "test": [200, 202]}}]})");
  return d + "/myset.json";
}

}  // namespace

TEST(Trials, ARunOnASetIsTestedFromAnyFolderAndAMissingSetIsNamedWithWhoNeedsIt) {
  const auto d = dir("set-run");
  fs::create_directories(d + "/lab");
  small_set(d + "/lab");
  const auto r = run_evonav(
      "evolve --controller ffnc --mode moop --generations 1+1 --population 8 --maze-set myset.json:train --set "
      "start_poses=random --quiet --out run-ffnc",
      "cd " + d + "/lab &&");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = run_evonav(
      "test --genomes " + d + "/lab/run-ffnc --maze-set " + d + "/lab/myset.json:test --quiet --out " + d + "/t1",
      "cd / &&");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  fs::rename(d + "/lab/myset.json", d + "/lab/moved.json");
  const auto m = run_evonav("test --genomes " + d + "/lab/run-ffnc --maze " +
                                evonav::testing::source("mazes/testing.json") + " --quiet --out " + d + "/t2",
                            "cd / &&");
  EXPECT_EQ(m.exit_code, 2);
  EXPECT_NE(m.err.find("run-ffnc/config.json: training_mazes.set: myset.json: cannot open file"), std::string::npos)
      << m.err;
  EXPECT_FALSE(fs::exists(d + "/t2"));
}

TEST(Trials, MazesOfOneLayoutAreRefusedAndTrainingMazesAreWarnedAboutAndMarked) {
  const auto d = dir("overlap");
  const auto set = small_set(d);
  const auto r = run_evonav("evolve --controller ffnc --mode moop --generations 1+1 --population 8 --maze-set " + set +
                            ":train --quiet --out " + d + "/run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The same walls under two names: a maze file written from the set, beside the set's split.
  ASSERT_EQ(run_evonav("maze set --split test --out " + d + "/files " + set).exit_code, 0);
  const auto same = run_evonav("test --genomes " + d + "/run --maze-set " + set + ":test --maze " + d +
                               "/files/grid-201.json --quiet --out " + d + "/t0");
  EXPECT_EQ(same.exit_code, 2);
  EXPECT_NE(same.err.find("mazes '" + d + "/files/grid-201.json' and 'grid-201' are one maze"), std::string::npos)
      << same.err;
  EXPECT_FALSE(fs::exists(d + "/t0"));
  // Training and test mazes together: the four training mazes are named and their trials marked.
  const auto t = run_evonav("test --genomes " + d + "/run --maze-set " + set + ":train --maze-set " + set +
                            ":test --quiet --out " + d + "/t1");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  for (const char* label : {"grid-0", "grid-1", "grid-2", "grid-3"})
    EXPECT_NE(t.err.find(fmt::format("warning: maze {} is a training maze of", label)), std::string::npos) << t.err;
  EXPECT_EQ(t.err.find("maze grid-200 is a training maze"), std::string::npos) << t.err;
  const auto csv = io::read_csv(d + "/t1/trials.csv");
  const auto col = csv.column("training_maze");
  std::size_t marked = 0;
  for (std::size_t i = 0; i < csv.rows(); ++i) {
    const auto maze = csv.cell(i, csv.column("maze"));
    const bool train = maze.size() == 6;  // grid-0 .. grid-3, not grid-200 .. grid-202
    EXPECT_EQ(csv.cell(i, col), train ? "1" : "0") << csv.cell(i, csv.column("maze"));
    marked += train ? 1 : 0;
  }
  EXPECT_GT(marked, 0u);
  EXPECT_LT(marked, csv.rows());
  EXPECT_NE(slurp(d + "/t1/summary.md").find("4 of the 7 mazes are training mazes"), std::string::npos);
  // A clean test keeps its columns.
  const auto clean = run_evonav("test --genomes " + d + "/run --maze-set " + set + ":test --quiet --out " + d + "/t2");
  ASSERT_EQ(clean.exit_code, 0) << clean.err;
  EXPECT_EQ(slurp(d + "/t2/trials.csv").find("training_maze"), std::string::npos);
}

TEST(Trials, AMissingTrainingMazeIsFoundBeforeTheOutputFolderIsMade) {
  const auto d = dir("missing-training");
  auto g = constant_forward();
  g.environment = evolution::Environment{};
  g.environment->training_maze = "nowhere/none.json";
  evolution::save_genome(d + "/g.json", g);
  io::write_file_atomic(d + "/open.json", mazes::maze_text(corridor(false)));
  const auto r =
      run_evonav("test --genomes " + d + "/g.json --maze " + d + "/open.json --learn training --out " + d + "/out");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("g.json: its training maze: nowhere/none.json: cannot open file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/out"));
}

TEST(Trials, TheTestPageStaysUnderTwoMegabytesFor600TrialsOf500Steps) {
  const auto d = dir("page-size");
  // 600 members that stand still (every weight 0: both wheels sigmoid(0) - 0.5 = 0) for the whole 500 steps.
  evolution::Genome still = constant_forward();
  std::fill(still.genes.begin(), still.genes.end() - 1, 0.0);  // the slope (last gene) stays 5
  nlohmann::json pop = {{"generation", 1}, {"case", "ffnc-moop"}, {"individuals", nlohmann::json::array()}};
  for (int i = 0; i < 600; ++i) pop["individuals"].push_back(evolution::to_json(still));
  io::write_file_atomic(d + "/population.json", pop.dump());
  io::write_file_atomic(d + "/open.json", mazes::maze_text(corridor(false)));
  const auto r = run_evonav("test --genomes " + d + "/population.json --maze " + d + "/open.json --out " + d + "/t");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto csv = io::read_csv(d + "/t/trials.csv");
  ASSERT_EQ(csv.rows(), 600u);
  EXPECT_EQ(csv.cell(0, csv.column("steps")), "500");
  EXPECT_LE(fs::file_size(d + "/t/report-data.js"), 2'000'000u);
  EXPECT_NE(r.err.find("report.html replays 59 of the 600 trials (--viewer-steps takes more)"), std::string::npos)
      << r.err;
  const auto more = run_evonav("test --genomes " + d + "/population.json --maze " + d +
                               "/open.json --viewer-steps 60120 --quiet --out " + d + "/t2");
  ASSERT_EQ(more.exit_code, 0) << more.err;
  const auto counts = study::report_data_counts(d + "/t2");
  ASSERT_TRUE(counts.has_value());
  EXPECT_EQ(counts->first, 120u);
}

TEST(Trials, TheOodReferenceOfARunsGenomeIsItsSampleEpochAtTheDrawnStarts) {
  // A run on two mazes from random starts: its genome's reference replays both mazes from every drawn slot.
  auto c = std::make_shared<evolution::EvolutionConfig>();
  c->training_mazes = mazes::maze_list_of_files(
      {evonav::testing::source("mazes/training.json"), evonav::testing::source("mazes/suite/cross.json")},
      c->robot.radius);
  c->maze = c->training_mazes.mazes.front();
  c->start_poses = evolution::StartPoses::random;
  c->groups = 2;
  auto rng = evolution::stream(3, "ood-run");
  auto g = evolution::random_genome("ffnc", {}, rng);
  g.origin = evolution::Origin{"run", "ffnc-moop", 3, c->seed, 1};
  g.environment = evolution::environment_of(*c);
  const auto testing = mazes::load_maze(evonav::testing::source("mazes/testing.json"));
  trials::TrialOptions o;
  o.ood = true;
  o.steps = 300;
  const std::vector<trials::TrialMaze> mazes{{"testing", testing, {0}, std::nullopt}};
  const auto trials = trials::run_trials({{"g.json", g, c, ""}}, mazes, o);
  ASSERT_EQ(trials.size(), 1u);
  ASSERT_TRUE(trials[0].ood.has_value());
  // The same by hand: the episodes of generation 3's epoch, every slot, and the test episode's own inputs.
  std::vector<trials::ReferenceEpisode> episodes;
  for (const auto& e : evolution::scored_episodes(evolution::prepare_fresh(evolution::training_schedule(*c)), 3, -1))
    episodes.push_back({&c->training_mazes.mazes[static_cast<std::size_t>(e.maze)], e.pose});
  ASSERT_EQ(episodes.size(), 4u);
  EXPECT_NE(episodes[0].pose.x, evolution::start_pose(c->maze, 0).x);  // drawn, not the maze's fixed start
  const auto ref = trials::ood_reference(g, *g.environment, episodes);
  engine::EpisodeOptions test(g.environment->episode);
  test.max_steps = 300;
  test.stop_on_touch = true;
  std::vector<controllers::Inputs> inputs;
  test.inputs = &inputs;
  const auto e = evolution::run_genome(g, testing, c->robot, evolution::start_pose(testing, 0), test, false);
  const auto want = trials::ood_of(inputs, e.quantisation_error, ref);
  EXPECT_EQ(trials[0].ood->median, want.median);
  EXPECT_EQ(trials[0].ood->p90, want.p90);
  // A genome file on its own is measured against every start of the maze its environment names: another reference.
  const auto alone = trials::run_trials({{evonav::testing::source("g.json"), g}}, mazes, [&] {
    auto x = o;
    x.training_maze = c->maze;
    return x;
  }());
  EXPECT_NE(alone[0].ood->median, trials[0].ood->median);
}
