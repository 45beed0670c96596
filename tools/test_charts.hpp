// The test's charts of reach (against the shortest path, the OOD measure or the noise), drawn with gnuplot.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace evonav::tools {

// A figure of bands per kind: OUT/figures/NAME-KIND.csv (x,share,wilson_low,wilson_high), its gnuplot script and
// PNG (when gnuplot is there).
void draw_bands(const std::string& out, const std::string& name, const std::string& title, const std::string& xlabel,
                const std::vector<std::pair<std::string, std::string>>& per_kind);

}  // namespace evonav::tools
