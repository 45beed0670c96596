#include "tools/test_charts.hpp"

#include "io/files.hpp"
#include "render/charts.hpp"

#include <filesystem>

namespace evonav::tools {

namespace fs = std::filesystem;

void draw_bands(const std::string& out, const std::string& name, const std::string& title, const std::string& xlabel,
                const std::vector<std::pair<std::string, std::string>>& per_kind) {
  const auto dir = fs::path(out) / "figures";
  fs::create_directories(dir);
  render::ChartSpec spec;
  spec.kind = render::ChartKind::bands;
  spec.title = title;
  spec.xlabel = xlabel;
  spec.ylabel = "share of trials that reach the target";
  spec.png = name + ".png";
  static const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"};
  int i = 0;
  for (const auto& [kind, csv] : per_kind) {
    const auto file = name + "-" + kind + ".csv";
    io::write_file_atomic((dir / file).string(), csv);
    spec.series.push_back({file, kind, colours[i++ % 5], ""});
  }
  const auto script = (dir / (name + ".gp")).string();
  render::write_chart_script(spec, script);
  if (render::gnuplot_available()) render::run_gnuplot(script);
}

}  // namespace evonav::tools
