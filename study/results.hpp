// What an experiment's analysis finds (analysis.hpp), also written as CSV under OUT/tables and OUT/series: the
// types that the analysis, the set tests, the report and the study share.
#pragma once

#include "engine/episode.hpp"
#include "evolution/config.hpp"
#include "evolution/genome.hpp"
#include "trials/statistics.hpp"
#include "trials/trials.hpp"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace evonav::study {

struct CaseTable {
  std::string metric;                                 // best_f1, best_f2 or s_measure
  std::map<std::string, std::vector<double>> values;  // controller -> final value per run
  trials::RankSum test;                               // CPNC vs FFNC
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
  std::vector<trials::GroupRow> cases;    // its reach by case (the grouping "case"), baselines included
  std::vector<trials::RunReachRow> runs;  // its reach per case and run
};

struct ExperimentResults {
  std::map<evolution::Mode, CaseTable> table1;
  std::vector<TestedController> tested;
  std::map<std::string, std::pair<int, int>> reached;    // case -> (tested, reached)
  std::map<std::string, CaseClustering> clustering;      // case -> medians (kinds with classes only)
  std::map<std::string, double> adaptation_final_reach;  // "moop-pretrained" -> median reached fraction at the end
  std::map<std::string, double> adaptation_start_reach;  // ... at generation 1
  std::vector<PathFigure> path_figures;
  std::vector<trials::ReachRow>
      maze_reach;                    // reach per case and maze: the testing maze and the suite (tables/suite.csv)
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

}  // namespace evonav::study
