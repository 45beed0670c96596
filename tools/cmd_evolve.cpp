// `evonav evolve`: one evolution run into a run folder, with progress, checkpoints, clean interruption and
// --resume.
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/run.hpp"
#include "io/csv.hpp"
#include "mazes/maze_set.hpp"
#include "render/charts.hpp"
#include "study/compare.hpp"
#include "study/experiment.hpp"
#include "tools/cli_common.hpp"
#include "tools/experiment_common.hpp"

#include <fmt/format.h>
#include <tbb/global_control.h>
#include <nlohmann/json.hpp>

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

namespace evonav::tools {

namespace {

namespace fs = std::filesystem;

struct Args {
  std::string controller, mode, out, generations, config, resume, preset;
  std::vector<std::string> maze, set;
  std::string maze_set;
  std::optional<std::uint64_t> seed;
  std::optional<int> population, neurons;
  int threads = 0;
  double checkpoint_every = 5.0;
  bool quiet = false;
};

void check(const Args& a) {
  const bool resuming = !a.resume.empty();
  if (resuming &&
      (!a.out.empty() || !a.config.empty() || !a.preset.empty() || !a.controller.empty() || !a.mode.empty() ||
       !a.generations.empty() ||
       !a.maze.empty() || !a.maze_set.empty() || a.seed.has_value() || !a.set.empty() || a.population || a.neurons)) {
    throw InputError("--resume takes the run's own config: give only --threads and --quiet with it");
  }
  if (!resuming && a.out.empty()) throw InputError("give --out RUN for a new run (or --resume RUN)");
  if (!a.generations.empty()) parse_generations(a.generations);
  if (!a.preset.empty() && a.preset != "generalist")
    throw InputError(fmt::format("--preset {}: allowed generalist (the generalist experiment's run)", a.preset));
  if (!a.maze.empty() && !a.maze_set.empty()) throw InputError("give --maze or --maze-set, not both");
  if (!a.maze_set.empty()) mazes::parse_set_spec(a.maze_set, "--maze-set");
  if (!(a.checkpoint_every >= 0.0 && a.checkpoint_every <= 86400.0)) {
    throw InputError(fmt::format("--checkpoint-every {}: allowed 0..86400 seconds", a.checkpoint_every));
  }
}

// Writes RUN/figures/NAME.gp for `spec` (its PNG NAME.png) and draws it with gnuplot where there is one.
void draw_run_chart(const std::string& dir, render::ChartSpec spec, const std::string& name) {
  const auto figures = fs::path(dir) / "figures";
  fs::create_directories(figures);
  spec.png = name + ".png";
  const auto script = (figures / (name + ".gp")).string();
  render::write_chart_script(spec, script);
  if (render::gnuplot_available()) render::run_gnuplot(script);
}

// RUN/figures/gap.csv and gap.png (gnuplot): training against validation F2 of the validated members per validation.
void draw_gap(const std::string& dir) {
  fs::create_directories(fs::path(dir) / "figures");
  write_file_atomic((fs::path(dir) / "figures" / "gap.csv").string(), study::generalisation_gap_csv(dir));
  render::ChartSpec spec;
  spec.kind = render::ChartKind::lines;
  spec.title = "Generalisation gap: F2 of the validated members in training and on the validation mazes (means)";
  spec.xlabel = "generation";
  spec.ylabel = "F2";
  spec.unit_y = false;
  spec.series = {{"gap.csv:4", "training", "#1f77b4", ""}, {"gap.csv:5", "validation", "#d62728", ""}};
  draw_run_chart(dir, spec, "gap");
}

// RUN/figures/archive.png (gnuplot) from map_elites' final archive (RUN/archive-map.csv): each cell's elite fitness.
void draw_archive(const std::string& dir, const std::string& behaviour) {
  render::ChartSpec spec;
  spec.kind = render::ChartKind::heatmap;
  spec.title = fmt::format("MAP-Elites archive: the elite's fitness in each cell of {} (grey: no elite)", behaviour);
  const bool position = behaviour == "final_position";
  spec.xlabel = position ? "final x / maze width" : "share of steps with a wall within IR range";
  spec.ylabel = position ? "final y / maze height" : "share of steps that closed on a target";
  spec.series = {{"../archive-map.csv", "", "", ""}};
  draw_run_chart(dir, spec, "archive");
}

// RUN/figures/curriculum.png (gnuplot) from RUN/curriculum.csv: the level of each generation and the population's
// reached share that moves it.
void draw_curriculum(const std::string& dir) {
  render::ChartSpec spec;
  spec.kind = render::ChartKind::lines;
  spec.title = "Curriculum: the level of each generation (0 the easiest) and the population's reached share";
  spec.xlabel = "generation";
  spec.ylabel = "level; share";
  spec.unit_y = false;
  spec.series = {{"../curriculum.csv:2", "level", "#1f77b4", ""}, {"../curriculum.csv:5", "reached", "#d62728", ""}};
  draw_run_chart(dir, spec, "curriculum");
}

// RUN/figures/restarts.png (gnuplot): the validation reach of each validation (else the population's reached share
// in training, summary.csv) against the generation, with a dashed line where each restart began (RUN/restarts.csv).
void draw_restarts(const std::string& dir) {
  const auto rows = io::read_csv((fs::path(dir) / "restarts.csv").string());
  const bool validated = fs::exists(fs::path(dir) / "validation.csv");
  render::ChartSpec spec;
  spec.kind = render::ChartKind::lines;
  spec.title = validated
                   ? "Restarts: the validated member's reach on the validation mazes, a dashed line at each restart"
                   : "Restarts: the population's reached share in training, a dashed line at each restart";
  spec.xlabel = "generation";
  spec.ylabel = validated ? "validation reach" : "reached share";
  spec.series = {
      {validated ? "../validation.csv:7" : "../summary.csv:9", validated ? "validation" : "training", "#1f77b4", ""}};
  const auto first = rows.column("first_generation"), regime = rows.column("regime"),
             population = rows.column("population"), ended = rows.column("ended_by");
  for (std::size_t r = 1; r < rows.rows(); ++r) {  // "2 small 24 (stagnation)": restart, regime, population, cause
    spec.marks.push_back({rows.number(r, first), fmt::format("{} {} {} ({})", r, rows.cell(r, regime),
                                                             rows.cell(r, population), rows.cell(r - 1, ended))});
  }
  draw_run_chart(dir, spec, "restarts");
}

// The config of a new run: --config, then the flags, then --set, then the mazes; warnings for what cannot apply.
evolution::EvolutionConfig new_config(const Args& a) {
  nlohmann::json j = nlohmann::json::object();
  std::string source = "command line";
  if (!a.preset.empty()) {  // the generalist experiment's run over the bundled Study III set, as the base
    j = study::generalist_run(fs::absolute(default_maze("sets/study-3")).string());
    source = "preset " + a.preset;
  }
  if (!a.config.empty()) {
    const auto given = io::read_json_file(a.config);
    if (!given.is_object()) throw InputError(fmt::format("{}: expected a JSON object", a.config));
    j.update(given);
    source = a.preset.empty() ? a.config : source + " with " + a.config;
  }
  if (!a.controller.empty()) j["controller"] = a.controller;
  if (!a.preset.empty() && !j.contains("initial_genome")) {  // the kind's bundled student, as the experiment's runs
    const auto kind = j.value("controller", evolution::EvolutionConfig{}.controller);
    const auto kinds = study::experiment_preset("generalist").controllers;  // the kinds with a bundled student
    if (std::find(kinds.begin(), kinds.end(), kind) != kinds.end()) j["initial_genome"] = generalist_student(kind);
  }
  if (!a.mode.empty()) j["mode"] = a.mode;
  if (a.seed.has_value()) j["seed"] = *a.seed;
  if (!a.generations.empty()) {
    const auto [p1, p2] = parse_generations(a.generations);
    if (p1 >= 0) j["generations_phase1"] = p1;
    j["generations_phase2"] = p2;
  }
  if (a.population) j["population"] = *a.population;
  if (a.neurons) j["params"]["neurons"] = *a.neurons;
  for (const auto& s : a.set) set_field(j, s);
  if (!a.set.empty() || a.population || a.neurons) source = a.config.empty() ? "--set" : a.config + " with --set";
  if (a.maze.size() == 1) {  // one maze: the paper's maze_file, with the same bytes and hash
    j.erase("maze");
    j["maze_file"] = a.maze.front();
  } else if (a.maze.size() > 1) {  // several: trained on all of them in every evaluation, the mean of each objective
    j.erase("maze");
    j.erase("maze_file");
    j["training_mazes"] = a.maze;
    j["mazes_per_evaluation"] = 0;
    j["maze_schedule"] = "fixed";
    j["aggregate"] = "mean";
  } else if (!a.maze_set.empty()) {  // a set split, sampled as the config says
    j.erase("maze");
    j.erase("maze_file");
    j["training_mazes"] = a.maze_set;
  }
  if (!j.contains("maze") && !j.contains("maze_file") && !j.contains("training_mazes")) {
    j["maze_file"] = default_maze("training");
  }
  auto config = evolution::config_from_json(j, source);
  if (config.training_mazes.empty()) {
    warn_if_unreachable(config.maze, config.maze_file.empty() ? source : config.maze_file, config.robot.radius,
                        "evolve");
  } else {
    for (std::size_t i = 0; i < config.training_mazes.size(); ++i) {
      warn_if_unreachable(config.training_mazes.mazes[i], config.training_mazes.sources[i], config.robot.radius,
                          "evolve");
    }
  }
  for (const auto& w : evolution::inapplicable_settings(config)) std::cerr << "evonav evolve: warning: " << w << "\n";
  return config;
}

int run(const Args& a) {
  const auto threads = limit_threads(a.threads);
  const bool resuming = !a.resume.empty();
  const std::string dir = resuming ? a.resume : a.out;
  if (resuming && !evolution::has_run(dir))
    throw InputError(fmt::format("{}: holds no run to resume (no config.json)", dir));
  const evolution::EvolutionConfig config = resuming ? evolution::load_run_config(dir) : new_config(a);

  ProgressLine line(::isatty(2) != 0, a.quiet);
  const auto t0 = std::chrono::steady_clock::now();
  int done_here = 0;
  evolution::RunHooks hooks;
  hooks.should_stop = [] { return stop_signal() != 0; };
  hooks.checkpoint_seconds = a.checkpoint_every;
  hooks.on_note = [](const std::string& note) { std::cerr << "evonav evolve: " << note << "\n"; };
  // The ETA is the rate of this process's work (the part of the run its generations made, by generations or by the
  // budget, whichever ends the run first) over the part left; from the second generation on, as the first includes
  // the start (a resume's replay, the mazes made).
  double first_fraction = 0.0;
  auto first_time = t0;
  hooks.on_generation = [&](const evolution::Evolution& evo, const evolution::Summary& s) {
    ++done_here;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - t0).count();
    const int total = evo.config().generations();
    const double fraction = evolution::run_fraction(evo.config(), s);
    if (done_here == 1) {
      first_fraction = fraction;
      first_time = now;
    }
    const double since = std::chrono::duration<double>(now - first_time).count();
    const std::string eta = fraction - first_fraction > 1e-12
                                ? clock_text(since / (fraction - first_fraction) * (1.0 - fraction))
                                : std::string("?");
    const double rate = static_cast<double>(evo.population().size()) * done_here / std::max(elapsed, 1e-9);
    const auto& c = evo.config();
    const std::string budget = c.budget_evaluations > 0
                                   ? fmt::format(" | {}/{} evaluations", s.evaluations, c.budget_evaluations)
                               : c.budget_episodes > 0 ? fmt::format(" | {}/{} episodes", s.episodes, c.budget_episodes)
                                                       : "";
    // A soop run on an objective besides F1 and F2 shows that objective's best, which is what it selects on.
    std::string selected;
    const auto extra = evolution::extra_objectives(c);
    if (c.mode == evolution::Mode::soop && extra.size() == 1 && !s.best_extra.empty())
      selected = fmt::format(" {} {:.3f}", extra.front(), s.best_extra.front());
    line.show(fmt::format("{} gen {}/{} phase {} | best{} F1 {:.3f} F2 {:.3f} S {:.3f} | {:.0f} eval/s{} | ETA {}",
                          c.case_name(), s.generation, total, s.phase, selected, s.best_f1, s.best_f2, s.s_measure,
                          rate, budget, eta));
  };
  install_stop_signals();
  const bool complete = resuming ? evolution::resume_run(dir, hooks) : evolution::start_run(dir, config, hooks);
  line.done();
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!complete) {
    std::cerr << fmt::format(
        "evonav evolve: stopped by {} after a finished generation; {} keeps every finished "
        "generation.\nResume with: evonav evolve --resume {}\n",
        stop_signal_name(), dir, dir);
    return stop_exit_code();
  }
  if (!config.validation_mazes.empty() || (resuming && fs::exists(fs::path(dir) / "validation.csv"))) {
    draw_gap(dir);
  }
  if (fs::exists(fs::path(dir) / "archive-map.csv")) draw_archive(dir, config.search.choice("behaviour"));
  if (fs::exists(fs::path(dir) / "curriculum.csv")) draw_curriculum(dir);
  if (fs::exists(fs::path(dir) / "restarts.csv")) draw_restarts(dir);
  if (!a.quiet) {
    std::cerr << fmt::format("evonav evolve: {} complete ({} generations in this session, {:.1f} s); results in {}/\n",
                             config.case_name(), done_here, elapsed, dir);
  }
  return 0;
}

}  // namespace

void add_evolve_command(CLI::App& app, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("evolve", "Evolve controllers with the paper's procedure into a run folder");
  cmd->add_option("--controller", a->controller, "controller kind: cpnc, ffnc, ... (default cpnc)");
  cmd->add_option("--mode", a->mode, "moop, soop-f1, soop-f2 or soop (the one objective of `objectives`) (default moop)");
  cmd->add_option("--seed", a->seed, "run seed (default 1)");
  cmd->add_option("--out", a->out, "run folder to create");
  cmd->add_option("--generations", a->generations,
                  "phase-1 + phase-2 generations, e.g. 50+250 (default); a single N: N phase-2 generations, phase 1 "
                  "as configured");
  cmd->add_option("--population", a->population, "population size (the config's population)");
  cmd->add_option("--neurons", a->neurons, "Kohonen / hidden neurons (the config's params.neurons)");
  cmd->add_option("--set", a->set,
                  "KEY=VALUE: any config field by dotted path, e.g. --set robot.ir_range=4 --set params.alpha0=0.3 "
                  "(repeatable; after --config and the other flags)");
  cmd->add_option("--threads", a->threads, "worker threads (default 0 = all cores)");
  cmd->add_option("--config", a->config, "config file (JSON; see `evonav config defaults`); flags override it");
  cmd->add_option("--preset", a->preset,
                  "generalist: start from the generalist experiment's run (CMA-ES on progress over fresh Study III "
                  "mazes, 3x10^5 episodes, from the kind's bundled imitation of wall_follow for ffnc, elman and "
                  "cpnc); --config and the flags override it (--set initial_genome=null starts cold)");
  cmd->add_option("--maze", a->maze,
                  "maze file (default mazes/training.json); repeat it to train on several mazes at once (every one in "
                  "each evaluation, objectives averaged)");
  cmd->add_option("--maze-set", a->maze_set,
                  "train on the mazes of a set split, SETFILE:SPLIT (the config's training_mazes; sampled by "
                  "mazes_per_evaluation and maze_schedule)");
  cmd->add_option("--resume", a->resume, "continue the interrupted run in this folder");
  cmd->add_option("--checkpoint-every", a->checkpoint_every,
                  "seconds between checkpoints (0: every generation); a kill loses at most this much work, which "
                  "the resume replays to the same bytes")
      ->capture_default_str();
  cmd->add_flag("--quiet", a->quiet, "no progress line and no final summary");
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
