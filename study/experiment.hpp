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
#include "evolution/run.hpp"
#include "evolution/training.hpp"
#include "trials/trials.hpp"

#include <nlohmann/json_fwd.hpp>

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace evonav::study {

// The bundled generalisation suite: mazes/suite/NAME.json for each name (mazes/README.md describes them).
inline const std::vector<std::string> kSuiteMazes = {
    "testing-corridor15", "testing-mirrored", "l-corridor", "zigzag", "cross", "doorway-room", "open-wall"};

struct ExperimentConfig {
  std::string preset = "paper";
  int runs = 30;
  std::vector<std::string> controllers = {"cpnc", "ffnc"};
  std::vector<evolution::Mode> modes = {evolution::Mode::soop_f1, evolution::Mode::soop_f2, evolution::Mode::moop};
  std::uint64_t seed = 1;          // base seed; run i of a case gets stream_seed(seed, case, i)
  evolution::EvolutionConfig run;  // template of every training run (maze = training)
  std::string testing_maze_file = "mazes/testing.json";
  mazes::Maze testing_maze;
  // The generalisation suite: more mazes the tested controllers meet, reported beside the testing maze.
  std::vector<std::string> suite_files;  // empty: no suite
  std::vector<mazes::Maze> suite;        // loaded from suite_files (and embedded in experiment.json)
  // The suite as one split of a maze set, "SETFILE:SPLIT" (mazes/maze_set.hpp): suite_files are then its mazes' labels.
  std::string suite_set;
  int test_steps = 500;                                          // A7: budget of the test-maze evaluation
  evolution::TestLearn test_learn = evolution::TestLearn::none;  // A26: learning before the frozen test
  // Whole maze-set splits ("SETFILE:SPLIT") the tested controllers meet after the testing maze and the suite, each
  // with the baselines (kinds with built-in genes) beside them (set_tests.hpp); none by default.
  std::vector<std::string> test_sets;
  std::vector<std::string> baselines;
  // Warm starts by kind: every training run of a kind named here starts its search from that genome file (FILE or
  // FILE#K; a run's initial_genome), read and checked against the kind when the runs are configured. Empty: none.
  std::map<std::string, std::string> initial_genomes;
  int adaptation_runs = 10;  // per (mode, initial population); 0 skips the adaptation study
  std::string adaptation_controller = "cpnc";
  std::vector<evolution::Mode> adaptation_modes = {evolution::Mode::soop_f2, evolution::Mode::moop};
};

// "paper" (the paper's numbers), "quick" (about a minute), "tiny" (seconds; tests), "generalise" (the paper's budget
// under the training regime the generalisation study recommends; its training mazes are the caller's to load),
// "generalist" (Study III's winning arm for cpnc, ffnc and elman; its run is generalist_run over the caller's maze
// set, its test_sets that set's test and ood splits, and its initial_genomes the caller's copies of the study's
// students). Throws InputError otherwise.
ExperimentConfig experiment_preset(const std::string& name);
// The one definition of the generalist preset's training run (docs/generalisation/study-3/PLAN.md's arms share it;
// its winning arm adds the warm start), as a config over the maze set file `set_file` (mazes/sets/study-3.json):
// fresh mazes, search, objective, budget.
nlohmann::json generalist_run(const std::string& set_file);
// The mazes of a set split (evolution/training.hpp), as the test and the experiment's suite_set load them.
using mazes::load_set_split;
using mazes::SetMazes;

nlohmann::json to_json(const ExperimentConfig& c);
// Fields present in `j` override `base`.
ExperimentConfig experiment_from_json(const nlohmann::json& j, const std::string& file, ExperimentConfig base);
// Throws InputError naming `where` and the field: no controllers or modes, a controller or mode listed twice, or an
// adaptation study (adaptation_runs > 0) whose controller or modes are not trained. run_experiment calls it before
// it writes anything.
void validate(const ExperimentConfig& c, const std::string& where);
// Throws InputError when `out` holds an experiment.json of other settings than `c` (or `c` is invalid).
void check_experiment_folder(const ExperimentConfig& c, const std::string& out);
// The options of the experiment's generalisation test: SPEC 4's budget, learning as A26 says.
trials::TrialOptions generalisation_options(const ExperimentConfig& c);

struct RunRef {
  std::string case_name;
  int index = 0;
  std::string dir;
  evolution::EvolutionConfig config;
};

// The training runs of an experiment (the adaptation runs need the training results and come after them).
std::vector<RunRef> training_runs(const ExperimentConfig& c, const std::string& out);

struct ExperimentProgress {
  int done = 0, total = 0;
  int finished_before = 0;  // of `done`: runs that were complete before (verified, not computed), for ETAs
  std::string stage;        // "training" or "adaptation"
  std::vector<std::string> running;
  // Runs' worth of work this process did in the stage (the runs it finished and the part of those in flight it ran)
  // and left to do (the runs not finished, less the part of those in flight already run): an ETA's inputs.
  double work_here = 0.0, work_left = 0.0;
};

struct ExperimentHooks {
  std::function<void(const ExperimentProgress&)> on_progress;  // after every generation of any run
  std::function<bool()> should_stop;
  bool log_evaluations = true;  // RunHooks::log_evaluations of every run
  // The folder whose entries a run folder may be a symbolic link to, the entry named by the run's config hash (a
  // study's variants link their runs into its runs/). Empty: a run folder that is a link is refused.
  std::string linked_runs;
  // Another scheduler for the runs (study/mpi_scheduler.hpp: across the processes of an MPI job); empty: this process's
  // threads. It gets these hooks without itself.
  std::function<bool(const std::vector<RunRef>&, const std::string& stage, const ExperimentHooks&)> run_units;
};

// The progress of one stage's runs, as both schedulers (this process's threads, the cluster's) report it. Not
// thread-safe: the scheduler calls it under its own lock.
class RunTally {
 public:
  RunTally(const ExperimentHooks& hooks, std::string stage, int total)
      : hooks_(hooks), stage_(std::move(stage)), total_(total) {}
  // A run began here; `from`: the fraction of it already done (0 for a new run, unknown (-1) for a resumed one, which
  // its first report then gives).
  void started(const RunRef& r, double from = -1.0);
  // A run reached `fraction` of its work (evolution::run_fraction).
  void advanced(const RunRef& r, double fraction);
  // A run ended, complete or stopped early; `before`: it was complete before (only verified). Reports.
  void finished(const RunRef& r, bool complete, bool before);
  // Calls hooks.on_progress, if any.
  void report() const;

 private:
  const ExperimentHooks& hooks_;
  std::string stage_;
  int total_ = 0, done_ = 0, finished_before_ = 0;
  std::set<std::string> running_;
  std::map<std::string, std::pair<double, double>> fractions_;  // of a running run: (where it began here, now)
  double work_here_ = 0.0;                                      // of the runs finished here
};

// Runs (or continues) these runs in parallel, `stage` naming them in progress reports; false if stopped early.
// A finished run is verified against its manifest (evolution::resume_run); the callers check the folders first
// (check_run_folder). An error in one run stops the others at their next generation, with a checkpoint and not
// complete, and is then rethrown.
bool run_runs(const std::vector<RunRef>& refs, const std::string& stage, const ExperimentHooks& hooks);
// OUT/runs.csv of an experiment: every run with its seed and folder.
std::string runs_index(const ExperimentConfig& c, const std::string& out);
// Throws InputError unless `r.dir` is missing or holds the run `r` asks for (the same config hash, seed included),
// and is a folder of its own or a link into `linked_runs` (ExperimentHooks::linked_runs) to the entry of that hash.
// No folder between `root` (the experiment or study folder) and `r.dir` may be a link.
void check_run_folder(const RunRef& r, const std::string& linked_runs, const std::string& root);
// One run: started, or continued (verified if finished) when `dir` holds it; true when it is complete.
bool run_one(const RunRef& r, const evolution::RunHooks& hooks);

// Runs (or continues) every run of the experiment in `out`; returns false if should_stop ended it early.
bool run_experiment(const ExperimentConfig& c, const std::string& out, const ExperimentHooks& hooks = {});
// The run folder of run i (1-based) of `group` (runs/CASE or adaptation/MODE-INIT) under `out`.
std::string run_dir(const std::string& out, const std::string& group, int i);

// The summary.csv of a run as columns (header name -> values by generation).
std::map<std::string, std::vector<double>> read_summary(const std::string& run_dir);
// The genomes of a run's front.json / population.json.
std::vector<evolution::Genome> read_genomes(const std::string& file);

}  // namespace evonav::study
