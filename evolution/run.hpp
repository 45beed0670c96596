// A run folder (DESIGN "Output layout of a run"): an evolution that writes its records as it goes, checkpoints
// every few seconds and can be resumed to end with files byte-identical to an uninterrupted run.
//
//   RUN/config.json       every parameter and switch, the seed, the maze, the program version
//   RUN/generations.csv   generation,individual,group,f1,f2,rank,survived   one row per evaluation
//                         (individual = its id; group = the start point it was evaluated from; rank = NSGA-II rank
//                         among members + offspring of its group; survived = 1 if it entered the population)
//   RUN/summary.csv       generation,phase,best_f1,best_f2,s_measure,front_size,mean_f1,mean_f2,reached_fraction,
//                         evaluations,classes_used,classes_used_5pct,dead_prototypes,top_class_share,
//                         quantisation_error (medians over the population of each member's scored episode;
//                         empty for kinds without classes; absent in folders of versions before them)
//   RUN/population.json   final population (genome files with objectives and origin)
//   RUN/front.json        final (F1, F2) first front; RUN/best_f1.json, RUN/best_f2.json the best members
//   RUN/checkpoint.json   state after a finished generation, and the CSV lengths and SHA-256 that go with it
//   RUN/manifest.json     size and SHA-256 of every file above but the checkpoint, written when the run finishes
//   RUN/.lock             while a process runs it (io::FolderLock): a second one is refused
// CSV rows are kept in memory and appended at each checkpoint (and every 1 MiB); the checkpoint (written atomically
// after them, every few seconds, see RunHooks::checkpoint_seconds) records how long the CSVs were, and a resume cuts
// them back to that length and replays the generations after it deterministically, so nothing half-written survives
// an interruption.
// Nothing in a folder is trusted unchecked: a resume checks the checkpoint's fields (generation in
// range, population size, gene counts) and that the CSV rows it covers still hash as it recorded; a finished run is
// checked against its manifest. A mismatch throws io::InputError naming the file, with "remove the run folder to
// recompute it".
#pragma once

#include "evolution/config.hpp"
#include "evolution/procedure.hpp"

#include <functional>
#include <string>

namespace evonav::evolution {

struct RunHooks {
  // Called after every finished generation.
  std::function<void(const Evolution&, const Summary&)> on_generation;
  // Polled after every generation (after on_generation); true stops the run there, with a checkpoint of that
  // generation.
  std::function<bool()> should_stop;
  // A checkpoint is written after the first generation that ends at least this long after the previous one (and
  // always at a stop and at the end). A kill loses at most these seconds of work: the resume cuts the CSVs back to
  // the checkpoint and replays the generations after it, which gives the same bytes. 0 checkpoints every generation.
  double checkpoint_seconds = 5.0;
  // false (a study's `log: summary`): generations.csv keeps its header only, without a row per evaluation.
  bool log_evaluations = true;
  // Told "took over RUN/.lock left by pid N, which has ended" when a killed process had held the run folder.
  std::function<void(const std::string&)> on_note;
};

// Starts a new run in `dir` (created if missing; refused if it already holds a run or is a file).
// Returns true when the run completed, false when should_stop ended it early.
bool start_run(const std::string& dir, const EvolutionConfig& config, const RunHooks& hooks = {});
// Continues the run in `dir` from its checkpoint (a completed run is verified against its manifest and returns
// true). Both take the folder's lock; a folder held by another process throws io::InputError naming its pid.
bool resume_run(const std::string& dir, const RunHooks& hooks = {});
// Whether `dir` holds a run, and whether it is complete.
// How much of its run a generation's summary marks, in [0, 1]: its generations of the config's, or of its budget of
// evaluations or episodes when that is nearer its end (a run stops at whichever comes first). ETAs are made of it.
double run_fraction(const EvolutionConfig& c, const Summary& s);

bool has_run(const std::string& dir);
bool run_complete(const std::string& dir);
// The config stored in a run folder.
EvolutionConfig load_run_config(const std::string& dir);

}  // namespace evonav::evolution
