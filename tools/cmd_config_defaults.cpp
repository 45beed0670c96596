// `evonav config defaults`: the full default evolution config as JSON (every number and switch of SPEC 6, 10, and
// every field of training beyond one maze).
#include "evolution/config_file.hpp"
#include "tools/cli_common.hpp"

#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>

namespace evonav::tools {

namespace {

struct Args {};

void check(const Args&) {}

int run(const Args&) {
  const evolution::EvolutionConfig defaults;
  auto j = evolution::to_json_with_every_field(defaults);
  j["robot"] = engine::to_json(defaults.robot, true);  // the noise fields too, at 0
  std::cout << j.dump(2) << "\n";
  return 0;
}

}  // namespace

void add_config_defaults_command(CLI::App& config, Runner& runner) {
  auto* cmd = config.add_subcommand("defaults", "Print the full default evolution config as JSON");
  bind(cmd, runner, std::make_shared<Args>(), check, run);
}

}  // namespace evonav::tools
