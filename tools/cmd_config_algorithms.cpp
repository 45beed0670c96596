// `evonav config algorithms`: every search algorithm with the settings it reads (each declared in the algorithm's
// own file): name, default and allowed range or names, and what it does. Settings go in a config as flat fields
// (`--set es_sigma=0.1`).
#include "evolution/search/search.hpp"
#include "tools/cli_common.hpp"

#include <fmt/format.h>

#include <iostream>
#include <memory>

namespace evonav::tools {

namespace {

struct Args {};

void check(const Args&) {}

int run(const Args&) {
  std::cout << "nsga2  the paper's two-phase NSGA-II (the default): crossover_phase1, crossover_phase2, eta_c, eta_m, "
               "mutation_probability\n";
  const auto& registry = evolution::SearchRegistry::instance();
  for (const auto& name : registry.added()) {
    const auto settings = registry.get(name).settings();
    std::cout << fmt::format("{}{}\n", name, settings.empty() ? "  (no settings of its own)" : "");
    for (const auto& s : settings) std::cout << fmt::format("  {:<20} {:<48} {}\n", s.name, s.allowed(), s.doc);
  }
  return 0;
}

}  // namespace

void add_config_algorithms_command(CLI::App& config, Runner& runner) {
  auto* cmd = config.add_subcommand("algorithms", "List the search algorithms and each one's settings");
  bind(cmd, runner, std::make_shared<Args>(), check, run);
}

}  // namespace evonav::tools
