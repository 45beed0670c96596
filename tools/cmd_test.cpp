// `evonav test`: the generalisation test of genome files in mazes, each genome under the environment
// it was evolved in (its genome file's robot and episode readings) unless --robot or --config say otherwise.
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/training.hpp"
#include "io/files.hpp"
#include "io/sha256.hpp"
#include "mazes/cspace.hpp"
#include "mazes/maze_set.hpp"
#include "render/charts.hpp"
#include "render/figure.hpp"
#include "study/episode_views.hpp"
#include "study/mpi/wire.hpp"
#include "tools/cli_common.hpp"
#include "tools/mpi.hpp"
#include "tools/noise_options.hpp"
#include "tools/renderer.hpp"
#include "tools/test_charts.hpp"
#include "trials/trials.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

namespace evonav::tools {

namespace {

namespace fs = std::filesystem;

struct Args {
  std::vector<std::string> genomes, baselines, mazes, maze_sets;
  std::string pose, learn = "none", robot, config, training_maze, out, noise, noise_sweep, size = "720x400";
  std::uint64_t seed = 1;
  int start = -1, threads = 0, figures_max = 24, frame_every = 1;
  long long viewer_steps = 0;
  double fps = 10.0;
  bool animate = false, panel = true;
  long long steps = 500;
  bool figures = false, quiet = false, ood = false;
};

// Trials per block of work kept on disk (OUT/.partial), so that an interrupted test goes on where it stopped: about
// a fiftieth of the test, from 256 to 4096 trials.
std::size_t block_size(std::size_t total) { return std::clamp<std::size_t>(total / 50, 256, 4096); }

void check(const Args& a) {
  if (a.steps < 1 || a.steps > 1'000'000) throw InputError(fmt::format("--steps {}: allowed 1..1000000", a.steps));
  if (a.start >= 0 && !a.pose.empty()) throw InputError("give at most one of --start and --pose");
  if (a.start < -1) throw InputError(fmt::format("--start {}: allowed 0 or more", a.start));
  if (!a.pose.empty()) parse_pose(a.pose, "--pose");
  if (!a.robot.empty() && !a.config.empty()) throw InputError("give at most one of --robot and --config");
  if (a.threads < 0 || a.threads > 1024) throw InputError(fmt::format("--threads {}: allowed 0..1024", a.threads));
  if (a.genomes.empty() && a.baselines.empty()) throw InputError("give --genomes or --baseline NAME (or both)");
  if (a.mazes.empty() && a.maze_sets.empty())
    throw InputError("give --maze FILE or --maze-set SETFILE:SPLIT (or both)");
  if (a.animate && !a.figures) throw InputError("--animate goes with --figures (it animates the figured trials)");
  if (a.animate) animation_options(a.size, a.frame_every, a.fps, a.panel);
  if (a.viewer_steps < 0 || a.viewer_steps > 10'000'000)
    throw InputError(fmt::format("--viewer-steps {}: allowed 0..10000000", a.viewer_steps));
  if (a.figures_max < 0 || a.figures_max > 100000)
    throw InputError(fmt::format("--figures-max {}: allowed 0..100000", a.figures_max));
  for (const auto& s : a.maze_sets) mazes::parse_set_spec(s, "--maze-set");
  option_choice(evolution::kTestLearnNames, a.learn, "--learn");
  if (!a.noise.empty()) parse_noise(a.noise);
  if (!a.noise_sweep.empty()) parse_sweep(a.noise_sweep);
  if (fs::exists(a.out) && !fs::is_directory(a.out))
    throw InputError(fmt::format("--out {}: exists and is not a folder", a.out));
}

std::string stem(const std::string& file) { return fs::path(file).stem().string(); }

// One path figure per trial under OUT/figures; false when a signal stopped the drawing (the figures drawn are kept).
bool draw_trial_figures(const Args& a, const std::vector<trials::TrialGenome>& genomes,
                        const std::vector<trials::TrialMaze>& mazes, const std::vector<trials::Trial>& trials,
                        const trials::TrialOptions& options) {
  io::make_own_folder((fs::path(a.out) / "figures").string());
  const auto animation =
      a.animate ? animation_options(a.size, a.frame_every, a.fps, a.panel) : render::AnimationOptions{};
  for (std::size_t i = 0; i < trials.size() && i < static_cast<std::size_t>(a.figures_max); ++i) {
    if (stop_signal() != 0) return false;
    const auto& t = trials[i];
    const auto& g = genomes[t.genome];
    render::PathSpec p;
    p.label = g.genome.origin && !g.genome.origin->case_name.empty() ? g.genome.origin->case_name : g.genome.kind;
    p.episode = t.episode;
    render::FigureOptions fo;
    fo.robot_radius = trials::trial_environment(g.genome, options).robot.radius;
    fo.title = fmt::format("{} in {} from start {}", g.file, mazes[t.maze].file, t.start);
    fo.caption = fmt::format("F1 {:.3f}  F2 {:.3f}  {} steps  end {}", t.episode.f1, t.episode.f2, t.episode.steps,
                             engine::to_string(t.episode.end));
    const auto name = fmt::format("{:04}-{}-{}-{}", i, stem(g.file), stem(mazes[t.maze].file), t.start);
    draw_paths(mazes[t.maze].maze, {p}, fo, (fs::path(a.out) / "figures" / (name + ".png")).string());
    if (a.animate) {
      const render::AnimationSpec spec{
          t.episode, trials::trial_environment(g.genome, options).robot, options.steps,
          fmt::format("{} - {} from start {}", p.label, stem(mazes[t.maze].file), t.start)};
      if (!draw_animation(mazes[t.maze].maze, spec, animation,
                          (fs::path(a.out) / "figures" / (name + ".gif")).string()))
        return false;
    }
  }
  return true;
}

// The mazes of --maze and --maze-set, for a robot of `radius`. With a maze set, or when a maze records its measures,
// every maze carries its measures (computed here for files without them), for the difficulty columns and summaries.
std::vector<trials::TrialMaze> test_mazes(const Args& a, double radius) {
  std::vector<trials::TrialMaze> mazes;
  const auto add = [&](const std::string& label, mazes::Maze maze) {
    trials::TrialMaze m{label, std::move(maze), {}, std::nullopt};
    if (a.start >= 0) m.starts = {a.start};
    if (!a.pose.empty()) {
      engine::RobotSpec r;
      r.radius = radius;
      m.pose = choose_start(m.maze, r, -1, a.pose);
    }
    mazes.push_back(std::move(m));
  };
  for (const auto& f : a.mazes) {
    auto m = mazes::load_maze(f, radius);
    warn_if_unreachable(m, f, radius, "test");
    add(f, std::move(m));
  }
  for (const auto& spec : a.maze_sets) {
    auto set = study::load_set_split(spec, radius, "--maze-set");
    for (std::size_t i = 0; i < set.mazes.size(); ++i) add(set.labels[i], std::move(set.mazes[i]));
  }
  const bool measured = !a.maze_sets.empty() || a.ood ||
                        std::any_of(mazes.begin(), mazes.end(), [](const auto& m) { return m.maze.measures; });
  if (measured) {
    mazes::CheckOptions o;
    o.radius = radius;
    for (auto& m : mazes) {
      if (!m.maze.measures || m.maze.measures->radius != radius)
        m.maze.measures = mazes::measures_of(mazes::check_maze(m.maze, o), radius);
    }
  }
  return mazes;
}

// Every trial, in blocks kept under OUT/.partial/PART until the test is done (PART empty: the test's own; "sweep-K":
// level K of a sweep): a block already there (of the same inputs) is read back instead of run again. Throws
// trials::Interrupted when a signal stopped it.
std::vector<trials::Trial> run_kept(const Args& a, const std::vector<trials::TrialGenome>& genomes,
                                    const std::vector<trials::TrialMaze>& mazes, trials::TrialOptions options,
                                    ProgressLine& line, const std::string& part = "") {
  const std::size_t total = trials::trial_count(genomes, mazes);
  if (options.run_units) return trials::run_trials(genomes, mazes, options);  // under mpirun: one job, not kept
  const auto dir = part.empty() ? fs::path(a.out) / ".partial" : fs::path(a.out) / ".partial" / part;
  const std::string key = io::sha256_hex(study::trial_job_message(genomes, mazes, options, 0));
  if (fs::exists(dir) && (!fs::exists(dir / "key") || io::read_text_file((dir / "key").string()) != key)) {
    for (const auto& e : fs::directory_iterator(dir)) {
      if (!e.is_directory()) fs::remove(e.path());  // a sweep's levels below stay: their keys are their own
    }
    std::cerr << "evonav test: " << dir.string() << " held trials of other inputs; they were discarded\n";
  }
  fs::create_directories(dir);
  write_file_atomic((dir / "key").string(), key);
  std::vector<trials::Trial> trials;
  std::size_t kept = 0;
  const std::size_t size = block_size(total);
  for (std::size_t first = 0; first < total; first += size) {
    const auto file = dir / fmt::format("block-{:09}.json", first);
    std::vector<trials::Trial> block;
    if (fs::exists(file)) {
      block = study::trials_of(io::read_json_file(file.string()));
      kept += block.size();
    } else {
      options.first = first;
      options.count = std::min(size, total - first);
      options.on_progress = [&, first](int done, int) {
        if (done % 64 == 0) line.show(fmt::format("[test] trials {}/{}", first + done, total));
      };
      block = trials::run_trials(genomes, mazes, options);
      write_file_atomic(file.string(), study::trials_message(first, block), io::Durability::no_fsync);
    }
    trials.insert(trials.end(), std::make_move_iterator(block.begin()), std::make_move_iterator(block.end()));
    line.show(fmt::format("[test] trials {}/{}", trials.size(), total));
  }
  if (kept > 0 && !a.quiet) std::cerr << fmt::format("evonav test: {} trials read back from an earlier run\n", kept);
  return trials;
}

// Reach against a value of each trial per kind (8 bins of equal count).
void draw_reach_by(const Args& a, const std::vector<trials::TrialGenome>& genomes,
                   const std::vector<trials::Trial>& trials, const std::vector<double>& values, const std::string& name,
                   const std::string& column, const std::string& xlabel) {
  draw_bands(a.out, name, "Reach share against " + xlabel + " (95% Wilson bands, 8 bins of equal count)",
             xlabel + ", median of each bin", trials::reach_by_value(genomes, trials, values, column));
}

// trials.csv, summary.csv and summary.md (grouped by family and difficulty when the mazes carry their measures) and
// the figures of reach against the shortest path and the OOD measure.
void write_results(const Args& a, const std::vector<trials::TrialGenome>& genomes,
                   const std::vector<trials::TrialMaze>& mazes, const std::vector<trials::Trial>& trials) {
  const bool measured = std::any_of(mazes.begin(), mazes.end(), [](const auto& m) { return m.maze.measures; });
  const auto rows = trials::reach_summary(genomes, mazes, trials);
  std::string md = fmt::format(
      "# evonav test: reach per case and maze\n\n{} genomes, {} mazes, {} trials, {} steps, learning before the test: "
      "{}.{}\n\n",
      genomes.size(), mazes.size(), trials.size(), a.steps, a.learn,
      a.figures ? fmt::format(" Path figures of the first {} trials in figures/.",
                              std::min<std::size_t>(trials.size(), a.figures_max))
                : "");
  md += trials::training_note(mazes, trials);
  if (measured) {
    const auto groups = trials::grouped_reach(genomes, mazes, trials);
    write_file_atomic((fs::path(a.out) / "summary.csv").string(), trials::grouped_csv(groups));
    std::vector<double> path, far;
    for (const auto& t : trials) {
      path.push_back(mazes[t.maze].maze.measures->shortest_path_cm);
      far.push_back(t.ood ? t.ood->median : 0.0);
    }
    draw_reach_by(a, genomes, trials, path, "reach-vs-path", "path_cm", "the shortest path to the target (cm)");
    md += trials::grouped_markdown(groups) + "![reach against the shortest path](figures/reach-vs-path.png)\n\n";
    if (a.ood) {
      draw_reach_by(a, genomes, trials, far, "reach-vs-ood", "ood_median",
                    "the median distance of the inputs from the training ones");
      md += "![reach against the OOD measure](figures/reach-vs-ood.png)\n\n";
    }
    if (mazes.size() <= 20) md += "## By maze\n\n" + trials::reach_markdown(rows);
  } else {
    write_file_atomic((fs::path(a.out) / "summary.csv").string(), trials::reach_csv(rows));
    md += trials::reach_markdown(rows);
  }
  // A case of several runs (two seeds of one cpnc-moop, say) gets a table by run as well.
  const auto by_run = trials::reach_by_run(genomes, trials);
  if (trials::cases_span_runs(by_run)) {
    write_file_atomic((fs::path(a.out) / "summary-runs.csv").string(), trials::run_reach_csv(by_run));
    md += "\n## By run\n\nEvery maze together, per case and run (a genome's run and seed, from its origin).\n\n" +
          trials::run_reach_markdown(by_run);
  }
  write_file_atomic((fs::path(a.out) / "trials.csv").string(), trials::trials_csv(genomes, mazes, trials));
  write_file_atomic((fs::path(a.out) / "summary.md").string(), md);
}

// --noise-sweep: the trials again at every level of one channel; sweep.csv (channel, sigma, kind, trials, reached,
// share, Wilson interval) and figures/reach-vs-noise.png. Returns the markdown section, or nullopt when stopped.
std::optional<std::string> run_sweep(const Args& a, const std::vector<trials::TrialGenome>& genomes,
                                     const std::vector<trials::TrialMaze>& mazes, const trials::TrialOptions& options,
                                     ProgressLine& line) {
  const auto sweep = parse_sweep(a.noise_sweep);
  std::string csv = "channel,sigma,kind,trials,reached,share,wilson_low,wilson_high\n";
  std::map<std::string, std::string> by_kind;  // kind -> its series CSV
  std::string md = fmt::format(
      "## Reach against {} noise\n\n| sigma | kind | trials | reached | share [95% Wilson] |\n"
      "|---|---|---|---|---|\n",
      sweep.channel);
  for (std::size_t k = 0; k < sweep.levels.size(); ++k) {
    trials::TrialOptions level = options;
    auto noise = options.noise.value_or(engine::RobotNoise{});
    const double sigma = sweep.levels[k];
    *noise_channel(noise, sweep.channel) = sigma;
    level.noise = noise;
    std::vector<trials::Trial> trials;
    try {
      trials = run_kept(a, genomes, mazes, level, line, fmt::format("sweep-{}", k));
    } catch (const trials::Interrupted&) {
      return std::nullopt;
    }
    for (const auto& [kind, tr] : trials::reach_by_kind(genomes, trials)) {
      const auto [n, r] = tr;
      const auto [lo, hi] = trials::wilson_interval(r, n);
      const double share = n > 0 ? static_cast<double>(r) / n : 0.0;
      csv += fmt::format("{},{},{},{},{},{},{},{}\n", sweep.channel, io::number(sigma), kind, n, r, io::number(share),
                         io::number(lo), io::number(hi));
      auto& series = by_kind[kind];
      if (series.empty()) series = "sigma,share,wilson_low,wilson_high\n";
      series += fmt::format("{},{},{},{}\n", io::number(sigma), io::number(share), io::number(lo), io::number(hi));
      md += fmt::format("| {} | {} | {} | {} | {:.3f} [{:.3f}, {:.3f}] |\n", io::number(sigma), kind, n, r, share, lo,
                        hi);
    }
  }
  write_file_atomic((fs::path(a.out) / "sweep.csv").string(), csv);
  draw_bands(a.out, "reach-vs-noise", fmt::format("Reach share against {} noise (95% Wilson bands)", sweep.channel),
             sweep.channel + " noise", {by_kind.begin(), by_kind.end()});
  return md + "\n![reach against the noise](figures/reach-vs-noise.png)\n";
}

// The trial options of the flags: steps, learning, noise, and the robot, config and training maze they name.
trials::TrialOptions trial_options(const Args& a) {
  trials::TrialOptions options;
  options.steps = static_cast<int>(a.steps);
  options.learn = option_choice(evolution::kTestLearnNames, a.learn, "--learn");
  options.ood = a.ood;
  options.seed = a.seed;
  if (!a.noise.empty()) options.noise = parse_noise(a.noise);
  if (!a.robot.empty()) options.robot = load_robot(a.robot);
  if (!a.config.empty()) options.environment = evolution::environment_of(evolution::config_from_file(a.config));
  if (!a.training_maze.empty()) {
    options.training_maze =
        mazes::load_maze_ref(a.training_maze, (options.robot ? *options.robot : engine::RobotSpec{}).radius);
  }
  return options;
}

// The first --figures-max trials again with their trajectories, drawn; false when a signal stopped the drawing.
bool redraw_figures(const Args& a, const std::vector<trials::TrialGenome>& genomes,
                    const std::vector<trials::TrialMaze>& mazes, std::size_t trials,
                    const trials::TrialOptions& options) {
  trials::TrialOptions drawn = options;
  drawn.record = true;
  drawn.first = 0;
  drawn.count = std::min(trials, static_cast<std::size_t>(a.figures_max));
  drawn.on_progress = nullptr;
  drawn.run_units = nullptr;
  return draw_trial_figures(a, genomes, mazes, trials::run_trials(genomes, mazes, drawn), options);
}

int run(const Args& a) {
  const auto threads = limit_threads(a.threads);
  trials::TrialOptions options = trial_options(a);
  std::vector<trials::TrialGenome> genomes;
  for (const auto& p : a.genomes) {
    for (auto& g : trials::collect_trial_genomes(p)) genomes.push_back(std::move(g));
  }
  for (auto& g : trials::baseline_trial_genomes(a.baselines)) genomes.push_back(std::move(g));
  // Mazes are checked for the largest robot of the genomes tested in them.
  double radius = 0.0;
  for (const auto& g : genomes) radius = std::max(radius, trials::trial_environment(g.genome, options).robot.radius);
  const auto mazes = test_mazes(a, radius);
  trials::check_distinct(mazes);
  trials::check_distinct(genomes);
  trials::load_training_mazes(genomes, options);  // every input read before OUT is made
  const auto trained = trials::training_overlap(genomes, mazes);
  for (const auto& w : trials::training_warnings(genomes, mazes, trained))
    std::cerr << "evonav test: warning: " << w << "\n";
  const auto lock = lock_out(a.out, "test");  // removes OUT again if it made it and nothing was written
  ProgressLine line(::isatty(2) != 0, a.quiet);
  install_stop_signals();
  options.should_stop = [] { return stop_signal() != 0; };
  spread_over_cluster(options, a.threads);  // under mpirun
  std::vector<trials::Trial> trials;
  try {
    trials = run_kept(a, genomes, mazes, options, line);
  } catch (const trials::Interrupted&) {
    line.done();
    std::cerr << "evonav test: interrupted; the finished blocks of trials are kept in " << a.out
              << "/.partial. Run the same command to go on.\n";
    return stop_exit_code();
  }
  line.done();
  for (auto& t : trials) t.training_maze = trained[t.genome][t.maze];
  fs::create_directories(a.out);
  if (a.figures && !redraw_figures(a, genomes, mazes, trials.size(), options)) {
    std::cerr << "evonav test: interrupted while drawing; the figures drawn so far are kept.\n";
    return stop_exit_code();
  }
  write_results(a, genomes, mazes, trials);
  if (!a.noise_sweep.empty()) {
    const auto md = run_sweep(a, genomes, mazes, options, line);
    line.done();
    if (!md) {
      std::cerr << "evonav test: interrupted in the noise sweep; its finished blocks are kept in " << a.out
                << "/.partial. Run the same command to go on.\n";
      return stop_exit_code();
    }
    const auto summary = (fs::path(a.out) / "summary.md").string();
    write_file_atomic(summary, io::read_text_file(summary) + "\n" + *md);
  }
  const auto viewer = study::trial_viewer(genomes, mazes, options, static_cast<std::size_t>(a.viewer_steps));
  study::write_report_html(a.out, io::read_text_file((fs::path(a.out) / "summary.md").string()), "evonav test", viewer);
  if (!a.quiet && viewer.episodes.size() < trials.size()) {
    std::cerr << fmt::format("evonav test: report.html replays {} of the {} trials (--viewer-steps takes more)\n",
                             viewer.episodes.size(), trials.size());
  }
  fs::remove_all(fs::path(a.out) / ".partial");
  int reached = 0;
  for (const auto& t : trials) reached += t.reached() ? 1 : 0;
  if (!a.quiet) {
    std::cerr << fmt::format("evonav test: {} trials, {} reached the target; {}/summary.md\n", trials.size(), reached,
                             a.out);
  }
  return 0;
}

}  // namespace

void add_test_command(CLI::App& app, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("test", "Generalisation test: run genomes in mazes and count who reaches the target");
  cmd->add_option("--genomes", a->genomes,
                  "genome file; population.json or front.json (every member); run folder (its front for MOOP, "
                  "best_f1/best_f2 for SOOP); experiment folder (its tested controllers); or a folder of these "
                  "(recursive); repeatable");
  cmd->add_option("--baseline", a->baselines,
                  "a hand-designed baseline at its built-in parameters, tested beside the genomes (or alone): "
                  "wall_follow or bug; repeatable");
  cmd->add_option("--maze", a->mazes, "maze file; repeatable (e.g. mazes/testing.json mazes/suite/*.json)");
  cmd->add_option("--maze-set", a->maze_sets,
                  "the mazes of one split of a maze set, SETFILE:SPLIT (e.g. sets/grid.json:test); repeatable");
  cmd->add_option("--start", a->start, "test from this start index of every maze only (default: every start)");
  cmd->add_option("--pose", a->pose, "test from this pose X,Y,HEADING_DEG instead of the mazes' starts");
  cmd->add_option("--steps", a->steps, "step budget of a trial (SPEC 4: 500)")->capture_default_str();
  cmd->add_option("--learn", a->learn,
                  "learning before the frozen test (A26): none, training (an Interact #a in the genome's training "
                  "maze) or testing (an Interact #a in the test maze)")
      ->capture_default_str();
  cmd->add_option("--training-maze", a->training_maze,
                  "training maze for --learn training and --ood, a file or SETFILE:SPLIT#LABEL (default: each "
                  "genome's own)");
  cmd->add_option("--robot", a->robot, "robot spec file: overrides the robot each genome was evolved with");
  cmd->add_option("--config", a->config,
                  "run config file: its robot and episode readings override the genomes' own environments");
  cmd->add_flag("--figures", a->figures, "draw path figures of the first trials under OUT/figures (see --figures-max)");
  cmd->add_option("--figures-max", a->figures_max, "most path figures --figures draws")->capture_default_str();
  cmd->add_flag("--animate", a->animate, "with --figures: an animated GIF of each figured trial beside its PNG");
  add_animation_options(cmd, a->frame_every, a->fps, a->size, a->panel);
  cmd->add_flag("--ood", a->ood,
                "measure how far each trial's inputs lie from the genome's training inputs (ood_median, ood_p90, "
                "qe_ratio columns; needs each genome's training maze)");
  cmd->add_option("--noise", a->noise,
                  "test under this noise instead of each genome's own: CHANNEL=SIGMA,... (ir, target, wheel, dropout; "
                  "unnamed channels 0) or 'none', e.g. ir=0.02,target=0.02,wheel=0.05,dropout=0.01");
  cmd->add_option("--noise-sweep", a->noise_sweep,
                  "test again at N levels of one channel, CHANNEL=LO:HI:N (e.g. ir=0:0.1:5): sweep.csv and "
                  "figures/reach-vs-noise.png");
  cmd->add_option("--seed", a->seed, "seed of the trials' noise streams")->capture_default_str();
  cmd->add_option("--viewer-steps", a->viewer_steps,
                  "trajectory steps report.html replays, about 60 bytes each in report-data.js (0: the default "
                  "30000, under 2 MB; at most 600 trials)")
      ->capture_default_str();
  cmd->add_option("--threads", a->threads, "worker threads (0: all cores)")->capture_default_str();
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  cmd->add_option("--out", a->out, "folder for trials.csv, summary.csv and summary.md")->required();
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
