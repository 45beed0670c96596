// The episodes an HTML report replays (viewer.hpp), gathered from what a command ran: the trials of a test, the
// tested controllers and path figures of an experiment, the final controllers of a run.
#pragma once

#include "study/analysis.hpp"
#include "study/experiment.hpp"
#include "study/viewer.hpp"
#include "trials/trials.hpp"

#include <string>
#include <vector>

namespace evonav::study {

// The most trials of a test the page replays, shared out over the genomes (each genome's first trials).
inline constexpr std::size_t kViewerMaxTrials = 600;
// The trajectory entries a test's page carries by default (`test --viewer-steps`): report-data.js stays under 2 MB,
// 59 trials of 500 steps.
inline constexpr std::size_t kTestViewerSteps = 30'000;

// The trials of a test, run again with their trajectories, grouped by case: at most kViewerMaxTrials, and as many
// as `max_steps` trajectory entries hold at the test's step budget (0: kTestViewerSteps), each genome's first ones.
ViewerData trial_viewer(const std::vector<trials::TrialGenome>& genomes, const std::vector<trials::TrialMaze>& mazes,
                        const trials::TrialOptions& options, std::size_t max_steps = 0);

// An experiment's (or a study variant's): its path figures (group "figures"), then every tested controller in the
// testing maze (grouped by case), as the generalisation test ran them.
ViewerData experiment_viewer(const ExperimentConfig& c, const std::string& out, const ExperimentResults& results);

// A run folder's final controllers (its front, or best_f1 and best_f2) in its first training maze, from each one's
// own start, as scored; with a markdown page listing them. Throws io::InputError for a folder that is not a run.
struct RunView {
  std::string markdown;
  ViewerData data;
};
RunView run_viewer(const std::string& run_dir);

}  // namespace evonav::study
