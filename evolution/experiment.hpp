// The whole study of the paper (SPEC 7): six training cases x R runs, Table 1 with Wilcoxon tests, the combined
// fronts, the generalisation test in the testing maze, and the adaptation study. Runs are independent run folders
// (evolution/run.hpp) executed in parallel; a finished run is never redone and an interrupted one is resumed, so
// re-running an experiment on its folder continues it.
//
//   OUT/experiment.json                 the experiment config
//   OUT/runs/CASE/run-NN/               training runs (CASE = cpnc-soop-f1, ...)
//   OUT/adaptation/MODE-INIT/run-NN/    adaptation runs in the testing maze (INIT = pretrained | random)
//   OUT/tables/*.csv, OUT/series/*.csv  every table and plotted series
//   OUT/genomes/                        every controller the report names
#pragma once

#include "evolution/config.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome.hpp"
#include "evolution/statistics.hpp"

#include <nlohmann/json_fwd.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace evonav::evolution {

struct ExperimentConfig {
  std::string preset = "paper";
  int runs = 30;
  std::vector<std::string> controllers = {"cpnc", "ffnc"};
  std::vector<Mode> modes = {Mode::soop_f1, Mode::soop_f2, Mode::moop};
  std::uint64_t seed = 1;             // base seed; run i of a case gets stream_seed(seed, case, i)
  EvolutionConfig run;                // template of every training run (maze = training)
  std::string testing_maze_file = "mazes/testing.json";
  mazes::Maze testing_maze;
  int test_steps = 500;               // A7: budget of the test-maze evaluation
  TestLearn test_learn = TestLearn::none;  // A26: learning before the frozen test
  int adaptation_runs = 10;           // per (mode, initial population); 0 skips the adaptation study
  std::string adaptation_controller = "cpnc";
  std::vector<Mode> adaptation_modes = {Mode::soop_f2, Mode::moop};
};

// "paper" (the paper's numbers), "quick" (about a minute), "tiny" (seconds; tests). Throws InputError otherwise.
ExperimentConfig experiment_preset(const std::string& name);
nlohmann::json to_json(const ExperimentConfig& c);
// Fields present in `j` override `base`.
ExperimentConfig experiment_from_json(const nlohmann::json& j, const std::string& file, ExperimentConfig base);

struct RunRef {
  std::string case_name;
  int index = 0;
  std::string dir;
  EvolutionConfig config;
};

// The training runs, then the adaptation runs (which need the training results), of an experiment.
std::vector<RunRef> training_runs(const ExperimentConfig& c, const std::string& out);

struct ExperimentProgress {
  int done = 0, total = 0;
  std::string stage;  // "training" or "adaptation"
  std::vector<std::string> running;
};

struct ExperimentHooks {
  std::function<void(const ExperimentProgress&)> on_progress;  // after every generation of any run
  std::function<bool()> should_stop;
};

// Everything the report needs, also written as CSV under OUT/tables and OUT/series.
struct CaseTable {
  std::string metric;                       // best_f1, best_f2 or s_measure
  std::map<std::string, std::vector<double>> values;  // controller -> final value per run
  RankSum test;                             // CPNC vs FFNC
};

struct TestedController {
  std::string case_name;
  int run = 0;
  std::string source;                       // "front" (combined front member) or "best" (best of a soop run)
  std::string genome_file;                  // under OUT/genomes
  double f1 = 0, f2 = 0;                    // training objectives
  bool reached = false;
  int steps = 0;                            // steps to the target, or steps made
  double path_length = 0;
  std::string end;
  engine::ClusterStats training_clusters;   // in its scored training episode (replayed)
  engine::ClusterStats test_clusters;       // in the test episode
};

// Medians of the clustering figures of a case's tested controllers (in their scored training episodes).
struct CaseClustering {
  int controllers = 0;
  double used = 0, used_5pct = 0, dead = 0, top_share = 0, quantisation_error = 0;
  double test_used_5pct = 0;
  std::vector<int> used_5pct_histogram;     // controllers by classes used (>= 5% of the steps): index 0..neurons
};

struct PathFigure {
  std::string file;                         // under OUT/figures
  std::string title;
  std::string genome_file;
  bool testing = false;                     // testing maze (frozen, test_steps, stop at the target)
  int start = 0;
};

struct ExperimentResults {
  std::map<Mode, CaseTable> table1;
  std::vector<TestedController> tested;
  std::map<std::string, std::pair<int, int>> reached;  // case -> (tested, reached)
  std::map<std::string, CaseClustering> clustering;    // case -> medians (kinds with classes only)
  std::map<std::string, double> adaptation_final_reach;  // "moop-pretrained" -> median reached fraction at the end
  std::map<std::string, double> adaptation_start_reach;  // ... at generation 1
  std::vector<PathFigure> path_figures;
};

// Runs (or continues) every run of the experiment in `out`; returns false if should_stop ended it early.
bool run_experiment(const ExperimentConfig& c, const std::string& out, const ExperimentHooks& hooks = {});
// The analyses of a finished experiment: tables, series, genomes, the generalisation test.
ExperimentResults analyse_experiment(const ExperimentConfig& c, const std::string& out);

// The summary.csv of a run as columns (header name -> values by generation).
std::map<std::string, std::vector<double>> read_summary(const std::string& run_dir);
// The genomes of a run's front.json / population.json.
std::vector<Genome> read_genomes(const std::string& file);

}  // namespace evonav::evolution
