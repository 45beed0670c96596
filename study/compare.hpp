// `evonav compare A B`: two experiment folders (an `experiment` output or a study's variant) or two `test` folders,
// side by side.
//
// Experiment folders: Table 1 (per mode, metric and controller, the final value of every run: median [q1, q3]) of
// each, with the two-sided Wilcoxon rank-sum test of A's runs against B's; then the reach shares of each folder's
// tested controllers per case and maze (tables/suite.csv: the testing maze and the suite), with Wilson intervals.
//
// Test folders: per case, each controller's reach share (the share of its trials in trials.csv that ended
// `reached`), median [q1, q3] in A and in B, and the Wilcoxon test of A's controllers against B's; with the pooled
// trials, reached and Wilson interval beside. Cases are matched by name; two folders of one case each (cpnc-moop
// against ffnc-moop) are compared as one group.
#pragma once

#include <string>
#include <vector>

namespace evonav::study {

struct Side {
  int n = 0;
  double median = 0, q1 = 0, q3 = 0;
};

struct CompareRow {
  std::string group;     // "moop" / "cpnc-moop" ...
  std::string quantity;  // "s_measure (cpnc)", "reach_share", ...
  Side a, b;
  double w = 0, p = 1;  // Wilcoxon rank-sum of A against B
  bool exact = false;
};

struct ReachPair {
  std::string group, maze;  // maze: a file, or "all" for a test folder's pooled trials
  long long trials_a = 0, reached_a = 0, trials_b = 0, reached_b = 0;
};

struct Comparison {
  std::string a, b;
  std::string kind;  // "experiment" or "test"
  std::vector<CompareRow> rows;
  std::vector<ReachPair> reach;
};

// Throws io::InputError naming a folder that is neither kind, or two of different kinds.
Comparison compare_folders(const std::string& a, const std::string& b);
std::string comparison_markdown(const Comparison& c);
// group,quantity,n_a,median_a,q1_a,q3_a,n_b,median_b,q1_b,q3_b,w,p,exact
std::string comparison_csv(const Comparison& c);

// Per controller of a test folder's trials.csv: its case and reach share, in the file's order of first rows.
struct ControllerReach {
  std::string genome, case_name;
  long long trials = 0, reached = 0;
  double share() const { return trials > 0 ? static_cast<double>(reached) / static_cast<double>(trials) : 0.0; }
};
std::vector<ControllerReach> controller_reach(const std::string& trials_csv);

// A run's generalisation gap per validation (RUN/validation.csv): generation, then the means over the validated
// members of train_f1, f1 (validation), train_f2, f2 (validation), gap_f1 and gap_f2 (train minus validation) and the
// validation reach, as CSV. Throws io::InputError when the run has no validation.csv.
std::string generalisation_gap_csv(const std::string& run_dir);

}  // namespace evonav::study
