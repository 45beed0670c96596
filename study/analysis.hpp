// The analyses of a finished experiment (SPEC 7), each writing its tables and series under OUT: Table 1 with the
// Wilcoxon tests, the combined fronts and the controllers that go to the testing maze, the generalisation test,
// the clustering of the tested CPNCs, the path figures to draw, and the adaptation study.
#pragma once

#include "engine/episode.hpp"
#include "study/experiment.hpp"
#include "study/results.hpp"
#include "trials/interrupted.hpp"
#include "trials/trials.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace evonav::study {

// Steps of the analysis, for progress lines ("table 1", "generalisation test", ...).
using AnalysisProgress = std::function<void(const std::string& step)>;

// Table 1 and the box-plot series of every case.
std::map<evolution::Mode, CaseTable> analyse_table1(const ExperimentConfig& c, const std::string& out);
// Combined fronts (moop) and the best of each soop run, saved under OUT/genomes: the controllers to test.
std::vector<Candidate> collect_candidates(const ExperimentConfig& c, const std::string& out);
// The episode a path figure draws, with its trajectory: training figures replay the scored episode, testing ones
// are the generalisation test's episode (A26).
engine::EpisodeResult path_figure_episode(const ExperimentConfig& c, const std::string& out, const PathFigure& pf);

// The generalisation test (SPEC 4, A26) of every candidate, with its clustering figures; writes the tables.
// `maze_reach` (optional) receives the reach per case and maze.
std::vector<TestedController> generalisation_test(const ExperimentConfig& c, const std::string& out,
                                                  const std::vector<Candidate>& candidates,
                                                  std::vector<trials::ReachRow>* maze_reach = nullptr);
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
