// `evonav study`: plan validation, shared runs, the statistics of the comparison (Holm, rank-biserial), a tiny
// plan end to end, and a resumed study equal to an uninterrupted one.
#include "evolution/run.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "study/study.hpp"
#include "study/viewer.hpp"

#include "test_util.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

using namespace evonav;
using evonav::testing::run_evonav;
using evonav::testing::slurp;
using evonav::testing::source;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

study::ExperimentConfig tiny_base(const std::string& preset) {
  auto c = study::experiment_preset(preset);
  c.run.maze_file = source("mazes/training.json");
  c.run.maze = mazes::load_maze(c.run.maze_file, c.run.robot.radius);
  c.testing_maze_file = source("mazes/testing.json");
  c.testing_maze = mazes::load_maze(c.testing_maze_file, c.run.robot.radius);
  c.suite_files = {source("mazes/suite/l-corridor.json")};
  c.suite = {mazes::load_maze(c.suite_files[0], c.run.robot.radius)};
  return c;
}

json tiny_plan() {
  return json::parse(R"({"name": "t", "preset": "tiny", "runs": 2, "seed": 3,
    "variants": [{"label": "literal"},
                 {"label": "ring", "override": {"run": {"params": {"neighbourhood": "ring"}}}}]})");
}

std::string plan_error(const json& j) {
  try {
    study::load_plan(j, "plan.json", tiny_base);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string dir(const std::string& name) {
  const auto d = ::testing::TempDir() + "evonav_study_" + name + "_" + std::to_string(::getpid());
  fs::remove_all(d);
  return d;
}

// Every regular file under `d` (links followed) with its bytes, by relative path.
std::map<std::string, std::string> files(const std::string& d) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(d, fs::directory_options::follow_directory_symlink)) {
    if (e.is_regular_file()) out[fs::relative(e.path(), d).string()] = slurp(e.path().string());
  }
  return out;
}

}  // namespace

TEST(Study, PlanErrorsNameTheFieldAndTheVariant) {
  auto j = tiny_plan();
  j["rns"] = 3;
  EXPECT_NE(plan_error(j).find("plan.json: rns: unknown field"), std::string::npos) << plan_error(j);
  j = tiny_plan();
  j["variants"][1]["override"]["run"]["params"]["neighbourhood"] = "torus";
  EXPECT_NE(plan_error(j).find("variants[1] (ring)"), std::string::npos) << plan_error(j);
  EXPECT_NE(plan_error(j).find("torus"), std::string::npos) << plan_error(j);
  j = tiny_plan();
  j["variants"][1]["label"] = "literal";
  EXPECT_NE(plan_error(j).find("'literal' names two variants"), std::string::npos) << plan_error(j);
  j = tiny_plan();
  j["variants"][0]["label"] = "../up";
  EXPECT_NE(plan_error(j).find("is not a folder name"), std::string::npos) << plan_error(j);
  j = tiny_plan();
  j["variants"][0]["override"] = {{"seed", 4}};
  EXPECT_NE(plan_error(j).find("'seed' is the plan's to set"), std::string::npos) << plan_error(j);
  j = tiny_plan();
  j["log"] = "verbose";
  EXPECT_NE(plan_error(j).find("plan.json: log: 'verbose' is unknown"), std::string::npos) << plan_error(j);
  j = tiny_plan();
  j["variants"] = json::array();
  EXPECT_NE(plan_error(j).find("plan.json: variants: expected a non-empty array"), std::string::npos);
}

TEST(Study, CommandRefusesABadPlanWithoutOutput) {
  const auto d = dir("badplan");
  fs::create_directories(d);
  auto j = tiny_plan();
  j["variants"][1]["override"]["run"]["population"] = -5;
  io::write_file_atomic(d + "/plan.json", j.dump());
  const auto r = run_evonav(fmt::format("study --plan {0}/plan.json --out {0}/out", d));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("population"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/out"));
}

TEST(Study, VariantsShareTheRunsTheyHaveInCommon) {
  const auto p = study::load_plan(tiny_plan(), "plan.json", tiny_base);
  // 2 variants x 6 cases x 2 runs; the ring variant's FFNC runs are the literal ones (the FFNC ignores the
  // Kohonen switches), so 24 runs are 18 distinct.
  const auto refs = study::study_runs(p, "/nowhere");
  EXPECT_EQ(refs.size(), 18u);
  const auto e = study::estimate_study(p, "/nowhere");
  EXPECT_EQ(e.runs, 24);
  EXPECT_EQ(e.distinct, 18);
  EXPECT_EQ(e.done, 0);
  EXPECT_GT(e.cpu_seconds, 0.0);
}

TEST(Study, TinyPlanEndToEndAndAResumeGivesTheSameBytes) {
  const auto p = study::load_plan(tiny_plan(), "plan.json", tiny_base);
  const auto whole = dir("whole"), resumed = dir("resumed");
  ASSERT_TRUE(study::run_study(p, whole));
  const auto rows = study::analyse_study(p, whole);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].label, "literal");
  EXPECT_EQ(rows[0].reach.at("cpnc-soop-f2").first, 2);  // the best of each of the 2 runs
  EXPECT_EQ(rows[0].suite.at("cpnc-soop-f2").first, 2);  // one suite maze with one start
  // The ring variant links its FFNC runs to the literal ones.
  EXPECT_EQ(fs::read_symlink(whole + "/variants/ring/runs/ffnc-moop/run-01"),
            fs::read_symlink(whole + "/variants/literal/runs/ffnc-moop/run-01"));
  EXPECT_NE(fs::read_symlink(whole + "/variants/ring/runs/cpnc-moop/run-01"),
            fs::read_symlink(whole + "/variants/literal/runs/cpnc-moop/run-01"));
  // log = summary: generations.csv holds its header only.
  const auto gen = slurp(whole + "/variants/literal/runs/cpnc-moop/run-01/generations.csv");
  EXPECT_EQ(std::count(gen.begin(), gen.end(), '\n'), 1);
  const auto csv = slurp(whole + "/study.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_NE(slurp(whole + "/study.md").find("| ring |"), std::string::npos);
  EXPECT_TRUE(fs::exists(whole + "/variants/ring/report.md"));
  // The pages: the study's tables, and each variant's with its tested controllers to replay.
  EXPECT_NE(slurp(whole + "/report.html").find("<td>ring</td>"), std::string::npos);
  EXPECT_FALSE(fs::exists(whole + "/report-data.js"));
  const auto counts = study::report_data_counts(whole + "/variants/ring");
  ASSERT_TRUE(counts.has_value());
  EXPECT_GE(counts->first, 2u);

  // Stopped after a few generations, then continued: the same files.
  int polls = 0;
  study::ExperimentHooks stop;
  stop.should_stop = [&] { return ++polls > 7; };
  ASSERT_FALSE(study::run_study(p, resumed, stop));
  ASSERT_TRUE(study::run_study(p, resumed));
  study::analyse_study(p, resumed);
  const auto a = files(whole), b = files(resumed);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_EQ(b.at(name), bytes) << name;
  }
}

TEST(Study, TheGapTableListsTheVariantsThatValidate) {
  study::StudyPlan plan;
  study::VariantResult plain, validated;
  plain.label = "R0";
  validated.label = "R3";
  validated.gaps["ffnc-moop"] = {{1.0, 2.0, 3.0}, {0.1, 0.2, 0.3}, {0.0, 0.5, 1.0}};
  const auto without = study::study_markdown(plan, {plain});
  EXPECT_EQ(without.find("Generalisation gap"), std::string::npos);
  const auto with = study::study_markdown(plan, {plain, validated});
  // Medians [q1, q3] of three runs (R's type 7): 2 [1.5, 2.5], 0.2 [0.15, 0.25], 0.5 [0.25, 0.75].
  EXPECT_NE(with.find("| R3 | ffnc-moop | 3 | 2.000 [1.500, 2.500] | 0.200 [0.150, 0.250] | 0.500 [0.250, 0.750] |"),
            std::string::npos)
      << with;
  const auto gap_section = with.substr(with.find("## Generalisation gap"));
  EXPECT_EQ(gap_section.find("| R0 |"), std::string::npos);  // R0's runs do not validate
}
