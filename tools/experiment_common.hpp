// What `evonav experiment` and `evonav study` share: the preset with the bundled mazes, and the drawing of an
// experiment's path figures and charts.
#pragma once

#include "study/analysis.hpp"
#include "study/report.hpp"

#include <functional>
#include <string>
#include <vector>

namespace evonav::tools {

// The preset's experiment with the bundled training and testing mazes, and the generalisation suite when `suite`.
study::ExperimentConfig bundled_experiment(const std::string& preset, bool suite);
// The generalist preset's first genome of `kind` (ffnc, elman, cpnc): Study III's imitation of wall_follow,
// bundled as mazes/students/study-3-KIND.json; an absolute path.
std::string generalist_student(const std::string& kind);

// warn_if_unreachable for the experiment's training, testing and suite mazes.
void warn_unreachable_mazes(const study::ExperimentConfig& c, const std::string& command);

// `each(i, n)` is called before item i of n (progress, and a chance to stop).
using Each = std::function<void(std::size_t, std::size_t)>;

// The path figures of an experiment's analysis under OUT/figures.
void draw_path_figures(const study::ExperimentConfig& c, const study::ExperimentResults& r, const std::string& out,
                       std::vector<study::ReportFigure>& figures, const Each& each);
// The charts (gnuplot scripts, and PNGs when `gnuplot`) under OUT/figures.
void draw_charts(const study::ExperimentConfig& c, const std::string& out, bool gnuplot,
                 std::vector<study::ReportFigure>& figures, const Each& each);

}  // namespace evonav::tools
