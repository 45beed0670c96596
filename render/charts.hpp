// Statistical charts drawn by gnuplot (headless `pngcairo`) from the CSV files an experiment writes. The scripts
// are always written next to the figures, so a user without gnuplot can draw them later (`gnuplot FILE.gp`).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace evonav::render {

struct ChartSeries {
  std::string csv;  // path relative to the script's folder
  std::string label;
  std::string colour;    // "#1f77b4"
  std::string outliers;  // for boxes: CSV of generation,value (optional)
};

enum class ChartKind {
  boxes,    // CSV generation,n,whisker_lo,q1,median,q3,whisker_hi,mean; series side by side per generation
  scatter,  // CSV with columns x,y,group (fronts: f1,f2,run); the first series as points, the others as lines
  lines,    // CSV generation,<columns>: each series plots column `label` index given in csv after ':'
  bands,    // CSV x,share,low,high: each series a line with points and a shaded band from low to high
  heatmap,  // CSV x,y,value on a regular grid of cell centres in [0, 1]^2 (NaN: an empty cell, drawn blank)
};

struct ChartSpec {
  ChartKind kind = ChartKind::boxes;
  std::string title, xlabel, ylabel;
  std::string png;     // output file name, relative to the script's folder
  bool unit_y = true;  // lines: y from 0 to 1.05 (fractions); false lets gnuplot choose
  std::vector<ChartSeries> series;
  // lines: a dashed vertical line at each x (a run's restarts), each labelled at its top.
  std::vector<std::pair<double, std::string>> marks = {};
};

// Writes `script_path` (a gnuplot script); the PNG goes next to it.
void write_chart_script(const ChartSpec& spec, const std::string& script_path);
// Whether gnuplot (with pngcairo) can be run here.
bool gnuplot_available();
// Whether the file at `path` is a whole PNG (its signature first, its IEND chunk last).
bool whole_png(const std::string& path);
// Runs gnuplot on a script in its own folder; returns false (and leaves no PNG) if it failed or wrote a partial PNG.
bool run_gnuplot(const std::string& script_path);

}  // namespace evonav::render
