// `evonav test`: the generalisation test of genome files in mazes, each genome under the environment
// it was evolved in (its genome file's robot and episode readings) unless --robot or --config say otherwise.
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/study/trials.hpp"
#include "io/files.hpp"
#include "render/figure.hpp"
#include "tools/cli_common.hpp"
#include "tools/mpi.hpp"
#include "tools/renderer.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <memory>

namespace evonav::tools {

namespace {

namespace fs = std::filesystem;

struct Args {
  std::vector<std::string> genomes, mazes;
  std::string pose, learn = "none", robot, config, training_maze, out;
  int start = -1, threads = 0;
  long long steps = 500;
  bool figures = false, quiet = false;
};

void check(const Args& a) {
  if (a.steps < 1 || a.steps > 1'000'000) throw InputError(fmt::format("--steps {}: allowed 1..1000000", a.steps));
  if (a.start >= 0 && !a.pose.empty()) throw InputError("give at most one of --start and --pose");
  if (a.start < -1) throw InputError(fmt::format("--start {}: allowed 0 or more", a.start));
  if (!a.pose.empty()) parse_pose(a.pose, "--pose");
  if (!a.robot.empty() && !a.config.empty()) throw InputError("give at most one of --robot and --config");
  if (a.threads < 0 || a.threads > 1024) throw InputError(fmt::format("--threads {}: allowed 0..1024", a.threads));
  option_choice(evolution::kTestLearnNames, a.learn, "--learn");
  if (fs::exists(a.out) && !fs::is_directory(a.out))
    throw InputError(fmt::format("--out {}: exists and is not a folder", a.out));
}

std::string stem(const std::string& file) { return fs::path(file).stem().string(); }

// One path figure per trial under OUT/figures; false when a signal stopped the drawing (the figures drawn are kept).
bool draw_trial_figures(const Args& a, const std::vector<study::TrialGenome>& genomes,
                        const std::vector<study::TrialMaze>& mazes, const std::vector<study::Trial>& trials,
                        const study::TrialOptions& options) {
  io::make_own_folder((fs::path(a.out) / "figures").string());
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (stop_signal() != 0) return false;
    const auto& t = trials[i];
    const auto& g = genomes[t.genome];
    render::PathSpec p;
    p.label = g.genome.origin && !g.genome.origin->case_name.empty() ? g.genome.origin->case_name : g.genome.kind;
    p.episode = t.episode;
    render::FigureOptions fo;
    fo.robot_radius = study::trial_environment(g.genome, options).robot.radius;
    fo.title = fmt::format("{} in {} from start {}", g.file, mazes[t.maze].file, t.start);
    fo.caption = fmt::format("F1 {:.3f}  F2 {:.3f}  {} steps  end {}", t.episode.f1, t.episode.f2, t.episode.steps,
                             engine::to_string(t.episode.end));
    const auto name = fmt::format("{:04}-{}-{}-{}.png", i, stem(g.file), stem(mazes[t.maze].file), t.start);
    draw_paths(mazes[t.maze].maze, {p}, fo, (fs::path(a.out) / "figures" / name).string());
  }
  return true;
}

int run(const Args& a) {
  const auto threads = limit_threads(a.threads);
  study::TrialOptions options;
  options.steps = static_cast<int>(a.steps);
  options.learn = option_choice(evolution::kTestLearnNames, a.learn, "--learn");
  options.record = a.figures;
  if (!a.robot.empty()) options.robot = load_robot(a.robot);
  if (!a.config.empty()) {
    options.environment =
        evolution::environment_of(evolution::config_from_json(io::read_json_file(a.config), a.config));
  }
  if (!a.training_maze.empty())
    options.training_maze =
        mazes::load_maze(a.training_maze, (options.robot ? *options.robot : engine::RobotSpec{}).radius);
  std::vector<study::TrialGenome> genomes;
  for (const auto& p : a.genomes) {
    for (auto& g : study::collect_trial_genomes(p)) genomes.push_back(std::move(g));
  }
  // Mazes are checked for the largest robot of the genomes tested in them.
  double radius = 0.0;
  for (const auto& g : genomes) radius = std::max(radius, study::trial_environment(g.genome, options).robot.radius);
  std::vector<study::TrialMaze> mazes;
  for (const auto& f : a.mazes) {
    study::TrialMaze m{f, mazes::load_maze(f, radius), {}, std::nullopt};
    warn_if_unreachable(m.maze, f, radius, "test");
    if (a.start >= 0) m.starts = {a.start};
    if (!a.pose.empty()) {
      engine::RobotSpec r;
      r.radius = radius;
      m.pose = choose_start(m.maze, r, -1, a.pose);
    }
    mazes.push_back(std::move(m));
  }
  const auto lock = lock_out(a.out, "test");  // removes OUT again if it made it and nothing was written
  ProgressLine line(::isatty(2) != 0, a.quiet);
  install_stop_signals();
  options.should_stop = [] { return stop_signal() != 0; };
  spread_over_cluster(options, a.threads);  // under mpirun
  options.on_progress = [&](int done, int total) {
    if (done % 16 == 0 || done == total) line.show(fmt::format("[test] trials {}/{}", done, total));
  };
  std::vector<study::Trial> trials;
  try {
    trials = study::run_trials(genomes, mazes, options);
  } catch (const study::Interrupted&) {
    line.done();
    std::cerr << "evonav test: interrupted; nothing was written. Run the same command to test again.\n";
    return stop_exit_code();
  }
  line.done();
  fs::create_directories(a.out);
  const auto rows = study::reach_summary(genomes, mazes, trials);
  if (a.figures && !draw_trial_figures(a, genomes, mazes, trials, options)) {
    std::cerr << "evonav test: interrupted while drawing; the figures drawn so far are kept.\n";
    return stop_exit_code();
  }
  write_file_atomic((fs::path(a.out) / "trials.csv").string(), study::trials_csv(genomes, mazes, trials));
  write_file_atomic((fs::path(a.out) / "summary.csv").string(), study::reach_csv(rows));
  write_file_atomic(
      (fs::path(a.out) / "summary.md").string(),
      fmt::format("# evonav test: reach per case and maze\n\n{} genomes, {} mazes, {} trials, {} steps, "
                  "learning before the test: {}.\n\n{}",
                  genomes.size(), mazes.size(), trials.size(), a.steps, a.learn, study::reach_markdown(rows)));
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
                  "genome file, folder of genome files (recursive), or experiment folder (its tested controllers); "
                  "repeatable")
      ->required();
  cmd->add_option("--maze", a->mazes, "maze file; repeatable (e.g. mazes/testing.json mazes/suite/*.json)")->required();
  cmd->add_option("--start", a->start, "test from this start index of every maze only (default: every start)");
  cmd->add_option("--pose", a->pose, "test from this pose X,Y,HEADING_DEG instead of the mazes' starts");
  cmd->add_option("--steps", a->steps, "step budget of a trial (SPEC 4: 500)")->capture_default_str();
  cmd->add_option("--learn", a->learn,
                  "learning before the frozen test (A26): none, training (an Interact #a in the genome's training "
                  "maze) or testing (an Interact #a in the test maze)")
      ->capture_default_str();
  cmd->add_option("--training-maze", a->training_maze,
                  "training maze for --learn training (default: the one each genome file names)");
  cmd->add_option("--robot", a->robot, "robot spec file: overrides the robot each genome was evolved with");
  cmd->add_option("--config", a->config,
                  "run config file: its robot and episode readings override the genomes' own environments");
  cmd->add_flag("--figures", a->figures, "draw one path figure per trial under OUT/figures");
  cmd->add_option("--threads", a->threads, "worker threads (0: all cores)")->capture_default_str();
  cmd->add_flag("--quiet", a->quiet, "no progress line");
  cmd->add_option("--out", a->out, "folder for trials.csv, summary.csv and summary.md")->required();
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
