// `evonav study`: every variant of a plan, with shared runs, progress and ETA, resumable; study.md.
#include "render/charts.hpp"
#include "study/study.hpp"
#include "tools/cli_common.hpp"
#include "tools/experiment_common.hpp"
#include "tools/mpi.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

namespace evonav::tools {

namespace {

namespace fs = std::filesystem;

struct Args {
  std::string plan, out;
  int threads = 0;
  bool dry_run = false, quiet = false;
};

void check(const Args& a) {
  if (a.threads < 0 || a.threads > 1024) throw InputError(fmt::format("--threads {}: allowed 0..1024", a.threads));
  if (fs::exists(a.out) && !fs::is_directory(a.out))
    throw InputError(fmt::format("--out {}: exists and is not a folder", a.out));
}

int interrupted(const char* what) {
  std::cerr << fmt::format(
      "evonav study: {} interrupted by {}; every finished run is kept. Run the same command "
      "(same --plan, same --out) to finish.\n",
      what, stop_signal_name());
  return stop_exit_code();
}

int run(const Args& a) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto threads = limit_threads(a.threads);
  const auto plan = study::load_plan(io::read_json_file(a.plan), a.plan,
                                     [](const std::string& preset) { return bundled_experiment(preset, true); });
  for (const auto& v : plan.variants) warn_unreachable_mazes(v.config, "study");
  const auto est = study::estimate_study(plan, a.out);
  const int cores = a.threads > 0 ? a.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::string summary = fmt::format(
      "evonav study '{}': {} variants, {} runs ({} distinct, {} already done); about {} of CPU for the rest ({} on {} "
      "cores) and {:.0f} MB of disk",
      plan.name, plan.variants.size(), est.runs, est.distinct, est.done, clock_text(est.cpu_seconds),
      clock_text(est.cpu_seconds / cores), cores, est.bytes / 1e6);
  if (a.dry_run) {
    std::cout << summary << "\n";
    for (const auto& v : plan.variants) {
      std::cout << fmt::format("  {:<28} {}\n", v.label, v.override.dump());
    }
    return 0;
  }
  // Before the lock: a stop asked for as soon as the folder is taken is a clean stop that releases it.
  install_stop_signals();
  const auto lock = lock_out(a.out, "study");
  if (!a.quiet) std::cerr << summary << "\n";
  ProgressLine line(::isatty(2) != 0, a.quiet);
  std::mutex mu;
  auto last = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  // Runs complete before this process started are skipped at once; the ETA counts only the work done here, the runs
  // in flight by their part done.
  study::ExperimentHooks hooks;
  hooks.should_stop = [] { return stop_signal() != 0; };
  spread_over_cluster(hooks, a.threads);  // under mpirun
  hooks.on_progress = [&](const study::ExperimentProgress& p) {
    std::lock_guard lock(mu);
    const auto now = std::chrono::steady_clock::now();
    if (now - last < std::chrono::milliseconds(500) && p.done != p.total) return;
    last = now;
    const double elapsed = std::chrono::duration<double>(now - t0).count();
    const std::string eta = p.work_here > 1e-9 ? clock_text(elapsed / p.work_here * p.work_left) : "?";
    line.show(
        fmt::format("[study {}] runs {}/{} done | {} | ETA {}", p.stage, p.done, p.total, clock_text(elapsed), eta));
  };
  const bool complete = study::run_study(plan, a.out, hooks);
  line.done();
  if (!complete) return interrupted("runs");
  const auto should_stop = [] { return stop_signal() != 0; };
  const auto step = [&](const std::string& what) {
    if (!a.quiet) line.show(fmt::format("[analysis] {}", what));
  };
  study::VariantHook figures;
  if (plan.figures) {
    figures = [&](const study::StudyVariant& v, const std::string& vdir, const study::ExperimentResults& r,
                  study::ReportExtras& extras) {
      draw_path_figures(v.config, r, vdir, extras.figures, [&](std::size_t i, std::size_t n) {
        if (should_stop()) throw trials::Interrupted("figures");
        step(fmt::format("variant {}: path figure {}/{}", v.label, i + 1, n));
      });
      const bool gnuplot = render::gnuplot_available();
      extras.gnuplot_missing = !gnuplot;
      draw_charts(v.config, vdir, gnuplot, extras.figures, [&](std::size_t, std::size_t) {
        if (should_stop()) throw trials::Interrupted("figures");
      });
      if (should_stop()) throw trials::Interrupted("figures");  // a gnuplot killed by the same Ctrl-C failed
    };
  }
  try {
    study::analyse_study(plan, a.out, step, should_stop, figures);
  } catch (const trials::Interrupted&) {
    line.done();
    return interrupted("analysis");
  }
  line.done();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!a.quiet) {
    std::cerr << fmt::format("evonav study: done in {}; {}/study.md\n", clock_text(wall), a.out);
  }
  return 0;
}

}  // namespace

void add_study_command(CLI::App& app, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("study", "Run every variant of a study plan and compare them (study.md, study.csv)");
  cmd->add_option("--plan", a->plan, "plan file (JSON; docs/reproduction/PLAN.md shows one)")->required();
  cmd->add_option("--out", a->out, "study folder (re-running on it continues; runs are shared between variants)")
      ->required();
  cmd->add_flag("--dry-run", a->dry_run, "print the variants, the runs, the estimated time and disk, and stop");
  cmd->add_option("--threads", a->threads, "worker threads (0: all cores)")->capture_default_str();
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
