// `evonav genome random`: a genome file drawn uniformly within the kind's bounds.
#include "evolution/genome_file.hpp"
#include "tools/cli_common.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace evonav::tools {

namespace {

struct Args {
  std::string kind, out;
  int neurons = 9;
  std::uint64_t seed = 0;
};

void check(const Args& a) {
  controllers::ControllerParams params;
  params.neurons = a.neurons;
  try {
    controllers::KindRegistry::instance().get(a.kind).check(params);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("--kind {} --neurons {}: {}", a.kind, a.neurons, e.what()));
  }
}

int run(const Args& a) {
  controllers::ControllerParams params;
  params.neurons = a.neurons;
  auto rng = evolution::stream(a.seed, "genome-random");
  const auto g = evolution::random_genome(a.kind, params, rng);
  evolution::save_genome(a.out, g);
  std::cerr << fmt::format("evonav genome random: {} genes of kind {} written to {}\n", g.genes.size(), g.kind, a.out);
  return 0;
}

}  // namespace

void add_genome_random_command(CLI::App& genome, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = genome.add_subcommand("random", "Write a genome drawn uniformly within the kind's bounds");
  cmd->add_option("--kind", a->kind, "controller kind (cpnc, ffnc, ...)")->required();
  cmd->add_option("--neurons", a->neurons, "Kohonen / hidden neurons")->capture_default_str();
  cmd->add_option("--seed", a->seed, "random seed")->required();
  cmd->add_option("--out", a->out, "genome file to write")->required();
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
