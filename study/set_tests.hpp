// The experiment's tests on whole splits of maze sets (ExperimentConfig::test_sets): the tested controllers and the
// baselines (ExperimentConfig::baselines), frozen as the generalisation test (A7, A26), for test_steps from each
// maze's own start. Each split gets a folder as `evonav test` writes one:
//
//   OUT/tests/SPLIT/trials.csv        one row per trial
//   OUT/tests/SPLIT/summary.csv       reach by case, family and difficulty quartile, with 95% Wilson intervals
//   OUT/tests/SPLIT/summary-runs.csv  reach per case and run (when a case has several runs)
//   OUT/tests/SPLIT/summary.md        the same as tables
#pragma once

#include "study/experiment.hpp"
#include "study/results.hpp"

#include <functional>
#include <string>
#include <vector>

namespace evonav::study {

// The folder name of each test set: its split, or SPLIT-2, ... when two sets share a split name.
std::vector<std::string> set_test_folders(const std::vector<std::string>& specs);
// Runs and writes every test set's trials; `should_stop` is polled between trials (trials::Interrupted).
std::vector<SetTest> run_set_tests(const ExperimentConfig& c, const std::string& out,
                                   const std::vector<Candidate>& candidates, const std::function<bool()>& should_stop);

}  // namespace evonav::study
