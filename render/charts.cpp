#include "render/charts.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <vector>

extern char** environ;

namespace evonav::render {

namespace fs = std::filesystem;

void write_chart_script(const ChartSpec& spec, const std::string& script_path) {
  std::string s;
  s += "set terminal pngcairo size 1000,560 font 'sans,11' noenhanced\n";
  // run_gnuplot sets `out` to a temporary name and renames it on success; run by hand, the script writes the PNG.
  s += fmt::format("if (!exists('out')) out = '{}'\nset output out\n", spec.png);
  s += "set datafile separator ','\n";
  s += fmt::format("set title '{}'\nset xlabel '{}'\nset ylabel '{}'\n", spec.title, spec.xlabel, spec.ylabel);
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
  }
  s += "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) s += (i ? ", \\\n     " : "") + plots[i];
  s += "\n";
  io::write_file_atomic(script_path, s);
}

namespace {

// Runs `argv` (searched on PATH) in `dir` without a shell, its output to /dev/null, and waits for it. Returns its
// exit code, or -1 if it could not start, or 128 + the signal that killed it.
int run_program(const std::vector<std::string>& argv, const std::string& dir) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  if (!dir.empty()) posix_spawn_file_actions_addchdir_np(&fa, dir.c_str());
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

bool gnuplot_available() { return run_program({"gnuplot", "-e", "set terminal pngcairo"}, "") == 0; }

bool run_gnuplot(const std::string& script_path) {
  // No shell: an argument vector, in the script's folder; the PNG is written under a temporary name and renamed
  // into place only when gnuplot exits 0 (a failed or killed gnuplot leaves no PNG).
  const fs::path p(script_path);
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  const std::string script = io::read_text_file(script_path);
  const auto at = script.find("out = '");
  if (at == std::string::npos) return false;
  const std::string png = script.substr(at + 7, script.find('\'', at + 7) - at - 7);
  const std::string tmp = png + ".tmp-" + std::to_string(::getpid());
  const int rc = run_program({"gnuplot", "-e", "out='" + tmp + "'", p.filename().string()}, dir.string());
  std::error_code ec;
  if (rc != 0) {
    fs::remove(dir / tmp, ec);
    return false;
  }
  fs::rename(dir / tmp, dir / png, ec);
  if (ec) fs::remove(dir / tmp, ec);
  return !ec;
}

}  // namespace evonav::render
