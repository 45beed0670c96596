// `evonav genome eval`: the wheel speeds (and CPNC winner) of a controller for one input vector.
#include "evolution/genome_file.hpp"
#include "tools/cli_common.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace evonav::tools {

namespace {

struct Args {
  std::string genome, input;
};

controllers::Inputs inputs_of(const Args& a) {
  const auto v = parse_numbers(a.input, "--input", controllers::kInputs);
  controllers::Inputs x{};
  for (int i = 0; i < controllers::kInputs; ++i) {
    if (v[i] < 0.0 || v[i] > 1.0) {
      throw InputError(fmt::format("--input: value {} = {} is out of range, allowed [0, 1]", i, v[i]));
    }
    x[i] = v[i];
  }
  return x;
}

void check(const Args&) {}  // the genome file is checked first (it is named in the message), then --input

int run(const Args& a) {
  const auto g = evolution::load_genome(a.genome);
  auto c = g.kind_ref().build(g.genes, g.params);
  const auto w = c->act(inputs_of(a));
  nlohmann::json out;
  out["wheels"] = {w.left, w.right};
  if (c->last_class() >= 0) out["winner"] = c->last_class();
  std::cout << out.dump() << "\n";
  return 0;
}

}  // namespace

void add_genome_eval_command(CLI::App& genome, Runner& runner) {
  auto a = std::make_shared<Args>();
  auto* cmd = genome.add_subcommand("eval", "Print the wheel speeds (and CPNC winner) for one input vector");
  cmd->add_option("--genome", a->genome, "genome file")->required();
  cmd->add_option("--input", a->input, "16 comma-separated sensor values v0,...,v15 in [0, 1]")->required();
  bind(cmd, runner, a, check, run);
}

}  // namespace evonav::tools
