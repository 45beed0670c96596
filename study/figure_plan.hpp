// Every series file and figure an experiment writes, named in one place: the analysis writes the series under
// these names, the charts read them, and the report lists the figures. Charts are plain data here (the tools
// turn them into gnuplot scripts with render/charts), so the study does not depend on the renderer.
#pragma once

#include "evolution/config.hpp"

#include <functional>
#include <string>
#include <vector>

namespace evonav::study {

struct ExperimentConfig;

// File names under OUT/series.
struct SeriesNames {
  // Box plots every 10 generations of a case's `metric` (best_f1, best_f2, s_measure), and their outliers.
  static std::string box(const std::string& case_name, const std::string& metric);
  static std::string box_outliers(const std::string& case_name, const std::string& metric);
  static std::string fronts(const std::string& case_name);  // every run's final front
  static std::string combined_front(const std::string& case_name);
  static std::string class_usage(const std::string& case_name);  // controllers by classes used (5%)
  // Adaptation: `name` is MODE-INIT (moop-pretrained, ...).
  static std::string adapt_best_f1(const std::string& name);
  static std::string adapt_best_f1_outliers(const std::string& name);
  static std::string adapt_reach(evolution::Mode mode);
};

enum class ChartKind { boxes, scatter, lines };

struct ChartSeries {
  std::string csv;  // relative to OUT/figures ("../series/..."), for lines with ":COLUMN"
  std::string label;
  std::string colour;
  std::string outliers;  // boxes only (optional)
};

struct ChartPlan {
  ChartKind kind = ChartKind::boxes;
  std::string title, xlabel, ylabel;
  std::string png;     // under OUT/figures
  bool unit_y = true;  // lines: y in [0, 1.05]
  std::vector<ChartSeries> series;
};

// The statistical charts of an experiment (Figures 6, 7, 12, 13, 17-19 and the class usage), in report order.
// `has_series` tells whether a series file exists (the class-usage chart lists only cases with classes).
std::vector<ChartPlan> chart_plan(const ExperimentConfig& c, const std::function<bool(const std::string&)>& has_series);

// Path figures (under OUT/figures): the paper's number and letter for a controller kind.
std::string path_figure_name(const std::string& figure, const std::string& controller, const std::string& what);

}  // namespace evonav::study
