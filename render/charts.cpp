#include "render/charts.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/process.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <vector>

namespace evonav::render {

namespace fs = std::filesystem;

namespace {

// viridis (dark low, yellow high) over a grey ground: a cell without a value (NaN) is not drawn, so it shows grey,
// never the colour of a value.
std::string heatmap_settings() {
  return "set size ratio -1\nset xrange [0:1]\nset yrange [0:1]\n"
         "set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 '#5ec962', 1 '#fde725')\n"
         "set object 1 rectangle from graph 0,0 to graph 1,1 behind fillcolor rgb '#bdbdbd' fillstyle solid noborder\n"
         "set cblabel 'fitness (grey: empty)'\nunset grid\n";
}

// Within gnuplot's single quotes, a quote is written twice.
std::string quoted(std::string t) {
  for (std::size_t i = t.find('\''); i != std::string::npos; i = t.find('\'', i + 2)) t.insert(i, 1, '\'');
  return t;
}

// A dashed vertical line and its label for each of spec.marks.
std::string marks(const ChartSpec& spec) {
  std::string s;
  for (const auto& [x, label] : spec.marks) {
    s += fmt::format("set arrow from {0}, graph 0 to {0}, graph 1 nohead dt 2 lw 1.2 lc rgb '#555555'\n", x);
    // Upright along its line, ending at the top: labels of close marks do not run into each other or the key.
    s += fmt::format("set label '{}' at {}, graph 0.98 rotate by 90 right offset 1, 0 font 'sans,9' tc rgb '#555555'\n",
                     quoted(label), x);
  }
  return s;
}

}  // namespace

void write_chart_script(const ChartSpec& spec, const std::string& script_path) {
  std::string s;
  s += "set terminal pngcairo size 1000,560 font 'sans,11' noenhanced\n";
  // run_gnuplot sets `out` to a temporary name and renames it on success; run by hand, the script writes the PNG.
  s += fmt::format("if (!exists('out')) out = '{}'\nset output out\n", spec.png);
  s += "set datafile separator ','\n";
  s += fmt::format("set title '{}'\nset xlabel '{}'\nset ylabel '{}'\n", quoted(spec.title), quoted(spec.xlabel),
                   quoted(spec.ylabel));
  s += "set grid lc rgb '#dddddd'\nset key outside right top\nset border lw 1.2\n";
  std::vector<std::string> plots;
  const int n = static_cast<int>(spec.series.size());
  switch (spec.kind) {
    case ChartKind::boxes: {
      s += "set boxwidth 2.6 absolute\nset style fill solid 0.35 border\nset offsets 4, 4, 0, 0\n";
      for (int i = 0; i < n; ++i) {
        const auto& c = spec.series[i];
        const double shift = n == 1 ? 0.0 : (i - (n - 1) / 2.0) * 3.0;
        plots.push_back(
            fmt::format("'{}' skip 1 using ($1+{}):4:3:7:6 with candlesticks whiskerbars lc rgb '{}' "
                        "lw 1.2 title '{}'",
                        c.csv, shift, c.colour, c.label));
        plots.push_back(fmt::format("'{}' skip 1 using ($1+{}):5:5:5:5 with candlesticks lc rgb 'black' lw 2 notitle",
                                    c.csv, shift));
        plots.push_back(
            fmt::format("'{}' skip 1 using ($1+{}):8 with points pt 3 ps 0.8 lc rgb 'black' notitle", c.csv, shift));
        if (!c.outliers.empty()) {
          plots.push_back(fmt::format("'{}' skip 1 using ($1+{}):2 with points pt 7 ps 0.4 lc rgb '{}' notitle",
                                      c.outliers, shift, c.colour));
        }
      }
      break;
    }
    case ChartKind::scatter: {
      for (int i = 0; i < n; ++i) {
        const auto& c = spec.series[i];
        if (i == 0) {
          plots.push_back(
              fmt::format("'{}' skip 1 using 2:3:1 with points pt 7 ps 0.7 lc variable title '{}'", c.csv, c.label));
        } else {
          plots.push_back(fmt::format("'{}' skip 1 using 1:2 with linespoints pt 6 ps 1.2 lw 2 lc rgb '{}' title '{}'",
                                      c.csv, c.colour, c.label));
        }
      }
      break;
    }
    case ChartKind::lines: {
      s += spec.unit_y ? "set yrange [0:1.05]\n" : "set yrange [0:*]\n";
      s += marks(spec);
      for (const auto& c : spec.series) {
        const auto colon = c.csv.rfind(':');
        plots.push_back(fmt::format("'{}' skip 1 using 1:{} with lines lw 2 lc rgb '{}' title '{}'",
                                    c.csv.substr(0, colon), c.csv.substr(colon + 1), c.colour, c.label));
      }
      break;
    }
    case ChartKind::bands: {
      s += "set yrange [0:1.05]\nset style fill transparent solid 0.18 noborder\n";
      for (const auto& c : spec.series) {
        plots.push_back(fmt::format("'{}' skip 1 using 1:3:4 with filledcurves lc rgb '{}' notitle", c.csv, c.colour));
        plots.push_back(fmt::format("'{}' skip 1 using 1:2 with linespoints pt 7 ps 0.8 lw 2 lc rgb '{}' title '{}'",
                                    c.csv, c.colour, c.label));
      }
      break;
    }
    case ChartKind::heatmap:
      s += heatmap_settings();
      for (const auto& c : spec.series)
        plots.push_back(fmt::format("'{}' skip 1 using 1:2:3 with image title '{}'", c.csv, c.label));
      break;
  }
  s += "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) s += (i ? ", \\\n     " : "") + plots[i];
  s += "\n";
  io::write_file_atomic(script_path, s);
}

bool gnuplot_available() { return io::run_program({"gnuplot", "-e", "set terminal pngcairo"}, "") == 0; }

bool whole_png(const std::string& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec || size < 8 + 12) return false;
  const std::string text = io::read_text_file(path, io::kAnySize);
  static const std::string kSignature("\x89PNG\r\n\x1a\n", 8);
  static const std::string kEnd("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  return text.compare(0, 8, kSignature) == 0 && text.compare(text.size() - 12, 12, kEnd) == 0;
}

bool run_gnuplot(const std::string& script_path) {
  // No shell: an argument vector, in the script's folder; the PNG is written under a temporary name (of the form
  // io::remove_stale_temporaries knows) and renamed into place only when gnuplot exits 0 and the file is a whole PNG:
  // gnuplot exits 0 after a write that failed for want of disk space.
  const fs::path p(script_path);
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  const std::string script = io::read_text_file(script_path);
  const auto at = script.find("out = '");
  if (at == std::string::npos) return false;
  const std::string png = script.substr(at + 7, script.find('\'', at + 7) - at - 7);
  static std::atomic<unsigned> serial{0};
  const fs::path png_path(png);
  const std::string tmp = (png_path.parent_path() / fmt::format(".{}.tmp{}-{}", png_path.filename().string(),
                                                                 ::getpid(), serial++))
                              .string();
  const int rc = io::run_program({"gnuplot", "-e", "out='" + tmp + "'", p.filename().string()}, dir.string());
  std::error_code ec;
  if (rc != 0 || !whole_png((dir / tmp).string())) {
    fs::remove(dir / tmp, ec);
    return false;
  }
  fs::rename(dir / tmp, dir / png, ec);
  if (ec) fs::remove(dir / tmp, ec);
  return !ec;
}

}  // namespace evonav::render
