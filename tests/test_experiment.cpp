// The whole study on a tiny preset: every file of the report is produced and consistent with the run files.
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/run.hpp"
#include "evolution/search/nsga2.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "study/analysis.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>
#include <unistd.h>

#include <sys/wait.h>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

using namespace evonav;
using namespace evonav::evolution;
using namespace evonav::study;
using namespace evonav::trials;
namespace fs = std::filesystem;
using evonav::testing::run_evonav;
using evonav::testing::slurp;

namespace {

std::vector<std::vector<std::string>> csv(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> row;
    std::stringstream ls(line);
    for (std::string v; std::getline(ls, v, ',');) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

// The tiny experiment, run once through the CLI for the whole file.
const std::string& experiment_dir() {
  static const std::string dir = [] {
    // ctest runs each test in its own process: each gets its own experiment folder.
    const std::string d = ::testing::TempDir() + "evonav_experiment_tiny_" + std::to_string(::getpid());
    fs::remove_all(d);
    const auto r = run_evonav("experiment --preset tiny --quiet --out " + d);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return dir;
}

ExperimentConfig tiny_config() {
  return experiment_from_json(io::read_json_file(experiment_dir() + "/experiment.json"), "experiment.json",
                              experiment_preset("tiny"));
}

}  // namespace

TEST(Experiment, WritesEveryFileOfTheReport) {
  const fs::path d = experiment_dir();
  for (const char* f :
       {"report.md", "experiment.json", "tables/table1.csv", "tables/wilcoxon.csv", "tables/generalisation.csv",
        "tables/generalisation_summary.csv", "series/box_cpnc-moop_s_measure.csv", "series/fronts_cpnc-moop.csv",
        "series/combined_front_ffnc-moop.csv", "series/adapt_moop_reach.csv"}) {
    EXPECT_TRUE(fs::exists(d / f)) << f;
  }
  const auto report = slurp(d / "report.md");
  // Every image the report embeds exists, relative to report.md.
  std::size_t pos = 0;
  int images = 0;
  while ((pos = report.find("](figures/", pos)) != std::string::npos) {
    const auto end = report.find(')', pos);
    const std::string rel = report.substr(pos + 2, end - pos - 2);
    EXPECT_TRUE(fs::exists(d / rel)) << rel;
    ++images;
    pos = end;
  }
  EXPECT_GE(images, 10 + 8);  // 10 path figures + the charts (gnuplot is installed by the set-up script)
  EXPECT_NE(report.find("Table 1"), std::string::npos);
  EXPECT_NE(report.find("| best F2, SOOP-F2 |"), std::string::npos);
  EXPECT_NE(report.find("2.1 [1.6, 2.6]"), std::string::npos);  // the paper's value beside ours
  EXPECT_NE(report.find("Generalisation test"), std::string::npos);
  EXPECT_NE(report.find("wall time"), std::string::npos);
}

TEST(Experiment, Table1MediansEqualThoseRecomputedFromTheRunFiles) {
  const fs::path d = experiment_dir();
  const auto c = tiny_config();
  std::map<std::string, std::vector<double>> finals;  // "cpnc,best_f1" -> values
  for (const auto& r : training_runs(c, d.string())) {
    const auto rows = csv(fs::path(r.dir) / "summary.csv");
    const auto& last = rows.back();
    const int col = r.config.mode == Mode::soop_f1 ? 2 : (r.config.mode == Mode::soop_f2 ? 3 : 4);
    finals[r.config.controller + "," + to_string(r.config.mode)].push_back(std::stod(last[col]));
  }
  int checked = 0;
  for (const auto& row : csv(d / "tables" / "table1.csv")) {
    const auto& v = finals.at(row[2] + "," + row[0]);
    EXPECT_EQ(std::stoul(row[3]), v.size());
    EXPECT_NEAR(std::stod(row[4]), median(v), 1e-12) << row[0] << " " << row[2];
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}

TEST(Experiment, CombinedFrontIsNonDominatedAndMadeOfRunFrontPoints) {
  const fs::path d = experiment_dir();
  for (const char* k : {"cpnc", "ffnc"}) {
    std::set<std::pair<double, double>> run_points;
    for (const auto& row : csv(d / "series" / fmt::format("fronts_{}-moop.csv", k))) {
      run_points.insert({std::stod(row[1]), std::stod(row[2])});
    }
    const auto combined = csv(d / "series" / fmt::format("combined_front_{}-moop.csv", k));
    ASSERT_FALSE(combined.empty());
    std::vector<Objs> pts;
    for (const auto& row : combined) {
      const std::pair<double, double> p{std::stod(row[0]), std::stod(row[1])};
      EXPECT_TRUE(run_points.count(p)) << "a combined-front point that no run front has";
      pts.push_back({-p.first, -p.second});
    }
    for (std::size_t i = 0; i < pts.size(); ++i) {
      for (std::size_t j = 0; j < pts.size(); ++j) EXPECT_FALSE(dominates(pts[i], pts[j])) << k;
    }
    // Nothing of the run fronts dominates a combined-front point.
    for (const auto& q : run_points) {
      for (const auto& p : pts) EXPECT_FALSE(dominates({-q.first, -q.second}, p));
    }
  }
}

TEST(Experiment, GeneralisationTableCoversEveryTestedController) {
  const fs::path d = experiment_dir();
  const auto rows = csv(d / "tables" / "generalisation.csv");
  std::map<std::string, int> tested, reached;
  for (const auto& r : rows) {
    ++tested[r[0]];
    reached[r[0]] += r[6] == "1";
    EXPECT_TRUE(fs::exists(d / r[3])) << r[3];  // the genome file it names
    EXPECT_TRUE(r[9] == "reached" || r[9] == "collision" || r[9] == "budget");
    if (r[6] == "1") {
      EXPECT_EQ(r[9], "reached");
    }
  }
  EXPECT_EQ(tested["cpnc-soop-f2"], 2);  // the best of each of the 2 runs
  for (const auto& r : csv(d / "tables" / "generalisation_summary.csv")) {
    EXPECT_EQ(std::stoi(r[1]), tested[r[0]]);
    EXPECT_EQ(std::stoi(r[2]), reached[r[0]]);
  }
}

TEST(Experiment, RerunningContinuesWithoutRedoingRuns) {
  const fs::path d = experiment_dir();
  const auto before =
      fs::last_write_time(fs::path(training_runs(tiny_config(), d.string()).front().dir) / "summary.csv");
  const auto r = run_evonav("experiment --preset tiny --quiet --no-figures --out " + d.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(fs::last_write_time(fs::path(training_runs(tiny_config(), d.string()).front().dir) / "summary.csv"),
            before);
  // Other settings on the same folder are refused.
  const auto other = run_evonav("experiment --preset tiny --runs 3 --quiet --out " + d.string());
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("other settings (runs: 3 given, 2 in the folder)"), std::string::npos) << other.err;
}

TEST(Experiment, RunSeedsDifferAcrossRunsAndCases) {
  const auto refs = training_runs(tiny_config(), "x");
  std::set<std::uint64_t> seeds;
  for (const auto& r : refs) seeds.insert(r.config.seed);
  EXPECT_EQ(seeds.size(), refs.size());
  EXPECT_EQ(refs.size(), 6u * 2u);
}

TEST(Experiment, BadOptionsAreRefused) {
  EXPECT_EQ(run_evonav("experiment --preset huge --out /tmp/evonav_x").exit_code, 2);
  EXPECT_EQ(run_evonav("experiment --preset tiny --runs -3 --out /tmp/evonav_x").exit_code, 2);
  EXPECT_EQ(run_evonav("experiment --preset tiny --generations 3x --out /tmp/evonav_x").exit_code, 2);
  EXPECT_EQ(run_evonav("experiment --preset tiny --generations 0 --out /tmp/evonav_x").exit_code, 2);
}

TEST(Experiment, OneGenerationsNumberSetsPhaseTwoOnly) {
  const auto d = ::testing::TempDir() + "evonav_exp_gen";
  fs::remove_all(d);
  ASSERT_EQ(run_evonav("experiment --preset tiny --generations 4 --adaptation-runs 0 --no-figures --quiet --out " + d)
                .exit_code,
            0);
  const auto j = io::read_json_file(d + "/experiment.json");
  EXPECT_EQ(j["run"]["generations_phase1"], study::experiment_preset("tiny").run.generations_phase1);
  EXPECT_EQ(j["run"]["generations_phase2"], 4);
}

TEST(Experiment, QuickPresetSmoke) {
  // The README's main job: the quick preset end to end, figures included.
  const std::string d = ::testing::TempDir() + "evonav_experiment_quick_" + std::to_string(::getpid());
  fs::remove_all(d);
  const auto r = run_evonav("experiment --preset quick --quiet --out " + d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(fs::path(d) / "report.md"));
  EXPECT_TRUE(fs::exists(fs::path(d) / "figures" / "fig13-moop-s-measure.png"));
  EXPECT_TRUE(fs::exists(fs::path(d) / "figures" / "fig14a2-cpnc-moop-best-f2-testing.png"));
  fs::remove_all(d);
}

TEST(Experiment, SigintStopsCleanlyAndTheSameCommandContinues) {
  const std::string d = ::testing::TempDir() + "evonav_experiment_sigint_" + std::to_string(::getpid());
  fs::remove_all(d);
  const std::string args =
      "experiment --preset tiny --generations 10+800 --adaptation-runs 0 --no-figures --quiet --out " + d;
  const pid_t pid = evonav::testing::spawn(args);
  // Wait until some run has checkpointed, then interrupt.
  for (int i = 0; i < 20000; ++i) {
    if (fs::exists(fs::path(d) / "runs" / "cpnc-soop-f1" / "run-01" / "checkpoint.json")) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 0) GTEST_SKIP() << "the experiment finished before the signal";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(fs::exists(fs::path(d) / "report.md"));
  const auto r = run_evonav(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(fs::path(d) / "report.md"));
  fs::remove_all(d);
}

TEST(Experiment, EveryCsvHeaderIsTheOneTheFormatsPageDocuments) {
  // The schema table of docs/formats.md (between the csv-schemas markers): file pattern -> header.
  const std::string readme = slurp(evonav::testing::source("docs/formats.md"));
  const auto begin = readme.find("<!-- csv-schemas -->"), end = readme.find("<!-- /csv-schemas -->");
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  std::vector<std::pair<std::regex, std::string>> schema;
  std::vector<std::string> patterns;
  std::istringstream rows(readme.substr(begin, end - begin));
  const std::regex row(R"(^\| `([^`]+)` \| `([^`]+)` \|)");
  for (std::string line; std::getline(rows, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, row)) continue;
    std::string re = std::regex_replace(m[1].str(), std::regex(R"(\.)"), R"(\.)");
    re = std::regex_replace(re, std::regex("MODE-INIT"), "(moop|soop-f1|soop-f2)-(pretrained|random)");
    re = std::regex_replace(re, std::regex("CASE"), "[a-z]+-(moop|soop-f1|soop-f2)");
    re = std::regex_replace(re, std::regex("METRIC"), "(best_f1|best_f2|s_measure)");
    re = std::regex_replace(re, std::regex("MODE"), "(moop|soop-f1|soop-f2)");
    schema.push_back({std::regex(re), m[2].str()});
    patterns.push_back(m[1].str());
  }
  ASSERT_GE(schema.size(), 15u);
  const fs::path d = experiment_dir();
  std::vector<int> matched(schema.size(), 0);
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(d)) {
    const auto rel = fs::relative(e.path(), d).generic_string();
    if (e.path().extension() != ".csv" || rel.rfind("runs/", 0) == 0 || rel.rfind("adaptation/", 0) == 0) continue;
    ++files;
    int hits = 0;
    for (std::size_t i = 0; i < schema.size(); ++i) {
      if (!std::regex_match(rel, schema[i].first)) continue;
      ++hits;
      ++matched[i];
      const std::string text = slurp(e.path().string());
      EXPECT_EQ(text.substr(0, text.find('\n')), schema[i].second) << rel;
    }
    EXPECT_EQ(hits, 1) << rel << " matches " << hits << " rows of the schema table in docs/formats.md";
  }
  EXPECT_GT(files, 20);
  for (std::size_t i = 0; i < schema.size(); ++i) EXPECT_GT(matched[i], 0) << "no file for " << patterns[i];
}

TEST(Experiment, RunsIndexNamesEveryRunWithItsSeed) {
  const fs::path d = experiment_dir();
  const auto rows = csv(d / "runs.csv");
  const auto c = tiny_config();
  ASSERT_EQ(rows.size(), training_runs(c, d.string()).size() + 4u * c.adaptation_runs);
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), 5u);
    const auto config = io::read_json_file((d / r[4] / "config.json").string());
    EXPECT_EQ(std::to_string(config["seed"].get<std::uint64_t>()), r[3]) << r[4];
  }
}

TEST(Experiment, TheSuiteMayBeASplitOfAMazeSet) {
  const auto d = ::testing::TempDir() + "evonav_suite_set_" + std::to_string(::getpid());
  fs::create_directories(d);
  io::write_file_atomic(d + "/set.json", R"({"name": "s", "family": "rooms",
    "splits": {"train": [0, 4], "test": [10, 12]}})");
  study::ExperimentConfig base;
  base.run.maze_file = evonav::testing::source("mazes/training.json");
  base.run.maze = mazes::load_maze(base.run.maze_file);
  base.testing_maze_file = evonav::testing::source("mazes/testing.json");
  base.testing_maze = mazes::load_maze(base.testing_maze_file);
  const auto c = study::experiment_from_json({{"suite_set", d + "/set.json:test"}}, "x.json", base);
  EXPECT_EQ(c.suite_files, (std::vector<std::string>{"rooms-10", "rooms-11", "rooms-12"}));
  ASSERT_EQ(c.suite.size(), 3u);
  EXPECT_EQ(c.suite[1].name, "rooms-11");
  // experiment.json embeds the mazes: reading it back does not generate them again, and gives the same config.
  const auto j = study::to_json(c);
  EXPECT_EQ(j["suite_set"], d + "/set.json:test");
  const auto back = study::experiment_from_json(j, "experiment.json", base);
  EXPECT_EQ(back.suite_files, c.suite_files);
  EXPECT_EQ(study::to_json(back)["suite"], j["suite"]);
  EXPECT_NE(evonav::testing::input_error([&] {
              study::experiment_from_json({{"suite_set", d + "/set.json:tset"}}, "x.json", base);
            }).find("split 'tset' is unknown (allowed: train, test)"),
            std::string::npos);
  EXPECT_NE(evonav::testing::input_error([&] {
              study::experiment_from_json({{"suite_set", d + "/set.json:test"}, {"suite_files", {"a.json"}}}, "x.json",
                                          base);
            }).find("give suite_set or suite_files, not both"),
            std::string::npos);
}

TEST(Experiment, TheRunsOfAKindWithAnInitialGenomeStartFromIt) {
  const auto d = ::testing::TempDir() + "evonav_initial_genomes_" + std::to_string(::getpid());
  fs::remove_all(d);
  fs::create_directories(d + "/students");
  auto rng = stream(21, "t");
  const auto ffnc = random_genome("ffnc", {}, rng), cpnc = random_genome("cpnc", {}, rng);
  save_genome(d + "/students/ffnc.json", ffnc);
  save_genome(d + "/students/cpnc.json", cpnc);
  auto base = experiment_preset("tiny");
  base.testing_maze_file = evonav::testing::source("mazes/testing.json");
  base.testing_maze = mazes::load_maze(base.testing_maze_file);
  base.run.maze_file = evonav::testing::source("mazes/training.json");
  base.run.maze = mazes::load_maze(base.run.maze_file);
  // A path beside the experiment file, kept absolute.
  const auto c = experiment_from_json({{"initial_genomes", {{"ffnc", "students/ffnc.json"}}}}, d + "/x.json", base);
  ASSERT_EQ(c.initial_genomes.size(), 1u);
  EXPECT_EQ(c.initial_genomes.at("ffnc"), fs::absolute(d + "/students/ffnc.json").string());
  EXPECT_EQ(to_json(c)["initial_genomes"]["ffnc"], c.initial_genomes.at("ffnc"));
  EXPECT_FALSE(to_json(base).contains("initial_genomes"));  // other experiments keep their bytes
  int warm = 0;
  for (const auto& r : training_runs(c, d + "/out")) {
    if (r.config.controller == "ffnc") {
      ++warm;
      EXPECT_EQ(r.config.initial_genome.genes, ffnc.genes) << r.case_name;
      EXPECT_EQ(r.config.initial_genome.from, c.initial_genomes.at("ffnc"));
    } else {
      EXPECT_TRUE(r.config.initial_genome.genes.empty()) << r.case_name;
    }
  }
  EXPECT_EQ(warm, base.runs * static_cast<int>(base.modes.size()));
  // A kind the experiment does not train, and a genome of another kind than its key, are refused by name.
  EXPECT_NE(evonav::testing::input_error([&] {
              experiment_from_json({{"initial_genomes", {{"elman", "students/ffnc.json"}}}}, d + "/x.json", base);
            }).find("initial_genomes: 'elman' is not among the controllers (cpnc, ffnc)"),
            std::string::npos);
  const auto wrong = experiment_from_json({{"initial_genomes", {{"cpnc", "students/ffnc.json"}}}}, d + "/x.json", base);
  EXPECT_NE(evonav::testing::input_error([&] { training_runs(wrong, d + "/out"); })
                .find("is a genome of kind 'ffnc', the run's kind is 'cpnc'"),
            std::string::npos);
  fs::remove_all(d);
}

TEST(Experiment, TheReportsCommandIsTheOneThatRan) {
  const auto d = experiment_dir();
  EXPECT_NE(slurp(d + "/report.md").find("Command: `evonav experiment --preset tiny --quiet --out " + d + "`"),
            std::string::npos);
  // Every argument as given, quoted for a shell where it needs it.
  const auto q = ::testing::TempDir() + "evonav exp'q_" + std::to_string(::getpid());
  fs::remove_all(q);
  const auto r = run_evonav("experiment --preset tiny --seed 4 --no-figures --quiet --out '" +
                            std::regex_replace(q, std::regex("'"), "'\\''") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(q + "/report.md")
                .find("Command: `evonav experiment --preset tiny --seed 4 --no-figures --quiet --out '" +
                      std::regex_replace(q, std::regex("'"), "'\\''") + "'`"),
            std::string::npos)
      << slurp(q + "/report.md").substr(0, 600);
}

TEST(Experiment, TheGeneralisePresetIsThePaperUnderTheRecommendedTrainingRegime) {
  const auto g = study::experiment_preset("generalise"), p = study::experiment_preset("paper");
  EXPECT_EQ(g.run.mazes_per_evaluation, 4);
  EXPECT_EQ(g.run.maze_schedule, evolution::MazeSchedule::rotate);
  EXPECT_EQ(g.run.maze_rotate_every, 10);
  EXPECT_EQ(g.run.aggregate, evolution::Aggregate::mean);
  EXPECT_EQ(g.run.start_poses, evolution::StartPoses::random);
  EXPECT_FALSE(g.run.robot.noisy());
  EXPECT_TRUE(g.run.validation_mazes.empty());
  EXPECT_EQ(g.runs, p.runs);  // the paper's budget otherwise
  EXPECT_EQ(g.run.generations(), p.run.generations());
  EXPECT_EQ(g.run.population, p.run.population);
  // The paper preset keeps the paper's single maze and fixed starts.
  EXPECT_TRUE(p.run.training_mazes.empty());
  EXPECT_EQ(p.run.start_poses, evolution::StartPoses::fixed);
  EXPECT_NE(evonav::testing::input_error([] { study::experiment_preset("robust"); })
                .find("allowed: paper, quick, tiny, generalise"),
            std::string::npos);
}

TEST(Experiment, TheProgressCountsTheRunsInFlightByTheirPartDone) {
  ExperimentProgress last;
  ExperimentHooks hooks;
  hooks.on_progress = [&](const ExperimentProgress& p) { last = p; };
  RunTally tally(hooks, "training", 4);
  const RunRef a{"ffnc-soop", 1, "a", {}}, b{"ffnc-soop", 2, "b", {}}, c{"ffnc-soop", 3, "c", {}};
  tally.started(a, 0.0);   // a new run
  tally.started(b);        // a resumed one: where it began is its first report
  tally.advanced(a, 0.25);
  tally.advanced(b, 0.5);
  tally.report();
  EXPECT_DOUBLE_EQ(last.work_here, 0.25);       // a's quarter; b has made nothing here yet
  EXPECT_DOUBLE_EQ(last.work_left, 4 - 0.75);   // four runs less what a and b hold
  tally.advanced(a, 0.5);
  tally.advanced(b, 0.75);
  tally.report();
  EXPECT_DOUBLE_EQ(last.work_here, 0.75);
  EXPECT_DOUBLE_EQ(last.work_left, 4 - 1.25);
  tally.finished(a, true, false);
  EXPECT_DOUBLE_EQ(last.work_here, 1.0 + 0.25);  // a whole, b's quarter
  EXPECT_DOUBLE_EQ(last.work_left, 3 - 0.75);
  tally.finished(c, true, true);                 // complete before: verified, no work of this process
  EXPECT_DOUBLE_EQ(last.work_here, 1.25);
  EXPECT_DOUBLE_EQ(last.work_left, 2 - 0.75);
  EXPECT_EQ(last.done, 2);
}
