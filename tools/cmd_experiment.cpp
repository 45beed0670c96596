// `evonav experiment`: the whole study in one command (runs, analyses, figures, report.md).
#include "evolution/evaluate.hpp"
#include "evolution/genome_file.hpp"
#include "render/charts.hpp"
#include "render/figure.hpp"
#include "study/analysis.hpp"
#include "study/episode_views.hpp"
#include "study/figure_plan.hpp"
#include "study/report.hpp"
#include "tools/cli_common.hpp"
#include "tools/experiment_common.hpp"
#include "tools/mpi.hpp"
#include "tools/renderer.hpp"

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace evonav::tools {

namespace fs = std::filesystem;

namespace {

struct Args {
  std::string preset = "paper", out, config, generations, maze_set;
  int runs = 0, adaptation_runs = -1, threads = 0;
  std::optional<std::uint64_t> seed;
  bool quiet = false, no_figures = false, no_suite = false;
};

void check(const Args& a) {
  study::experiment_preset(a.preset);
  if (a.runs != 0 && (a.runs < 1 || a.runs > 10000))
    throw InputError(fmt::format("--runs {}: allowed 1..10000", a.runs));
  if (!a.generations.empty()) parse_generations(a.generations);
  if (a.adaptation_runs > 10000) {
    throw InputError(fmt::format("--adaptation-runs {}: allowed 0..10000", a.adaptation_runs));
  }
}

study::ExperimentConfig experiment_config(const Args& a) {
  auto c = bundled_experiment(a.preset, !a.no_suite);
  if (!a.config.empty()) c = study::experiment_from_json(io::read_json_file(a.config), a.config, c);
  if (!a.maze_set.empty()) c = study::experiment_from_json({{"suite_set", a.maze_set}}, "--maze-set", c);
  if (a.runs != 0) c.runs = a.runs;
  if (!a.generations.empty()) {
    const auto [p1, p2] = parse_generations(a.generations);
    if (p1 >= 0) c.run.generations_phase1 = p1;
    c.run.generations_phase2 = p2;
  }
  if (a.seed) c.seed = *a.seed;
  if (a.adaptation_runs >= 0) c.adaptation_runs = a.adaptation_runs;
  evolution::validate(c.run, "experiment run template");
  study::validate(c, a.config.empty() ? "experiment" : a.config);
  return c;
}

int interrupted(const char* what) {
  std::cerr << fmt::format(
      "evonav experiment: {} interrupted by {}; every finished run is kept. Run the same command "
      "(same --out) to finish.\n",
      what, stop_signal_name());
  return stop_exit_code();
}

int run(const Args& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto threads = limit_threads(a.threads);
  const auto c = experiment_config(a);
  warn_unreachable_mazes(c, "experiment");
  // Before the lock: a stop asked for as soon as the folder is taken is a clean stop that releases it.
  install_stop_signals();
  const auto lock = lock_out(a.out, "experiment");
  ProgressLine line(::isatty(2) != 0, a.quiet);
  std::mutex mu;
  auto last = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  study::ExperimentHooks hooks;
  hooks.should_stop = [] { return stop_signal() != 0; };
  spread_over_cluster(hooks, a.threads);  // under mpirun
  // The ETA of a stage counts only the work this process did in it (not the runs finished before, which are only
  // verified, nor the part of a resumed run done before), the runs in flight by their part done, from when it first
  // reported on the stage.
  std::string stage;
  auto stage_t0 = t0;
  hooks.on_progress = [&](const study::ExperimentProgress& p) {
    std::lock_guard lock(mu);
    const auto now = std::chrono::steady_clock::now();
    if (p.stage != stage) {
      stage = p.stage;
      stage_t0 = now;
    }
    if (now - last < std::chrono::milliseconds(200) && p.done != p.total) return;
    last = now;
    const double elapsed = std::chrono::duration<double>(now - stage_t0).count();
    const std::string eta = p.work_here > 1e-9 ? clock_text(elapsed / p.work_here * p.work_left) : "?";
    std::string running;
    for (std::size_t i = 0; i < p.running.size() && i < 3; ++i) running += (i ? ", " : "") + p.running[i];
    line.show(fmt::format("[{}] runs {}/{} done | running {} | ETA {}", p.stage, p.done, p.total, running, eta));
  };
  const bool complete = study::run_experiment(c, a.out, hooks);
  line.done();
  if (!complete) return interrupted("runs");
  const auto should_stop = [] { return stop_signal() != 0; };
  const auto step = [&](const std::string& what) {
    if (!a.quiet) line.show(fmt::format("[analysis] {}", what));
  };
  study::ExperimentResults results;
  study::ReportExtras extras;
  study::ViewerData viewer;
  try {
    results = study::analyse_experiment(c, a.out, step, should_stop);
    extras.threads = a.threads == 0 ? static_cast<int>(std::thread::hardware_concurrency()) : a.threads;
    extras.command = command_line();
    if (!a.no_figures) {
      draw_path_figures(c, results, a.out, extras.figures, [&](std::size_t i, std::size_t n) {
        if (should_stop()) throw trials::Interrupted("figures");
        step(fmt::format("path figure {}/{}", i + 1, n));
      });
      const bool gnuplot = render::gnuplot_available();
      extras.gnuplot_missing = !gnuplot;
      draw_charts(c, a.out, gnuplot, extras.figures, [&](std::size_t i, std::size_t n) {
        if (should_stop()) throw trials::Interrupted("figures");
        step(fmt::format("chart {}/{}", i + 1, n));
      });
      // A Ctrl-C to the process group also kills a gnuplot in flight: that chart failed, and the command stops.
      if (should_stop()) throw trials::Interrupted("figures");
    }
    step("episodes of report.html");
    viewer = study::experiment_viewer(c, a.out, results);
    if (should_stop()) throw trials::Interrupted("report.html");
  } catch (const trials::Interrupted&) {
    line.done();
    return interrupted("analysis");
  }
  line.done();
  extras.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto report = (fs::path(a.out) / "report.md").string();
  const auto md = study::report_markdown(c, results, extras);
  io::write_file_atomic(report, md);
  study::write_report_html(a.out, md, "evonav experiment", viewer);
  if (!a.quiet)
    std::cerr << fmt::format("evonav experiment: done in {:.1f} s; report: {}\n", extras.wall_seconds, report);
  return 0;
}

}  // namespace

void add_experiment_command(CLI::App& app, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd =
      app.add_subcommand("experiment", "Run the paper's whole study and write report.md with tables and figures");
  cmd->add_option("--preset", a->preset,
                  "paper (the paper's numbers), quick (about a minute), tiny, generalise (the paper's budget on 4 "
                  "of 20 generated mazes at a time, rotating, from random starts: docs/generalisation/REPORT.md), or "
                  "generalist (Study III's winning arm for cpnc, ffnc and elman: CMA-ES on progress over fresh mazes "
                  "from an imitation of wall_follow, tested on its test and out-of-family splits beside the "
                  "baselines: docs/generalisation/study-3/REPORT.md)")
      ->capture_default_str();
  cmd->add_option("--out", a->out, "experiment folder (re-running on it continues)")->required();
  cmd->add_option("--runs", a->runs, "runs per case (paper: 30)");
  cmd->add_option("--generations", a->generations, "phase-1 + phase-2 generations of every run, e.g. 50+250");
  cmd->add_option("--seed", a->seed, "base seed");
  cmd->add_option("--adaptation-runs", a->adaptation_runs, "runs per adaptation case (0 skips the adaptation study)");
  cmd->add_option("--config", a->config, "JSON overriding any experiment field (see experiment.json of a run)");
  cmd->add_option("--maze-set", a->maze_set,
                  "the generalisation suite as one split of a maze set, SETFILE:SPLIT (instead of the bundled suite)");
  cmd->add_option("--threads", a->threads, "worker threads (default 0 = all cores)");
  cmd->add_flag("--no-figures", a->no_figures, "skip path figures and charts (tables and report only)");
  cmd->add_flag("--no-suite", a->no_suite,
                "test the controllers in the testing maze only, not in the generalisation suite (mazes/suite)");
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
