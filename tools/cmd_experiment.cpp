// `evonav experiment`: the whole study in one command (runs, analyses, figures, report.md).
#include "evolution/evaluate.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/study/analysis.hpp"
#include "evolution/study/figure_plan.hpp"
#include "evolution/study/report.hpp"
#include "render/charts.hpp"
#include "render/figure.hpp"
#include "tools/cli_common.hpp"
#include "tools/renderer.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <tbb/global_control.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <functional>
#include <memory>
#include <optional>
#include <mutex>
#include <thread>
#include <unistd.h>

namespace evonav::tools {

namespace fs = std::filesystem;

namespace {


// `each(i, n)` is called before item i of n (progress, and a chance to stop).
using Each = std::function<void(std::size_t, std::size_t)>;

void draw_path_figures(const study::ExperimentConfig& c, const study::ExperimentResults& r, const std::string& out,
                       std::vector<study::ReportFigure>& figures, const Each& each) {
  for (std::size_t i = 0; i < r.path_figures.size(); ++i) {
    each(i, r.path_figures.size());
    const auto& pf = r.path_figures[i];
    const auto g = evolution::load_genome((fs::path(out) / pf.genome_file).string());
    const auto& maze = pf.testing ? c.testing_maze : c.run.maze;
    engine::EpisodeOptions o = c.run.episode_options();
    o.record = true;
    o.max_steps = pf.testing ? c.test_steps : c.run.max_steps;
    o.stop_on_touch = pf.testing;
    const auto start = evolution::start_pose(maze, pf.start);
    render::PathSpec p;
    p.label = g.origin ? g.origin->run : g.kind;
    // Training figures replay the scored episode; the test is the generalisation test's episode (A26).
    p.episode = pf.testing ? evolution::test_genome(g, maze, start, o, c.run.maze, c.run.episode_options(), c.run.robot,
                                                    c.test_learn)
                           : evolution::run_genome(g, maze, c.run.robot, start, o, evolution::scored_after_learning(g));
    p.colour = g.kind_ref().learns() && pf.testing ? render::PathColour::klass : render::PathColour::time;
    if (p.colour == render::PathColour::klass && p.episode.trajectory.back().controller_class < 0) p.colour = render::PathColour::time;
    render::FigureOptions fo;
    fo.robot_radius = c.run.robot.radius;
    fo.title = pf.title;
    fo.caption = fmt::format("{} (start {}): F1 {:.3f}  F2 {:.3f}  {} steps  end {}", p.label, pf.start, p.episode.f1,
                             p.episode.f2, p.episode.steps, engine::to_string(p.episode.end));
    fs::create_directories(fs::path(out) / "figures");
    draw_paths(maze, {p}, fo, (fs::path(out) / "figures" / pf.file).string());
    figures.push_back({"figures/" + pf.file, pf.title + " - " + fo.caption, true});
  }
}

void draw_charts(const study::ExperimentConfig& c, const std::string& out, bool gnuplot,
                 std::vector<study::ReportFigure>& figures, const Each& each) {
  const fs::path dir = fs::path(out) / "figures";
  fs::create_directories(dir);
  const auto has_series = [&](const std::string& name) { return fs::exists(fs::path(out) / "series" / name); };
  const auto plans = study::chart_plan(c, has_series);
  for (std::size_t i = 0; i < plans.size(); ++i) {
    each(i, plans.size());
    const auto& plan = plans[i];
    render::ChartSpec spec;
    spec.kind = plan.kind == study::ChartKind::boxes     ? render::ChartKind::boxes
                : plan.kind == study::ChartKind::scatter ? render::ChartKind::scatter
                                                         : render::ChartKind::lines;
    spec.title = plan.title;
    spec.xlabel = plan.xlabel;
    spec.ylabel = plan.ylabel;
    spec.png = plan.png;
    spec.unit_y = plan.unit_y;
    for (const auto& s : plan.series) spec.series.push_back({s.csv, s.label, s.colour, s.outliers});
    const auto script = (dir / (spec.png.substr(0, spec.png.size() - 4) + ".gp")).string();
    render::write_chart_script(spec, script);
    bool drawn = false;
    if (gnuplot) {
      drawn = render::run_gnuplot(script);
      if (!drawn) fs::remove(dir / spec.png);
    }
    figures.push_back({"figures/" + spec.png, plan.title, drawn});
  }
}

struct Args {
  std::string preset = "paper", out, config, generations;
  int runs = 0, adaptation_runs = -1, threads = 0;
  std::optional<std::uint64_t> seed;
  bool quiet = false, no_figures = false;
};

void check(const Args& a) {
  study::experiment_preset(a.preset);
  if (a.runs != 0 && (a.runs < 1 || a.runs > 10000)) throw InputError(fmt::format("--runs {}: allowed 1..10000", a.runs));
  if (!a.generations.empty()) parse_generations(a.generations);
  if (a.adaptation_runs > 10000) {
    throw InputError(fmt::format("--adaptation-runs {}: allowed 0..10000", a.adaptation_runs));
  }
}

study::ExperimentConfig experiment_config(const Args& a) {
  auto c = study::experiment_preset(a.preset);
  c.run.maze_file = default_maze("training");
  c.run.maze = mazes::load_maze(c.run.maze_file, c.run.robot.radius);
  c.testing_maze_file = default_maze("testing");
  c.testing_maze = mazes::load_maze(c.testing_maze_file, c.run.robot.radius);
  if (!a.config.empty()) c = study::experiment_from_json(io::read_json_file(a.config), a.config, c);
  if (a.runs != 0) c.runs = a.runs;
  if (!a.generations.empty()) std::tie(c.run.generations_phase1, c.run.generations_phase2) = parse_generations(a.generations);
  if (a.seed) c.seed = *a.seed;
  if (a.adaptation_runs >= 0) c.adaptation_runs = a.adaptation_runs;
  evolution::validate(c.run, "experiment run template");
  return c;
}

// One progress line on a terminal, rewritten in place and cleared to its end.
class ProgressLine {
 public:
  explicit ProgressLine(bool tty) : tty_(tty) {}
  void show(const std::string& text) {
    if (tty_) std::cerr << "\r" << text << "\x1b[K" << std::flush;
  }
  void done() {
    if (tty_) std::cerr << "\n";
  }

 private:
  bool tty_;
};

int interrupted(const char* what) {
  const int sig = stop_signal();
  std::cerr << fmt::format("evonav experiment: {} interrupted by {}; every finished run is kept. Run the same command "
                           "(same --out) to finish.\n",
                           what, sig == SIGTERM ? "SIGTERM" : "SIGINT");
  return 128 + (sig != 0 ? sig : SIGINT);
}

int run(const Args& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto threads = limit_threads(a.threads);
  const auto c = experiment_config(a);
  ProgressLine line(::isatty(2) != 0 && !a.quiet);
  std::mutex mu;
  auto last = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  study::ExperimentHooks hooks;
  hooks.should_stop = [] { return stop_signal() != 0; };
  // The ETA of a stage counts only that stage's runs, from when this process first saw it.
  std::string stage;
  int stage_first_done = 0;
  auto stage_t0 = t0;
  hooks.on_progress = [&](const study::ExperimentProgress& p) {
    std::lock_guard lock(mu);
    const auto now = std::chrono::steady_clock::now();
    if (p.stage != stage) {
      stage = p.stage;
      stage_first_done = p.done;
      stage_t0 = now;
    }
    if (now - last < std::chrono::milliseconds(200) && p.done != p.total) return;
    last = now;
    const double elapsed = std::chrono::duration<double>(now - stage_t0).count();
    const int here = p.done - stage_first_done;
    const std::string eta = here > 0 ? clock_text(elapsed / here * (p.total - p.done)) : "?";
    std::string running;
    for (std::size_t i = 0; i < p.running.size() && i < 3; ++i) running += (i ? ", " : "") + p.running[i];
    line.show(fmt::format("[{}] runs {}/{} done | running {} | ETA {}", p.stage, p.done, p.total, running, eta));
  };
  install_stop_signals();
  const bool complete = study::run_experiment(c, a.out, hooks);
  line.done();
  if (!complete) return interrupted("runs");
  const auto should_stop = [] { return stop_signal() != 0; };
  const auto step = [&](const std::string& what) {
    if (!a.quiet) line.show(fmt::format("[analysis] {}", what));
  };
  study::ExperimentResults results;
  study::ReportExtras extras;
  try {
    results = study::analyse_experiment(c, a.out, step, should_stop);
    extras.threads = a.threads == 0 ? static_cast<int>(std::thread::hardware_concurrency()) : a.threads;
    extras.command = fmt::format("evonav experiment --preset {} --out {}", a.preset, a.out);
    if (!a.no_figures) {
      draw_path_figures(c, results, a.out, extras.figures, [&](std::size_t i, std::size_t n) {
        if (should_stop()) throw study::Interrupted("figures");
        step(fmt::format("path figure {}/{}", i + 1, n));
      });
      const bool gnuplot = render::gnuplot_available();
      extras.gnuplot_missing = !gnuplot;
      draw_charts(c, a.out, gnuplot, extras.figures, [&](std::size_t i, std::size_t n) {
        if (should_stop()) throw study::Interrupted("figures");
        step(fmt::format("chart {}/{}", i + 1, n));
      });
    }
  } catch (const study::Interrupted&) {
    line.done();
    return interrupted("analysis");
  }
  line.done();
  extras.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto report = (fs::path(a.out) / "report.md").string();
  io::write_file_atomic(report, study::report_markdown(c, results, extras));
  if (!a.quiet) std::cerr << fmt::format("evonav experiment: done in {:.1f} s; report: {}\n", extras.wall_seconds, report);
  return 0;
}

}  // namespace

void add_experiment_command(CLI::App& app, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("experiment", "Run the paper's whole study and write report.md with tables and figures");
  cmd->add_option("--preset", a->preset, "paper (the paper's numbers), quick (about a minute) or tiny")->capture_default_str();
  cmd->add_option("--out", a->out, "experiment folder (re-running on it continues)")->required();
  cmd->add_option("--runs", a->runs, "runs per case (paper: 30)");
  cmd->add_option("--generations", a->generations, "phase-1 + phase-2 generations of every run, e.g. 50+250");
  cmd->add_option("--seed", a->seed, "base seed");
  cmd->add_option("--adaptation-runs", a->adaptation_runs, "runs per adaptation case (0 skips the adaptation study)");
  cmd->add_option("--config", a->config, "JSON overriding any experiment field (see experiment.json of a run)");
  cmd->add_option("--threads", a->threads, "worker threads (default 0 = all cores)");
  cmd->add_flag("--no-figures", a->no_figures, "skip path figures and charts (tables and report only)");
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
