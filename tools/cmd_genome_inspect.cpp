// `evonav genome inspect`: what a CPNC's Kohonen layer does in one episode, per neuron.
#include "evolution/genome_file.hpp"
#include "evolution/inspect.hpp"
#include "tools/cli_common.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace evonav::tools {

namespace {

struct Args {
  std::string genome, maze, pose, robot;
  int start = -1;
  long long steps = 200;
  bool learn = false, json = false;
};

void check(const Args& a) {
  if (a.steps < 1 || a.steps > 10'000'000) throw InputError(fmt::format("--steps {}: allowed 1..10000000", a.steps));
}

int run(const Args& a) {
  const auto g = evolution::load_genome(a.genome);
  const auto robot = load_robot(a.robot);
  const auto maze = load_maze_for(a.maze, robot);
  const auto start = choose_start(maze, robot, a.pose.empty() && a.start < 0 ? 0 : a.start, a.pose);
  engine::EpisodeOptions options;
  options.max_steps = static_cast<int>(a.steps);
  const auto r = evolution::inspect_genome(g, maze, robot, start, options, a.learn);
  if (a.json) {
    nlohmann::json j;
    j["steps"] = r.episode.steps;
    j["end"] = engine::to_string(r.episode.end);
    j["classes_used"] = r.stats.used;
    j["classes_used_5pct"] = r.stats.used_5pct;
    j["dead_prototypes"] = r.stats.dead;
    j["top_class_share"] = r.stats.top_share;
    j["quantisation_error"] = r.stats.quantisation_error;
    for (const auto& n : r.neurons) {
      j["neurons"].push_back({{"neuron", n.neuron},
                              {"steps_won", n.steps_won},
                              {"wheels", {n.wheel_left, n.wheel_right}},
                              {"nearest_input", n.nearest_input},
                              {"dead", n.dead},
                              {"ir", std::vector<double>(n.prototype.begin(), n.prototype.begin() + 8)},
                              {"target", std::vector<double>(n.prototype.begin() + 8, n.prototype.end())}});
    }
    std::cout << j.dump() << "\n";
    return 0;
  }
  std::string out = fmt::format(
      "{}: {} steps, end {}; classes used {} (>= 5% of the steps: {}), dead {}, top class {:.1f}% of the steps, "
      "quantisation error {:.4f}\n\n",
      a.genome, r.episode.steps, engine::to_string(r.episode.end), r.stats.used, r.stats.used_5pct, r.stats.dead,
      100.0 * r.stats.top_share, r.stats.quantisation_error);
  out += "neuron  steps  share   wL      wR      nearest  dead  prototype IR 0..7 | target 0..7\n";
  for (const auto& n : r.neurons) {
    std::string proto;
    for (int i = 0; i < controllers::kInputs; ++i)
      proto += fmt::format("{}{:.2f}", i == 0 ? "" : (i == 8 ? " | " : " "), n.prototype[i]);
    out += fmt::format("{:>6}  {:>5}  {:>5.1f}%  {:>6.3f}  {:>6.3f}  {:>7.4f}  {:<4}  {}\n", n.neuron, n.steps_won,
                       100.0 * n.share, n.wheel_left, n.wheel_right, n.nearest_input, n.dead ? "yes" : "no", proto);
  }
  std::cout << out;
  return 0;
}

}  // namespace

void add_genome_inspect_command(CLI::App& genome, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = genome.add_subcommand("inspect", "Per Kohonen neuron: steps won, wheel action, nearest input, dead");
  cmd->add_option("--genome", a->genome, "genome file (a kind with classes, e.g. cpnc)")->required();
  cmd->add_option("--maze", a->maze, "maze file (JSON)")->required();
  cmd->add_option("--start", a->start, "index of a start pose of the maze (default 0)");
  cmd->add_option("--pose", a->pose, "start pose X,Y,HEADING_DEG instead of --start");
  cmd->add_option("--steps", a->steps, "step budget")->capture_default_str();
  cmd->add_option("--robot", a->robot, "robot spec file (JSON); default: Khepera (SPEC 2-3)");
  cmd->add_flag("--learn", a->learn, "run an Interact #a first and inspect the frozen episode after it");
  cmd->add_flag("--json", a->json, "print JSON instead of a table");
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
