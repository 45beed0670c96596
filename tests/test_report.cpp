// report.md from hand-made results: Table 1 beside the paper, the generalisation counts, the clustering section
// only when there is clustering, and figures that could not be drawn.
#include "study/report.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

using namespace evonav;
using namespace evonav::study;
using namespace evonav::trials;

namespace {

ExperimentResults results() {
  ExperimentResults r;
  CaseTable t;
  t.metric = "s_measure";
  t.values["cpnc"] = {1.0, 2.0, 3.0};
  t.values["ffnc"] = {0.5, 0.5, 1.5};
  t.test = wilcoxon_rank_sum(t.values["cpnc"], t.values["ffnc"]);
  r.table1[evolution::Mode::moop] = t;
  TestedController a;
  a.case_name = "cpnc-moop";
  a.run = 3;
  a.source = "front";
  a.genome_file = "genomes/cpnc-moop/combined-front-000.json";
  a.reached = true;
  a.steps = 140;
  a.path_length = 210.5;
  r.tested = {a};
  r.reached["cpnc-moop"] = {4, 1};
  return r;
}

}  // namespace

TEST(Report, Table1RowsShowMedianAndQuartilesBesideThePaper) {
  const auto md = report_markdown(experiment_preset("tiny"), results(), {});
  // Medians and R type-7 quartiles by hand: CPNC 2 [1.5, 2.5], FFNC 0.5 [0.5, 1].
  EXPECT_NE(
      md.find("| S-measure, MOOP | 2.000 [1.500, 2.500] | 1.55 [0.95, 1.7] | 0.500 [0.500, 1.000] | 1.3 [0.85, 1.4] |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| cpnc-moop | 4 (combined front) | 1 | 140.000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("- cpnc-moop run 3 (front): 140 steps, path 210.5 cm"), std::string::npos) << md;
  EXPECT_NE(md.find("In the testing maze 1 CPNC and 0 FFNC controllers reached the target"), std::string::npos);
}

TEST(Report, ClusteringSectionOnlyWithClustering) {
  auto r = results();
  EXPECT_EQ(report_markdown(experiment_preset("tiny"), r, {}).find("## Clustering"), std::string::npos);
  CaseClustering k;
  k.controllers = 4;
  k.used = 6;
  k.used_5pct = 5;
  k.dead = 1.5;
  k.top_share = 0.25;
  k.quantisation_error = 0.125;
  k.test_used_5pct = 2;
  r.clustering["cpnc-moop"] = k;
  const auto md = report_markdown(experiment_preset("tiny"), r, {});
  EXPECT_NE(md.find("| cpnc-moop | 4 | 6.000 | 5.000 | 1.500 | 0.250 | 0.125 | 2.000 |"), std::string::npos) << md;
}

TEST(Report, FiguresNotDrawnAreNamedWithTheirScript) {
  ReportExtras x;
  x.gnuplot_missing = true;
  x.figures = {{"figures/fig13-moop-s-measure.png", "Figure 13", false}, {"figures/fig09a.png", "Figure 9a", true}};
  const auto md = report_markdown(experiment_preset("tiny"), results(), x);
  EXPECT_NE(md.find("gnuplot was not found"), std::string::npos);
  EXPECT_NE(md.find("**Figure 13**: not drawn (script `figures/fig13-moop-s-measure.gp`)"), std::string::npos) << md;
  EXPECT_NE(md.find("![Figure 9a](figures/fig09a.png)"), std::string::npos);
}

TEST(Report, ReachIsCountedPerKindAndTheComparedPairIsTheConfigs) {
  auto c = experiment_preset("tiny");
  auto r = results();
  const auto md = report_markdown(c, r, {});
  EXPECT_NE(md.find("Median S-measure: CPNC 2.000 vs FFNC 0.500 here"), std::string::npos) << md;
  EXPECT_NE(md.find("In the testing maze 1 CPNC and 0 FFNC controllers reached the target"), std::string::npos);
  // A third kind: its reaches are its own (not counted as FFNC), and the paper makes no claim about it.
  c.controllers = {"cpnc", "ffnc", "ffnc-wide"};
  TestedController wide = r.tested[0];
  wide.case_name = "ffnc-wide-moop";
  r.tested.push_back(wide);
  r.reached["ffnc-wide-moop"] = {4, 1};
  const auto three = report_markdown(c, r, {});
  EXPECT_NE(three.find("In the testing maze 1 CPNC, 0 FFNC and 1 FFNC-WIDE controllers reached"), std::string::npos)
      << three;
  EXPECT_NE(three.find("| ffnc-wide-moop | 4 (combined front) | 1 | 140.000 | - |"), std::string::npos) << three;
  // The compared pair comes from the config's order.
  c.controllers = {"ffnc", "cpnc"};
  EXPECT_NE(report_markdown(c, r, {}).find("Median S-measure: FFNC 0.500 vs CPNC 2.000 here"), std::string::npos);
}

TEST(Report, AnExperimentBeyondThePaperHasItsOwnTitleSetupAndBaselineSentence) {
  auto c = experiment_preset("generalist");
  c.controllers = {"ffnc"};
  c.run.algorithm = "cmaes";
  c.run.mode = evolution::Mode::soop;
  c.run.episode.objectives = {"progress"};
  c.run.budget_episodes = 100000;
  c.run.generations_phase1 = 0;
  c.run.generations_phase2 = 1000;
  c.baselines = {"wall_follow"};
  ExperimentResults r;
  r.generations_run = {223, 240, 231};
  SetTest t;
  t.spec = "/somewhere/sets/study-2.json:test";
  t.folder = "tests/test";
  t.mazes = 100;
  // Pooled: ffnc 60 of 300 trials; its best run 70 of 100; wall_follow 40 of 100.
  const auto row = [](const std::string& kind, const std::string& case_name, int trials, int reached) {
    GroupRow g{"case", case_name, kind, case_name, trials, reached};
    std::tie(g.low, g.high) = wilson_interval(reached, trials);
    return g;
  };
  t.cases = {row("ffnc", "ffnc-soop", 300, 60), row("wall_follow", "wall_follow", 100, 40)};
  const auto run = [](const std::string& name, int reached) {
    RunReachRow x{"ffnc-soop", name, 100, reached};
    std::tie(x.low, x.high) = wilson_interval(reached, 100);
    return x;
  };
  t.runs = {run("run-01 (seed 1)", 70), run("run-02 (seed 2)", 0), run("run-03 (seed 3)", 10)};
  r.set_tests = {t};
  const auto md = report_markdown(c, r, {});
  EXPECT_EQ(md.find("Reproduction of Moshaiov"), std::string::npos) << md.substr(0, 400);
  EXPECT_EQ(md.rfind("# evonav experiment report: ffnc by cmaes on progress, 100000 episodes a run\n", 0), 0u)
      << md.substr(0, 200);
  EXPECT_EQ(md.find("| paper |"), std::string::npos);
  EXPECT_EQ(md.find("(paper)"), std::string::npos);
  EXPECT_EQ(md.find("Where our numbers differ from the paper"), std::string::npos);
  EXPECT_NE(md.find("| generations run | 223 to 240 (at most 0 + 1000, or until the budget is spent) |"),
            std::string::npos)
      << md;
  const auto [bl, bh] = wilson_interval(40, 100);
  const auto [rl, rh] = wilson_interval(70, 100);
  const auto [pl, ph] = wilson_interval(60, 300);
  EXPECT_NE(md.find(fmt::format("On `study-2.json:test` (100 mazes): the baseline wall_follow reached 40.0% [{:.1f}, "
                                "{:.1f}]; ffnc-soop's tested controllers reached 20.0% [{:.1f}, {:.1f}] of their 300 "
                                "trials, its best run (run-01 (seed 1)) 70.0% [{:.1f}, {:.1f}], above wall_follow.",
                                100 * bl, 100 * bh, 100 * pl, 100 * ph, 100 * rl, 100 * rh)),
            std::string::npos)
      << md.substr(0, 1200);
  // The paper preset keeps its title and its comparisons with the paper.
  const auto paper = report_markdown(experiment_preset("tiny"), results(), {});
  EXPECT_NE(paper.find("Reproduction of Moshaiov"), std::string::npos);
  EXPECT_NE(paper.find("Where our numbers differ from the paper"), std::string::npos);
}
