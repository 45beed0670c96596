// The generalisation test as trials: every genome x maze x start, each genome run under the robot and
// episode readings it was evolved with (its genome file's environment) unless overridden, frozen or after the
// learning A26 asks for. `evonav test` and the experiment's own generalisation test both run through here.
//
//   trials.csv   one row per trial (genome, kind, case, run, seed, maze, start, end, steps, first touch, F1, F2,
//                classes used, path length; the mazes' family and difficulty and the OOD measure when there)
//   summary.csv  the reach share per case and maze with its 95% Wilson interval; summary.md the same as a table
#pragma once

#include "engine/episode.hpp"
#include "engine/robot.hpp"
#include "evolution/config.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome.hpp"
#include "mazes/maze.hpp"
#include "trials/interrupted.hpp"
#include "trials/ood.hpp"

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace evonav::trials {

struct TrialGenome {
  std::string file;  // as named in trials.csv
  evolution::Genome genome;
  // The config of the run the genome belongs to (its file lies in a run folder, or it is a member of a run's
  // population or front), for its training mazes and starts; nullptr for a genome file on its own.
  std::shared_ptr<const evolution::EvolutionConfig> run = nullptr;
  std::string run_file = {};  // that run's config.json
};

struct TrialMaze {
  std::string file;  // as named in trials.csv
  mazes::Maze maze;
  std::vector<int> starts;           // start indices to test from (empty: every start of the maze)
  std::optional<engine::Pose> pose;  // instead of the starts
};

struct Trial {
  std::size_t genome = 0, maze = 0;  // indices into the inputs
  std::string start;                 // "0", "1", ... or "x,y,heading_deg"
  engine::EpisodeResult episode;
  std::optional<OodMeasure> ood;  // with TrialOptions::ood
  bool training_maze = false;     // the maze is one the genome was trained on (training_overlap)
  bool reached() const { return episode.end == engine::EndReason::reached; }
};

struct TrialOptions {
  int steps = 500;  // SPEC 4: the test's step budget
  evolution::TestLearn learn = evolution::TestLearn::none;
  std::optional<engine::RobotSpec> robot;             // overrides every genome's own robot
  std::optional<evolution::Environment> environment;  // overrides every genome's own environment (robot included)
  // Replaces the noise of every tested robot (all four settings; zeros test without noise).
  std::optional<engine::RobotNoise> noise;
  // The seed of the trials' noise streams: trial (genome g, maze m, start s) draws from stream ("trial", g, m) of
  // it, then ("scored" or "learn", s + 1) (index 0 for a pose), so a trial's noise does not depend on the threads.
  std::uint64_t seed = 1;
  // The training maze of TestLearn::training; when absent, each genome's environment names its file.
  std::optional<mazes::Maze> training_maze;
  bool record = false;                // keep trajectories (for figures)
  bool ood = false;                   // measure each trial's inputs against its genome's training ones (ood.hpp)
  std::function<bool()> should_stop;  // polled between trials; true throws Interrupted
  std::function<void(int done, int total)> on_progress;
  // Only the trials first .. first + count - 1 of the full list (a block of a job spread over processes).
  std::size_t first = 0, count = static_cast<std::size_t>(-1);
  // Another scheduler for the trials (study/mpi_scheduler.hpp), given every input, these options without itself, and
  // the number of trials; empty: this process's threads.
  std::function<std::vector<Trial>(const std::vector<TrialGenome>&, const std::vector<TrialMaze>&, const TrialOptions&,
                                   std::size_t total)>
      run_units;
};

// The environment `g` is tested in: `options.environment`, else its own, else the defaults; `options.robot`
// replaces the robot of either, and `options.noise` its noise.
evolution::Environment trial_environment(const evolution::Genome& g, const TrialOptions& options);

// Every genome x maze x start, in parallel; results in that order (independent of the thread count). Bad start
// indices throw io::InputError before any trial runs.
std::vector<Trial> run_trials(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes,
                              const TrialOptions& options);

// The training mazes that TestLearn::training and the OOD measure need, per genome, each file read once: none with
// TrialOptions::training_maze; for the OOD measure of a genome of a run folder, none (its run's mazes serve). A
// genome's maze is found as its environment names it, else beside the genome file or in a folder above it. Throws
// io::InputError naming the genome and the maze, so that a test can check its inputs before it writes anything.
struct TrainingMazes {
  std::vector<std::string> refs;  // per genome: its training maze's reference (empty when not needed)
  std::map<std::string, mazes::Maze> mazes;
  const mazes::Maze& of(std::size_t genome, const TrialOptions& options) const;
};
TrainingMazes load_training_mazes(const std::vector<TrialGenome>& genomes, const TrialOptions& options);

// Refuses (io::InputError naming both) two mazes with the same walls (mazes::geometry_hash), so that no maze is
// counted twice in a share.
void check_distinct(const std::vector<TrialMaze>& mazes);
// Throws InputError when a genome file (or a member of one) or a baseline is given twice.
void check_distinct(const std::vector<TrialGenome>& genomes);
// [genome][maze]: whether the tested maze is one the genome was trained on (by geometry hash): its run's training
// list when it belongs to a run folder, else the training maze its environment names (when that can be read).
std::vector<std::vector<bool>> training_overlap(const std::vector<TrialGenome>& genomes,
                                                const std::vector<TrialMaze>& mazes);

// One line per tested maze that a tested genome was trained on, naming the maze and the genomes.
std::vector<std::string> training_warnings(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes,
                                           const std::vector<std::vector<bool>>& trained);
// A summary's paragraph on the trials marked Trial::training_maze, or "" when there are none.
std::string training_note(const std::vector<TrialMaze>& mazes, const std::vector<Trial>& trials);

// How many trials run_trials makes of these inputs (every genome x maze x start).
std::size_t trial_count(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes);

// The genomes PATH names: a genome file; a population.json or front.json (every member, under the environment of
// the config.json beside it, named FILE#K); a run folder (its final front for a MOOP run, best_f1.json and
// best_f2.json for a SOOP run); an experiment folder (the controllers of its tables/generalisation.csv); or a
// folder of genome files and run folders (searched recursively, sorted). Throws io::InputError naming the path.
std::vector<TrialGenome> collect_trial_genomes(const std::string& path);
// The baselines `names` (kinds with built-in genes, controllers::ControllerKind::default_genes) as trial genomes at
// those genes, named "baseline:NAME"; io::InputError naming the baselines there are for any other name.
std::vector<TrialGenome> baseline_trial_genomes(const std::vector<std::string>& names);

// 95% Wilson score interval of k successes in n trials (0, 0 for n = 0).
std::pair<double, double> wilson_interval(int k, int n, double z = 1.959963984540054);

std::string trials_csv(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes,
                       const std::vector<Trial>& trials);

// Reach per (case, maze): a genome's case is its origin's case name, or its kind when it has none.
struct ReachRow {
  std::string case_name, maze;
  int trials = 0, reached = 0;
  double low = 0, high = 0;  // Wilson interval of reached / trials
};
std::vector<ReachRow> reach_summary(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes,
                                    const std::vector<Trial>& trials);
std::string reach_csv(const std::vector<ReachRow>& rows);
std::string reach_markdown(const std::vector<ReachRow>& rows);

// Reach per (case, run) over every maze: a genome's run is its origin's run name with its seed ("run (seed 4)"),
// or "genome FILE" when it has no origin, so that two runs of one case with different seeds stay apart.
struct RunReachRow {
  std::string case_name, run;
  int trials = 0, reached = 0;
  double low = 0, high = 0;
};
std::vector<RunReachRow> reach_by_run(const std::vector<TrialGenome>& genomes, const std::vector<Trial>& trials);
// Whether some case holds genomes of more than one run (then a summary by run says more than one by case).
bool cases_span_runs(const std::vector<RunReachRow>& rows);
std::string run_reach_csv(const std::vector<RunReachRow>& rows);
std::string run_reach_markdown(const std::vector<RunReachRow>& rows);

// Reach over a distribution of mazes, when the mazes carry their measures (mazes::Maze::measures): rows grouped
//   by "case"                  every maze together,
//   by "family"                the maze's generator family ("file" for a maze without one),
//   by "shortest_path_quartile" and "clearance_quartile": the quartiles, over the tested mazes, of the shortest path
//                              and of the narrowest gap (Q1 the shortest or narrowest),
//   by "ood_quartile"          the quartiles, over the trials, of their OOD median (when measured),
// each for every case (its kind beside it), with the 95% Wilson interval.
struct GroupRow {
  std::string grouping, group, kind, case_name;
  int trials = 0, reached = 0;
  double low = 0, high = 0;
};
std::vector<GroupRow> grouped_reach(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes,
                                    const std::vector<Trial>& trials);
std::string grouped_csv(const std::vector<GroupRow>& rows);
// Each grouping's table under a heading of `level` ("##", or "###" under a section of its own).
std::string grouped_markdown(const std::vector<GroupRow>& rows, const std::string& level = "##");
// Reach against a value of each trial per controller kind (the shortest path of its maze, its OOD median, ...): the
// trials of a kind in `bins` bins of equal count by that value, one CSV per kind with columns COLUMN (the bin's
// median value), share, wilson_low, wilson_high. Returns (kind, CSV) pairs.
std::vector<std::pair<std::string, std::string>> reach_by_value(const std::vector<TrialGenome>& genomes,
                                                                const std::vector<Trial>& trials,
                                                                const std::vector<double>& values,
                                                                const std::string& column, int bins = 8);

// Trials and reached trials per controller kind.
std::map<std::string, std::pair<int, int>> reach_by_kind(const std::vector<TrialGenome>& genomes,
                                                         const std::vector<Trial>& trials);

}  // namespace evonav::trials
