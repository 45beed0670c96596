// `evonav genome random|eval|inspect`: make a random genome file; run a controller on one input vector; show
// what a CPNC's Kohonen layer does in one episode.
#include "evolution/genome_file.hpp"
#include "evolution/inspect.hpp"
#include "tools/cli_common.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace evonav::tools {

void add_genome_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("genome", "Make and inspect genome files");
  cmd->require_subcommand(1);

  struct RandomArgs {
    std::string kind, out;
    int neurons = 9;
    std::uint64_t seed = 0;
  };
  auto ra = std::make_shared<RandomArgs>();
  auto* random = cmd->add_subcommand("random", "Write a genome drawn uniformly within the kind's bounds");
  random->add_option("--kind", ra->kind, "controller kind (cpnc, ffnc, ...)")->required();
  random->add_option("--neurons", ra->neurons, "Kohonen / hidden neurons")->capture_default_str();
  random->add_option("--seed", ra->seed, "random seed")->required();
  random->add_option("--out", ra->out, "genome file to write")->required();
  random->callback([&run, ra] {
    run = [ra] {
      controllers::ControllerParams params;
      params.neurons = ra->neurons;
      try {
        controllers::KindRegistry::instance().get(ra->kind).check(params);
      } catch (const std::invalid_argument& e) {
        throw InputError(fmt::format("--kind {} --neurons {}: {}", ra->kind, ra->neurons, e.what()));
      }
      auto rng = evolution::stream(ra->seed, "genome-random");
      const auto g = evolution::random_genome(ra->kind, params, rng);
      evolution::save_genome(ra->out, g);
      std::cerr << fmt::format("evonav genome random: {} genes of kind {} written to {}\n", g.genes.size(), g.kind,
                               ra->out);
      return 0;
    };
  });

  struct EvalArgs {
    std::string genome, input;
  };
  auto ea = std::make_shared<EvalArgs>();
  auto* eval = cmd->add_subcommand("eval", "Print the wheel speeds (and CPNC winner) for one input vector");
  eval->add_option("--genome", ea->genome, "genome file")->required();
  eval->add_option("--input", ea->input, "16 comma-separated sensor values v0,...,v15 in [0, 1]")->required();
  eval->callback([&run, ea] {
    run = [ea] {
      const auto g = evolution::load_genome(ea->genome);
      const auto v = parse_numbers(ea->input, "--input", controllers::kInputs);
      controllers::Inputs x{};
      for (int i = 0; i < controllers::kInputs; ++i) {
        if (v[i] < 0.0 || v[i] > 1.0) {
          throw InputError(fmt::format("--input: value {} = {} is out of range, allowed [0, 1]", i, v[i]));
        }
        x[i] = v[i];
      }
      auto c = g.kind_ref().build(g.genes, g.params);
      const auto w = c->act(x);
      nlohmann::json out;
      out["wheels"] = {w.left, w.right};
      if (c->last_class() >= 0) out["winner"] = c->last_class();
      std::cout << out.dump() << "\n";
      return 0;
    };
  });

  struct InspectArgs {
    std::string genome, maze, pose, robot;
    int start = -1;
    long long steps = 200;
    bool learn = false, json = false;
  };
  auto ia = std::make_shared<InspectArgs>();
  auto* inspect = cmd->add_subcommand("inspect", "Per Kohonen neuron: steps won, wheel action, nearest input, dead");
  inspect->add_option("--genome", ia->genome, "genome file (a kind with classes, e.g. cpnc)")->required();
  inspect->add_option("--maze", ia->maze, "maze file (JSON)")->required();
  inspect->add_option("--start", ia->start, "index of a start pose of the maze (default 0)");
  inspect->add_option("--pose", ia->pose, "start pose X,Y,HEADING_DEG instead of --start");
  inspect->add_option("--steps", ia->steps, "step budget")->capture_default_str();
  inspect->add_option("--robot", ia->robot, "robot spec file (JSON); default: Khepera (SPEC 2-3)");
  inspect->add_flag("--learn", ia->learn, "run an Interact #a first and inspect the frozen episode after it");
  inspect->add_flag("--json", ia->json, "print JSON instead of a table");
  inspect->callback([&run, ia] {
    run = [ia] {
      const auto g = evolution::load_genome(ia->genome);
      const auto robot = load_robot(ia->robot);
      const auto maze = load_maze_for(ia->maze, robot);
      const auto start = choose_start(maze, robot, ia->pose.empty() && ia->start < 0 ? 0 : ia->start, ia->pose);
      if (ia->steps < 1 || ia->steps > 10'000'000) {
        throw InputError(fmt::format("--steps {}: allowed 1..10000000", ia->steps));
      }
      engine::EpisodeOptions options;
      options.max_steps = static_cast<int>(ia->steps);
      const auto r = evolution::inspect_genome(g, maze, robot, start, options, ia->learn);
      if (ia->json) {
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
          ia->genome, r.episode.steps, engine::to_string(r.episode.end), r.stats.used, r.stats.used_5pct, r.stats.dead,
          100.0 * r.stats.top_share, r.stats.quantisation_error);
      out += "neuron  steps  share   wL      wR      nearest  dead  prototype IR 0..7 | target 0..7\n";
      for (const auto& n : r.neurons) {
        std::string proto;
        for (int i = 0; i < controllers::kInputs; ++i) proto += fmt::format("{}{:.2f}", i == 0 ? "" : (i == 8 ? " | " : " "), n.prototype[i]);
        out += fmt::format("{:>6}  {:>5}  {:>5.1f}%  {:>6.3f}  {:>6.3f}  {:>7.4f}  {:<4}  {}\n", n.neuron, n.steps_won,
                           100.0 * n.share, n.wheel_left, n.wheel_right, n.nearest_input, n.dead ? "yes" : "no", proto);
      }
      std::cout << out;
      return 0;
    };
  });
}

}  // namespace evonav::tools
