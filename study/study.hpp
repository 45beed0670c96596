// A study of readings: a plan names variants, each an override of the experiment config (and
// optionally other mazes); every variant runs the experiment's training runs and analyses at the plan's runs per
// case and seed, and study.csv / study.md compare them, with a verdict per finding of the paper.
//
//   DIR/plan.json                     the plan as read (normalised)
//   DIR/runs/HASH/                    every distinct training run, named by the hash of its config (seed included),
//                                     so variants that share a run (e.g. the FFNC runs of a CPNC-only switch) share it
//   DIR/variants/LABEL/               an experiment folder per variant: experiment.json, runs.csv, runs/CASE/run-NN
//                                     (symbolic links into DIR/runs), tables/, series/, genomes/, report.md
//   DIR/study.csv, DIR/study.md       one row per variant
#pragma once

#include "study/analysis.hpp"
#include "study/experiment.hpp"
#include "study/report.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace evonav::study {

struct StudyVariant {
  std::string label;
  nlohmann::json override =
      nlohmann::json::object();  // merged (RFC 7386) over the plan's base, then read as experiment.json
  ExperimentConfig config;       // the variant's experiment
};

// The verdicts' thresholds (PLAN.md gives their definitions).
struct VerdictRules {
  double alpha = 0.05;        // F1 equal: raw p >= alpha; F2: Holm-corrected p < alpha
  double reach_share = 0.10;  // reach: CPNC MOOP + SOOP-F2 share at least this, and above the FFNC share
};

struct StudyPlan {
  std::string name = "study";
  int runs = 10;
  std::uint64_t seed = 1;
  bool adaptation = false;      // the adaptation study per variant (off by default)
  bool figures = false;         // path figures per variant (for a confirmation round)
  std::string log = "summary";  // "summary": no per-evaluation rows in generations.csv; "full": as evolve
  VerdictRules rules;
  std::vector<StudyVariant> variants;
};

// Reads a plan: {"name", "preset", "runs", "seed", "adaptation", "figures", "log", "alpha", "reach_share",
// "base": {override}, "variants": [{"label", "override", "training_maze", "testing_maze", "comment"}], "comment"}.
// `base` is the experiment every override applies to (the tool's preset with the bundled mazes and suite); the
// plan's "preset" replaces its numbers. Throws io::InputError naming the file and field, before anything is written.
StudyPlan load_plan(const nlohmann::json& j, const std::string& file,
                    const std::function<ExperimentConfig(const std::string& preset)>& base);
nlohmann::json to_json(const StudyPlan& p);

// The distinct training runs of a plan, each in DIR/runs/HASH.
std::vector<RunRef> study_runs(const StudyPlan& p, const std::string& dir);

struct StudyEstimate {
  int runs = 0;            // over all variants
  int distinct = 0;        // after sharing
  int done = 0;            // already complete in DIR
  double cpu_seconds = 0;  // of the distinct runs still to do (at a measured cost per control step)
  double bytes = 0;        // disk for those runs
};
StudyEstimate estimate_study(const StudyPlan& p, const std::string& dir);

// Runs (or continues) every distinct run, then links each variant's experiment folder to its runs. False if
// should_stop ended it early (finished runs are kept; the same command continues).
bool run_study(const StudyPlan& p, const std::string& dir, const ExperimentHooks& hooks = {});

struct Verdicts {
  bool f1_equal = false, f2 = false, s = false, reach = false, ffnc = false;
  int passed() const { return f1_equal + f2 + s + reach + ffnc; }
};

struct MetricRow {
  double cpnc_median = 0, cpnc_q1 = 0, cpnc_q3 = 0, ffnc_median = 0, ffnc_q1 = 0, ffnc_q3 = 0;
  double p = 1, rank_biserial = 0, p_holm = 1;
};

struct VariantResult {
  std::string label;
  MetricRow s, f1, f2;                               // MOOP S-measure, SOOP-F1 best F1, SOOP-F2 best F2
  double classes_5pct = 0, dead = 0;                 // CPNC MOOP tested controllers, medians
  std::map<std::string, std::pair<int, int>> reach;  // case -> (tested, reached) in the testing maze
  std::map<std::string, std::pair<int, int>> suite;  // case -> (trials, reached) over the suite's mazes
  Verdicts verdicts;
  // Runs with validation_mazes: per case, each run's last validation (compare.hpp's gap table): the validated
  // members' mean training F2 minus their mean validation F2, and their validation F2 and reach.
  struct Gap {
    std::vector<double> gap_f2, validation_f2, validation_reached;
  };
  std::map<std::string, Gap> gaps;
};

// Called after a variant's analysis, before its report.md is written (e.g. to draw its figures into `extras`).
using VariantHook = std::function<void(const StudyVariant& v, const std::string& vdir, const ExperimentResults& r,
                                       ReportExtras& extras)>;
// Analyses every variant's folder (its report.md included), then the comparison; writes study.csv and study.md.
// `progress` hears each step; should_stop is polled between steps (true throws Interrupted).
std::vector<VariantResult> analyse_study(const StudyPlan& p, const std::string& dir,
                                         const AnalysisProgress& progress = {},
                                         const std::function<bool()>& should_stop = {},
                                         const VariantHook& on_variant = {});
std::string study_csv(const std::vector<VariantResult>& rows);
std::string study_markdown(const StudyPlan& p, const std::vector<VariantResult>& rows);

// The trials and reached trials of a kind's cases ("cpnc" -> cpnc-moop and cpnc-soop-f2) pooled, and a share of
// such a pair (0 for no trials).
std::pair<int, int> pooled_reach(const std::map<std::string, std::pair<int, int>>& m, const std::string& kind);
double reach_share(std::pair<int, int> nr);

}  // namespace evonav::study
