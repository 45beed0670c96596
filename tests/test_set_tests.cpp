// The experiment's tests on whole maze-set splits (study/set_tests.hpp) and the generalist preset that uses
// them: a tiny SOOP experiment on one named objective, its champions and the baselines tested on a small set's splits,
// and the preset's definition against the study's plan.
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "study/set_tests.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <filesystem>

using namespace evonav;
using namespace evonav::study;
using namespace evonav::trials;
namespace fs = std::filesystem;
using evonav::testing::run_evonav;
using evonav::testing::slurp;
using nlohmann::json;

namespace {

// A small set of two splits and a tiny SOOP experiment on `progress` that tests on both, beside wall_follow.
const std::string& experiment_dir() {
  static const std::string dir = [] {
    const std::string d = ::testing::TempDir() + "evonav_set_tests_" + std::to_string(::getpid());
    fs::remove_all(d);
    fs::create_directories(d);
    io::write_file_atomic(d + "/set.json", R"({"name": "s", "parts": [
      {"family": "grid", "params": {"cell": 12}, "splits": {"test": [10, 13]}},
      {"family": "pillars", "splits": {"ood": [20, 21]}}]})");
    const json config = {
        {"controllers", {"ffnc"}},
        {"modes", {"soop"}},
        {"runs", 1},
        {"adaptation_runs", 0},
        {"test_sets", {d + "/set.json:test", d + "/set.json:ood"}},
        {"baselines", {"wall_follow"}},
        {"run",
         {{"mode", "soop"}, {"objectives", {"progress"}}, {"population", 8}, {"groups", 2},
          {"generations_phase1", 1}, {"generations_phase2", 2}, {"max_steps", 40}}}};
    io::write_file_atomic(d + "/experiment-config.json", config.dump());
    const auto r = run_evonav("experiment --config " + d + "/experiment-config.json --no-figures --quiet --out " + d +
                              "/out");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return dir;
}

}  // namespace

TEST(SetTests, FoldersAreTheSplitsNamesMadeDistinct) {
  EXPECT_EQ(set_test_folders({"a.json:test", "b.json:ood", "c.json:test"}),
            (std::vector<std::string>{"test", "ood", "test-2"}));
}

TEST(SetTests, ASoopExperimentTestsItsNamedChampionAndTheBaselinesOnEverySplit) {
  const auto d = experiment_dir() + "/out";
  // The champion of SOOP on `progress` is best_progress.json, not best_f2.json.
  const auto tested = evolution::load_genome(d + "/genomes/ffnc-soop/best-run-01.json");
  EXPECT_EQ(tested.genes, evolution::load_genome(d + "/runs/ffnc-soop/run-01/best_progress.json").genes);
  for (const auto& [split, mazes] : {std::pair{"test", 4u}, std::pair{"ood", 2u}}) {
    const auto rows = io::read_csv(d + "/tests/" + split + "/trials.csv");
    ASSERT_EQ(rows.rows(), 2 * mazes) << split;  // the controller and the baseline, one trial per maze
    const auto kind = rows.column("kind");
    std::size_t baseline = 0;
    for (std::size_t i = 0; i < rows.rows(); ++i) baseline += rows.cell(i, kind) == "wall_follow";
    EXPECT_EQ(baseline, mazes);
    // The report names the split by its set file's name (experiment.json keeps the whole path).
    EXPECT_NE(slurp(d + "/report.md").find(std::string("## The test on set.json:") + split + "\n"), std::string::npos);
  }
  // The setup names the search and its objective.
  EXPECT_NE(slurp(d + "/report.md").find("| search | nsga2 on progress |"), std::string::npos);
  // The baseline's trials are those `evonav test --baseline` gives on the same split.
  const auto t = experiment_dir() + "/alone";
  fs::remove_all(t);
  ASSERT_EQ(run_evonav("test --baseline wall_follow --maze-set " + experiment_dir() + "/set.json:test --quiet --out " + t)
                .exit_code,
            0);
  const auto alone = io::read_csv(t + "/trials.csv"), together = io::read_csv(d + "/tests/test/trials.csv");
  const auto end_a = alone.column("end"), end_t = together.column("end"), kind = together.column("kind");
  std::vector<std::string> a, b;
  for (std::size_t i = 0; i < alone.rows(); ++i) a.push_back(alone.cell(i, end_a));
  for (std::size_t i = 0; i < together.rows(); ++i) {
    if (together.cell(i, kind) == "wall_follow") b.push_back(together.cell(i, end_t));
  }
  EXPECT_EQ(a, b);
  // experiment.json records the sets and baselines and reads back to the same config.
  const auto j = io::read_json_file(d + "/experiment.json");
  EXPECT_EQ(j["baselines"], json({"wall_follow"}));
  EXPECT_EQ(j["test_sets"].size(), 2u);
}

TEST(SetTests, BadSetsAndBaselinesAreNamed) {
  auto c = experiment_preset("tiny");
  c.run.maze_file = evonav::testing::source("mazes/training.json");
  c.run.maze = mazes::load_maze(c.run.maze_file);
  c.baselines = {"ffnc"};
  EXPECT_EQ(evonav::testing::input_error([&] { validate(c, "x.json"); }),
            "x.json: baselines: ffnc: not a baseline (baselines: bug, wall_follow)");
  c.baselines = {"bug", "bug"};
  EXPECT_NE(evonav::testing::input_error([&] { validate(c, "x.json"); }).find("baselines: 'bug' is listed twice"),
            std::string::npos);
  c.baselines = {};
  c.test_sets = {"/no/such/set.json:test"};
  EXPECT_NE(evonav::testing::input_error([&] { validate(c, "x.json"); }).find("/no/such/set.json"), std::string::npos);
  // Presets without test sets keep experiment.json as it was: no new fields.
  const auto j = to_json(experiment_preset("tiny"));
  EXPECT_FALSE(j.contains("test_sets"));
  EXPECT_FALSE(j.contains("baselines"));
}

TEST(SetTests, TheGeneralistPresetIsTheStudysWinningArmForEveryKind) {
  const auto g = experiment_preset("generalist");
  EXPECT_EQ(g.controllers, (std::vector<std::string>{"cpnc", "ffnc", "elman"}));
  EXPECT_EQ(g.modes, (std::vector<evolution::Mode>{evolution::Mode::soop}));
  EXPECT_EQ(g.runs, 10);
  EXPECT_EQ(g.adaptation_runs, 0);
  EXPECT_EQ(g.baselines, (std::vector<std::string>{"wall_follow", "bug"}));
  // Its run over the bundled set, as the plan's arms train: 3x10^5 episodes of 400 steps, chosen on validation.
  const auto set = evonav::testing::source("mazes/sets/study-3.json");
  const auto run = evolution::config_from_json(generalist_run(set), "generalist");
  EXPECT_EQ(run.budget_episodes, 300000);
  EXPECT_EQ(run.episode.max_steps, 400);
  EXPECT_EQ(run.mode, evolution::Mode::soop);
  EXPECT_EQ(run.champion, evolution::Champion::validation);
  EXPECT_EQ(run.validation_mazes.size(), 50u);
  EXPECT_EQ(run.maze_schedule, evolution::MazeSchedule::fresh);
  // The plan's base is this run: every field of docs/generalisation/study-3/base.json but its comment and kind.
  auto base = io::read_json_file(evonav::testing::source("docs/generalisation/study-3/base.json"));
  auto ours = generalist_run("docs/generalisation/sets/study-3.json");
  for (const char* k : {"comment", "controller"}) base.erase(k);
  EXPECT_EQ(ours, base);
  // The bundled set is the study's, and the bundled students are the study's warm arm's first means.
  EXPECT_EQ(io::read_json_file(set)["parts"],
            io::read_json_file(evonav::testing::source("docs/generalisation/sets/study-3.json"))["parts"]);
  for (const char* k : {"ffnc", "elman", "cpnc"}) {
    EXPECT_EQ(slurp(evonav::testing::source(std::string("mazes/students/study-3-") + k + ".json")),
              slurp(evonav::testing::source(std::string("docs/generalisation/study-3/results/students/") + k +
                                            "/student.json")))
        << k;
  }
  EXPECT_NE(run_evonav("experiment --help").out.find("generalist"), std::string::npos);
}
