// `evonav genome random|eval`: make a random genome file; run a controller on one input vector.
#include "evolution/genome.hpp"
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
}

}  // namespace evonav::tools
