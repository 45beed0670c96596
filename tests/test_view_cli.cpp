// `evonav view` and the report.html that `test` and `experiment` write beside their markdown, end to end.
#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "study/viewer.hpp"

#include "test_util.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>

using evonav::testing::run_evonav;
using evonav::testing::source;
namespace fs = std::filesystem;

namespace {

std::string fresh(const std::string& name) {
  const auto d = ::testing::TempDir() + "evonav_view_" + name;
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST(ViewCli, TestWritesAPageWithEveryTrialAndViewRewritesIt) {
  const auto out = fresh("test");
  const auto genomes = fresh("genomes");
  fs::create_directories(genomes);
  for (const auto* kind : {"cpnc", "ffnc"}) {
    ASSERT_EQ(
        run_evonav(fmt::format("genome random --kind {} --seed 5 --out {}/{}.json", kind, genomes, kind)).exit_code, 0);
  }
  const auto r = run_evonav("test --genomes " + genomes + " --maze " + source("mazes/testing.json") + " --maze " +
                            source("mazes/training.json") + " --steps 60 --quiet --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 2 genomes x (1 start of the testing maze + 4 of the training maze): every trial is in the page.
  EXPECT_EQ(evonav::study::report_data_counts(out), std::make_pair(std::size_t{10}, std::size_t{0}));
  const auto html = evonav::io::read_text_file(out + "/report.html");
  EXPECT_NE(html.find("<table>"), std::string::npos);
  EXPECT_NE(html.find("10 episodes"), std::string::npos);
  fs::remove(out + "/report.html");
  const auto v = run_evonav("view " + out);
  ASSERT_EQ(v.exit_code, 0) << v.err;
  EXPECT_EQ(v.out, "file://" + fs::absolute(out + "/report.html").lexically_normal().string() + "\n");
  EXPECT_EQ(evonav::io::read_text_file(out + "/report.html"), html);
}

TEST(ViewCli, RunFolderGetsAPageOfItsFront) {
  const auto run = fresh("run");
  ASSERT_EQ(
      run_evonav("evolve --controller ffnc --mode moop --seed 3 --generations 2+2 --quiet --out " + run).exit_code, 0);
  const auto v = run_evonav("view " + run);
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const auto front = evonav::io::read_json_file(run + "/front.json").at("individuals").size();
  const auto counts = evonav::study::report_data_counts(run);
  ASSERT_TRUE(counts.has_value());
  EXPECT_EQ(counts->first, front);
  EXPECT_NE(evonav::io::read_text_file(run + "/report.html").find("<th>controller</th>"), std::string::npos);
  // The run still verifies as finished: a resume finds nothing to do.
  EXPECT_EQ(run_evonav("evolve --resume " + run + " --quiet").exit_code, 0);
}

TEST(ViewCli, ExperimentPageReplaysItsTestedControllers) {
  const auto out = fresh("experiment");
  ASSERT_EQ(run_evonav("experiment --preset tiny --quiet --no-figures --out " + out).exit_code, 0);
  const auto tested = evonav::io::read_csv(out + "/tables/generalisation.csv").rows();
  const auto counts = evonav::study::report_data_counts(out);
  ASSERT_TRUE(counts.has_value());
  EXPECT_GE(counts->first, tested);  // the tested controllers, and the path figures' episodes
  EXPECT_EQ(counts->second, 0u);
}

TEST(ViewCli, BadFoldersExit2) {
  const auto r = run_evonav("view /nonexistent/folder");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/folder: not a folder"), std::string::npos) << r.err;
  const auto empty = fresh("empty");
  fs::create_directories(empty);
  const auto e = run_evonav("view " + empty);
  EXPECT_EQ(e.exit_code, 2);
  EXPECT_NE(e.err.find("neither a run folder"), std::string::npos) << e.err;
  EXPECT_FALSE(fs::exists(empty + "/report.html"));
}

TEST(ViewCli, ARunOnASetFromRandomStartsIsReplayedInTheEpisodesItWasScoredOn) {
  const auto d = fresh("set-run");
  fs::create_directories(d);
  evonav::io::write_file_atomic(d + "/myset.json", R"({"name": "myset", "parts": [{"family": "grid",
    "params": {"cell": 12}, "splits": {"train": [0, 3], "validation": [100, 101]}}]})");
  const auto run = d + "/run";
  const auto r = run_evonav("evolve --controller ffnc --mode moop --generations 2+2 --population 8 --maze-set " + d +
                            "/myset.json:train --set start_poses=random --set mazes_per_evaluation=2 --set "
                            "maze_schedule=per_generation --set 'validation_mazes=\"" +
                            d + "/myset.json:validation\"' --set champion=validation --quiet --out " + run);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto v = run_evonav("view " + run);
  ASSERT_EQ(v.exit_code, 0) << v.err;
  const auto front = evonav::io::read_json_file(run + "/front.json").at("individuals");
  const auto counts = evonav::study::report_data_counts(run);
  ASSERT_TRUE(counts.has_value());
  EXPECT_EQ(counts->first, 2 * front.size());  // two mazes per evaluation, from the member's own slot
  const auto data = evonav::io::read_text_file(run + "/report-data.js");
  EXPECT_NE(data.find("from start slot"), std::string::npos);
  EXPECT_NE(data.find("drawn pose"), std::string::npos);
  // The replayed objectives are the recorded training ones, and the validation ones stand beside them.
  const auto html = evonav::io::read_text_file(run + "/report.html");
  for (const auto& g : front) {
    const auto f2 = fmt::format("{:.3f}", g.at("objectives").at("f2").get<double>());
    EXPECT_NE(html.find("<td>" + f2 + "</td><td>" +
                        fmt::format("{:.3f}", g.at("validation_objectives").at("f2").get<double>())),
              std::string::npos)
        << f2;
    const auto f1 = fmt::format("{:.3f}", g.at("objectives").at("f1").get<double>());
    EXPECT_NE(html.find("<td>" + f1 + "</td><td>" + f2 + "</td></tr>"), std::string::npos) << f1 << " " << f2;
  }
  const auto best = evonav::io::read_json_file(run + "/best_f2.json");
  const auto validation = evonav::io::read_csv(run + "/validation.csv");
  double top = -1.0;
  for (std::size_t i = 0; i < validation.rows(); ++i)
    top = std::max(top, std::stod(validation.cell(i, validation.column("f2"))));
  EXPECT_DOUBLE_EQ(best.at("validation_objectives").at("f2").get<double>(), top);
}
