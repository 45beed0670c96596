// `evonav drive`: one episode with constant wheel speeds, as CSV (one row per step).
#include "controllers/controller.hpp"
#include "engine/episode.hpp"
#include "engine/world.hpp"
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "tools/cli_common.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <numbers>

namespace evonav::tools {

namespace {

struct Args {
  std::string maze, pose, wheels, genome, robot, out, save_learnt, on_contact;
  int start = -1;
  std::optional<long long> steps;  // default: the genome's recorded step budget (200 without one)
  std::uint64_t noise_seed = 0;
  bool learn = false;
};

void check(const Args& a) {
  if (a.wheels.empty() == a.genome.empty()) throw InputError("give exactly one of --wheels and --genome");
  if (!a.save_learnt.empty() && !a.learn) throw InputError("--save-learnt needs --learn");
  if (a.steps && (*a.steps < 1 || *a.steps > 10'000'000))
    throw InputError(fmt::format("--steps {}: allowed 1..10000000", *a.steps));
  if (!a.on_contact.empty()) option_choice(engine::kOnContactNames, a.on_contact, "--on-contact");
}

int run(const Args& a) {
  evolution::Genome g;
  if (!a.genome.empty()) g = evolution::load_genome(a.genome);
  // A genome drives under the robot and episode readings it was evolved with, unless --robot / --on-contact say.
  const auto robot = a.robot.empty() && g.environment ? g.environment->robot : load_robot(a.robot);
  const auto maze = load_maze_for(a.maze, robot);
  const auto start = choose_start(maze, robot, a.start, a.pose);
  std::unique_ptr<controllers::Controller> controller;
  if (!a.genome.empty()) {
    controller = g.kind_ref().build(g.genes, g.params);
  } else {
    const auto w = parse_numbers(a.wheels, "--wheels (WL,WR)", 2);
    for (double v : w) {
      if (v < -robot.max_wheel || v > robot.max_wheel) {
        throw InputError(fmt::format("--wheels {}: {} is out of range, allowed [{}, {}] rad/s", a.wheels, v,
                                     -robot.max_wheel, robot.max_wheel));
      }
    }
    controller = std::make_unique<controllers::ConstantController>(w[0], w[1]);
  }
  engine::EpisodeOptions options =
      g.environment ? engine::EpisodeOptions(g.environment->episode) : engine::EpisodeOptions{};
  if (a.steps) options.max_steps = static_cast<int>(*a.steps);  // else the budget the genome was evolved with
  options.record = true;
  options.learn = a.learn;
  options.noise_seed = a.noise_seed;  // used only by a robot with noise
  if (!a.on_contact.empty()) options.on_contact = option_choice(engine::kOnContactNames, a.on_contact, "--on-contact");
  if (g.params.alpha_schedule == controllers::AlphaSchedule::lifetime) {  // A23: the life's step count
    options.learn_step_offset = static_cast<int>(std::min<long long>(g.learning_steps, 1'000'000'000));
  }
  const auto result = engine::run_episode(maze, robot, start, *controller, options);

  // CPNC runs get a last column with the winning Kohonen neuron of each step.
  const bool classes = !a.genome.empty() && controller->last_class() >= 0;
  std::string csv = classes ? "step,x,y,heading_deg,wl,wr,f1_term,f2_term,event,class\n"
                            : "step,x,y,heading_deg,wl,wr,f1_term,f2_term,event\n";
  for (const auto& r : result.trajectory) {
    csv += fmt::format("{},{},{},{},{},{},{},{},{}", r.step, number(r.pose.x), number(r.pose.y),
                       number(r.pose.heading * 180.0 / std::numbers::pi), number(r.wheel_left), number(r.wheel_right),
                       number(r.f1_term), number(r.f2_term), engine::event_text(r));
    csv += classes ? fmt::format(",{}\n", r.controller_class) : "\n";
  }
  csv += fmt::format("# F1={} F2={} steps={} end={} touched={}\n", number(result.f1), number(result.f2), result.steps,
                     engine::to_string(result.end), result.touched.size());
  if (a.out.empty()) {
    std::cout << csv;
  } else {
    write_file_atomic(a.out, csv);
    std::cerr << fmt::format("evonav drive: {} steps, end={}, F1={:.4f}, F2={:.4f}; trajectory written to {}\n",
                             result.steps, engine::to_string(result.end), result.f1, result.f2, a.out);
  }
  if (!a.save_learnt.empty()) {
    controller->learnt_genes(g.genes);
    if (g.params.alpha_schedule == controllers::AlphaSchedule::lifetime && g.params.lamarckian) {
      g.learning_steps += result.steps;
    }
    g.objectives.reset();  // they belonged to the genome before learning
    evolution::save_genome(a.save_learnt, g);
    std::cerr << fmt::format("evonav drive: learnt genome written to {}\n", a.save_learnt);
  }
  return 0;
}

}  // namespace

void add_drive_command(CLI::App& app, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("drive", "Drive one episode and print its trajectory as CSV");
  cmd->add_option("--maze", a->maze, "maze file (JSON)")->required();
  cmd->add_option("--start", a->start, "index of a start pose of the maze");
  cmd->add_option("--pose", a->pose, "start pose X,Y,HEADING_DEG instead of --start");
  auto* wheels =
      cmd->add_option("--wheels", a->wheels, "constant wheel speeds WL,WR in rad/s, each in [-max_wheel, max_wheel]");
  auto* genome = cmd->add_option("--genome", a->genome, "drive with the controller of this genome file");
  wheels->excludes(genome);
  cmd->add_flag("--learn", a->learn, "run the episode as Interact #a: the controller learns (CPNC)");
  cmd->add_option("--save-learnt", a->save_learnt,
                  "with --learn: write the genome with the learnt first layer (Lamarckian write-back, A12)");
  cmd->add_option("--steps", a->steps, "step budget (default: the genome's own max_steps, else 200)");
  cmd->add_option("--robot", a->robot, "robot spec file (JSON); default: Khepera (SPEC 2-3)");
  cmd->add_option("--on-contact", a->on_contact,
                  "end (SPEC 2) or stop: a blocked step stays in place (A29); default: the genome's own, else end")
      ->capture_default_str();
  cmd->add_option("--noise-seed", a->noise_seed, "seed of the episode's noise stream (a robot with noise only)")
      ->capture_default_str();
  cmd->add_option("--out", a->out, "write the CSV to this file instead of standard output");
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
