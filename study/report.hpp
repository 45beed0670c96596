// report.md of an experiment: the setup, Table 1 beside the paper's values, the Wilcoxon tests, the
// generalisation table, the adaptation summary, every figure, and the wall time.
#pragma once

#include "study/analysis.hpp"

#include <string>
#include <vector>

namespace evonav::study {

struct ReportFigure {
  std::string file;  // relative to report.md
  std::string caption;
  bool drawn = true;  // false: only its script/CSV exists (e.g. gnuplot missing)
};

struct ReportExtras {
  std::vector<ReportFigure> figures;
  bool gnuplot_missing = false;
  double wall_seconds = 0.0;
  int threads = 0;
  std::string command;
};

std::string report_markdown(const ExperimentConfig& c, const ExperimentResults& r, const ReportExtras& extras);

}  // namespace evonav::study
