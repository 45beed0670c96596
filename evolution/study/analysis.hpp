// The analyses of a finished experiment (SPEC 7), each writing its tables and series under OUT: Table 1 with the
// Wilcoxon tests, the combined fronts and the controllers that go to the testing maze, the generalisation test,
// the clustering of the tested CPNCs, the path figures to draw, and the adaptation study.
#pragma once

#include "engine/episode.hpp"
#include "evolution/genome.hpp"
#include "evolution/study/experiment.hpp"
#include "evolution/study/interrupted.hpp"
#include "evolution/study/statistics.hpp"
#include "evolution/study/trials.hpp"

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace evonav::study {

// Everything the report needs, also written as CSV under OUT/tables and OUT/series.
struct CaseTable {
  std::string metric;                                 // best_f1, best_f2 or s_measure
  std::map<std::string, std::vector<double>> values;  // controller -> final value per run
  RankSum test;                                       // CPNC vs FFNC
};

struct TestedController {
  std::string case_name;
  int run = 0;
  std::string source;       // "front" (combined front member) or "best" (best of a soop run)
  std::string genome_file;  // under OUT/genomes
  double f1 = 0, f2 = 0;    // training objectives
  bool reached = false;
  int steps = 0;  // steps to the target, or steps made
  double path_length = 0;
  std::string end;
  engine::ClusterStats training_clusters;  // in its scored training episode (replayed)
  engine::ClusterStats test_clusters;      // in the test episode
};

// Medians of the clustering figures of a case's tested controllers (in their scored training episodes).
struct CaseClustering {
  int controllers = 0;
  double used = 0, used_5pct = 0, dead = 0, top_share = 0, quantisation_error = 0;
  double test_used_5pct = 0;
  std::vector<int> used_5pct_histogram;  // controllers by classes used (>= 5% of the steps): index 0..neurons
};

struct PathFigure {
  std::string file;  // under OUT/figures
  std::string title;
  std::string genome_file;
  bool testing = false;  // testing maze (frozen, test_steps, stop at the target)
  int start = 0;
};

// One split of ExperimentConfig::test_sets, tested (set_tests.hpp).
struct SetTest {
  std::string spec;      // SETFILE:SPLIT
  std::string folder;    // tests/SPLIT, relative to OUT
  std::string markdown;  // the tables of its summary.md, one heading level down, for the report
  int mazes = 0;
  std::vector<GroupRow> cases;    // its reach by case (the grouping "case"), baselines included
  std::vector<RunReachRow> runs;  // its reach per case and run
};

struct ExperimentResults {
  std::map<evolution::Mode, CaseTable> table1;
  std::vector<TestedController> tested;
  std::map<std::string, std::pair<int, int>> reached;    // case -> (tested, reached)
  std::map<std::string, CaseClustering> clustering;      // case -> medians (kinds with classes only)
  std::map<std::string, double> adaptation_final_reach;  // "moop-pretrained" -> median reached fraction at the end
  std::map<std::string, double> adaptation_start_reach;  // ... at generation 1
  std::vector<PathFigure> path_figures;
  std::vector<ReachRow> maze_reach;  // reach per case and maze: the testing maze and the suite (tables/suite.csv)
  std::vector<SetTest> set_tests;    // ExperimentConfig::test_sets, in order (set_tests.hpp)
  std::vector<int> generations_run;  // of each training run, as its summary.csv has them (a budget may end it early)
};

// A controller that goes to the testing maze, with where it came from.
struct Candidate {
  evolution::Genome genome;
  std::string case_name;
  int run = 0;
  std::string source;       // "front" or "best"
  std::string genome_file;  // saved under OUT/genomes
};

// Steps of the analysis, for progress lines ("table 1", "generalisation test", ...).
using AnalysisProgress = std::function<void(const std::string& step)>;

// Table 1 and the box-plot series of every case.
std::map<evolution::Mode, CaseTable> analyse_table1(const ExperimentConfig& c, const std::string& out);
// Combined fronts (moop) and the best of each soop run, saved under OUT/genomes: the controllers to test.
std::vector<Candidate> collect_candidates(const ExperimentConfig& c, const std::string& out);
// The options of the experiment's generalisation test: SPEC 4's budget, learning as A26 says.
TrialOptions generalisation_options(const ExperimentConfig& c);
// The episode a path figure draws, with its trajectory: training figures replay the scored episode, testing ones
// are the generalisation test's episode (A26).
engine::EpisodeResult path_figure_episode(const ExperimentConfig& c, const std::string& out, const PathFigure& pf);

// The generalisation test (SPEC 4, A26) of every candidate, with its clustering figures; writes the tables.
// `maze_reach` (optional) receives the reach per case and maze.
std::vector<TestedController> generalisation_test(const ExperimentConfig& c, const std::string& out,
                                                  const std::vector<Candidate>& candidates,
                                                  std::vector<ReachRow>* maze_reach = nullptr);
// Medians of the clustering of the tested controllers per case; writes the tables and the class-usage series.
std::map<std::string, CaseClustering> analyse_clustering(const std::vector<TestedController>& tested,
                                                         const std::string& out);
// The path figures of Figures 9, 10, 14, 15 and the fastest controller of each case that reached the target.
std::vector<PathFigure> plan_path_figures(const ExperimentConfig& c, const std::string& out,
                                          const std::vector<Candidate>& candidates,
                                          const std::vector<TestedController>& tested);
// The adaptation study's series; fills the reach medians of `res`.
void analyse_adaptation(const ExperimentConfig& c, const std::string& out, ExperimentResults& res);

// All of the above, in order; `progress` (optional) hears each step's name before it starts, and `should_stop`
// (optional) is polled between steps: true throws Interrupted.
ExperimentResults analyse_experiment(const ExperimentConfig& c, const std::string& out,
                                     const AnalysisProgress& progress = {},
                                     const std::function<bool()>& should_stop = {});

}  // namespace evonav::study
