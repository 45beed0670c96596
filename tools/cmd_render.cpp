// `evonav render`: run episodes of genome files and draw their paths.
#include "engine/episode.hpp"
#include "engine/sensors.hpp"
#include "evolution/config_file.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/training.hpp"
#include "render/figure.hpp"
#include "tools/cli_common.hpp"
#include "tools/renderer.hpp"

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <numbers>
#include <optional>

namespace evonav::tools {

namespace {

std::string describe(const evolution::Genome& g) {
  if (g.origin && !g.origin->case_name.empty()) return g.origin->case_name;
  return g.kind;
}

struct Args {
  std::string maze, pose, out, colour = "time", title, robot, test_learn, training_maze, animate, size = "720x400";
  std::vector<std::string> genomes, labels;
  int start = -1, every = 10, frame_every = 1;
  double fps = 10.0;
  bool panel = true;
  std::optional<long long> steps;  // default: each genome's recorded step budget (200 without one)
  std::uint64_t noise_seed = 0;
  double scale = 10.0;
  bool learn = false, rays = false, until_touch = false;
};

void check(const Args& a) {
  if (a.colour != "time" && a.colour != "class") {
    throw InputError(fmt::format("--colour {}: allowed time, class", a.colour));
  }
  if (!(a.scale >= 1.0 && a.scale <= 40.0)) throw InputError(fmt::format("--scale {}: allowed 1..40 px/cm", a.scale));
  if (a.every < 0 || a.every > 100000) throw InputError(fmt::format("--every {}: allowed 0..100000", a.every));
  if (a.steps && (*a.steps < 1 || *a.steps > 1'000'000))
    throw InputError(fmt::format("--steps {}: allowed 1..1000000", *a.steps));
  if (!a.labels.empty() && a.labels.size() != a.genomes.size()) {
    throw InputError(fmt::format("--label given {} times for {} --genome files", a.labels.size(), a.genomes.size()));
  }
  if (a.out.empty() && a.animate.empty()) throw InputError("give --out PNG, --animate GIF|MP4, or both");
  if (!a.animate.empty()) {
    if (a.genomes.size() > 1) {
      throw InputError(fmt::format("--animate draws one episode: give one --genome (given {})", a.genomes.size()));
    }
    animation_options(a.size, a.frame_every, a.fps, a.panel);
  }
  if (!a.test_learn.empty()) {
    if (a.learn) throw InputError("give at most one of --learn and --test-learn");
    option_choice(evolution::kTestLearnNames, a.test_learn, "--test-learn");
  }
}

// The recorded episode of genome `i` from `start`, as a path of the figure (the colours of a figure of `count`).
render::PathSpec path_of(const Args& a, std::size_t i, std::size_t count, const evolution::Genome& g,
                         const engine::RobotSpec& grobot, const mazes::Maze& maze, const engine::Pose& start,
                         const mazes::Maze& training, const std::optional<evolution::TestLearn>& test_learn) {
  engine::EpisodeOptions options =
      g.environment ? engine::EpisodeOptions(g.environment->episode) : engine::EpisodeOptions{};
  if (a.steps) options.max_steps = static_cast<int>(*a.steps);  // else the budget the genome was evolved with
  options.stop_on_touch = a.until_touch;
  options.record = true;
  options.noise_seed = a.noise_seed;  // used only by a robot with noise
  const engine::SensorArray sensors(grobot);
  render::PathSpec p;
  p.label = a.labels.empty() ? describe(g) : a.labels[i];
  if (test_learn) {
    // An Interact #a of the training episode's length and rules (SPEC 4).
    auto learn = g.environment ? engine::EpisodeOptions(g.environment->episode) : engine::EpisodeOptions{};
    learn.noise_seed = a.noise_seed;
    p.episode = evolution::test_genome(g, maze, start, options, training, learn, grobot, *test_learn);
  } else {
    p.episode = evolution::run_genome(g, maze, grobot, start, options, a.learn || evolution::scored_after_learning(g));
  }
  p.colour = count > 1 ? render::PathColour::solid
                       : (a.colour == "class" ? render::PathColour::klass : render::PathColour::time);
  if (a.colour == "class" && p.episode.trajectory.back().controller_class < 0) {
    throw InputError(fmt::format("--colour class: {} is a {} genome, which has no classes", a.genomes[i], g.kind));
  }
  p.dashed = count > 1 && i % 2 == 1;
  if (a.rays) {
    const auto& t = p.episode.trajectory;
    for (std::size_t s = 0; s < t.size(); ++s) {
      if ((a.every > 0 && s % a.every == 0) || s + 1 == t.size()) {
        for (const auto& r : sensors.ir_rays(t[s].pose)) p.rays.push_back(r);
      }
    }
  }
  return p;
}

int run(const Args& a) {
  std::vector<evolution::Genome> genomes;
  for (const auto& path : a.genomes) genomes.push_back(evolution::load_genome(path));
  // Each genome runs under the robot and episode readings it was evolved with, unless --robot says otherwise.
  const auto given = load_robot(a.robot);
  const auto robot_of = [&](const evolution::Genome& g) {
    return a.robot.empty() && g.environment ? g.environment->robot : given;
  };
  const auto robot = robot_of(genomes.front());
  const auto maze = load_maze_for(a.maze, robot);
  std::optional<evolution::TestLearn> test_learn;
  if (!a.test_learn.empty()) test_learn = option_choice(evolution::kTestLearnNames, a.test_learn, "--test-learn");
  // The training maze is read only when the test's learning happens there: --training-maze, else the one the first
  // genome records (found as `test` finds it), else the bundled one.
  const auto training_ref = [&]() -> std::string {
    if (!a.training_maze.empty()) return a.training_maze;
    const auto& env = genomes.front().environment;
    if (env && !env->training_maze.empty()) return mazes::resolve_maze_ref(env->training_maze, a.genomes.front());
    return default_maze("training");
  };
  const auto training =
      test_learn == evolution::TestLearn::training ? mazes::load_maze_ref(training_ref(), robot.radius) : maze;
  // Default start: where the (first) genome was evaluated, if its origin says so and the maze has it.
  int start_index = a.start;
  if (a.pose.empty() && start_index < 0) {
    const auto& o = genomes.front().origin;
    start_index = o && o->start >= 0 && o->start < static_cast<int>(maze.starts.size()) ? o->start : 0;
  }
  const auto start = choose_start(maze, robot, a.pose.empty() ? start_index : -1, a.pose);

  std::vector<render::PathSpec> paths;
  std::string caption;
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    auto p = path_of(a, i, genomes.size(), genomes[i], robot_of(genomes[i]), maze, start, training, test_learn);
    caption += fmt::format("{}{}: F1 {:.3f}  F2 {:.3f}  {} steps  end {}", caption.empty() ? "" : "   |   ", p.label,
                           p.episode.f1, p.episode.f2, p.episode.steps, engine::to_string(p.episode.end));
    paths.push_back(std::move(p));
  }
  render::FigureOptions fo;
  fo.scale = a.scale;
  fo.body_every = a.every;
  fo.robot_radius = robot.radius;
  fo.title = a.title.empty() ? fmt::format("{} maze, start ({:g}, {:g}, {:g} deg){}", maze.name, start.x, start.y,
                                           start.heading * 180 / std::numbers::pi, a.learn ? ", after Interact #a" : "")
                             : a.title;
  fo.caption = caption;
  if (!a.out.empty()) {
    draw_paths(maze, paths, fo, a.out);
    std::cerr << fmt::format("evonav render: {} written ({})\n", a.out, caption);
  }
  if (!a.animate.empty()) {
    const auto& g = genomes.front();
    const int steps = a.steps ? static_cast<int>(*a.steps) : g.environment ? g.environment->episode.max_steps : 200;
    render::AnimationSpec spec{paths.front().episode, robot_of(g), steps,
                               fmt::format("{} - {} maze", paths.front().label, maze.name)};
    install_stop_signals();
    if (!draw_animation(maze, spec, animation_options(a.size, a.frame_every, a.fps, a.panel), a.animate)) {
      std::cerr << fmt::format("evonav render: stopped by {}; {} not written\n", stop_signal_name(), a.animate);
      return stop_exit_code();
    }
    std::cerr << fmt::format("evonav render: {} written ({} frames)\n", a.animate,
                             render::animation_steps(paths.front().episode.steps, a.frame_every).size());
  }
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("render", "Run genomes in a maze and draw their paths as a PNG figure");
  cmd->add_option("--maze", a->maze, "maze file (JSON)")->required();
  cmd->add_option("--genome", a->genomes, "genome file; repeat to compare controllers on one figure")->required();
  cmd->add_option("--label", a->labels, "legend label for each --genome, in order");
  cmd->add_option("--start", a->start, "index of a start pose of the maze (default: the genome's own start, else 0)");
  cmd->add_option("--pose", a->pose, "start pose X,Y,HEADING_DEG instead of --start");
  cmd->add_option("--steps", a->steps, "step budget (default: the one each genome was evolved with, else 200)");
  cmd->add_option("--noise-seed", a->noise_seed, "seed of the episodes' noise stream (robots with noise only)")
      ->capture_default_str();
  cmd->add_flag("--until-touch", a->until_touch, "stop at the first target touched (test-maze evaluation, SPEC 4)");
  cmd->add_flag("--learn", a->learn,
                "run Interact #a (learning) before the drawn episode; without it a Baldwinian genome still learns "
                "first and a Lamarckian one (which holds its learnt weights) is drawn frozen, as it was scored");
  cmd->add_option(
      "--test-learn", a->test_learn,
      "as the generalisation test (A26): none (frozen as stored), training (an Interact #a in the "
      "training maze from the genome's own start, then frozen) or testing (an Interact #a in --maze first)");
  cmd->add_option(
      "--training-maze", a->training_maze,
      "training maze for --test-learn training (default: the one the genome records, else the bundled one)");
  cmd->add_option("--colour", a->colour, "path colour: time (sequential palette) or class (CPNC Kohonen winner)")
      ->capture_default_str();
  cmd->add_flag("--rays", a->rays, "draw the IR fans at the poses where the robot body is drawn");
  cmd->add_option("--every", a->every, "draw the robot body every K steps (0: only at the end)")->capture_default_str();
  cmd->add_option("--scale", a->scale, "pixels per cm")->capture_default_str();
  cmd->add_option("--title", a->title, "title line above the figure");
  cmd->add_option("--robot", a->robot, "robot spec file (JSON); default: the robot each genome was evolved with");
  cmd->add_option("--out", a->out, "PNG file to write (optional with --animate)");
  cmd->add_option("--animate", a->animate,
                  "also write an animation of the episode: OUT.gif (giflib) or OUT.mp4 (ffmpeg)");
  add_animation_options(cmd, a->frame_every, a->fps, a->size, a->panel);
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
