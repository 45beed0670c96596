#include "evolution/config.hpp"

#include "evolution/genome_file.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace evonav::evolution {

using io::InputError;
using io::JsonFields;

std::string case_name(const std::string& controller, Mode m) { return controller + "-" + to_string(m); }

std::string EvolutionConfig::case_name() const { return evolution::case_name(controller, mode); }

std::vector<double> selection_objectives(Mode m, double f1, double f2) {
  switch (m) {
    case Mode::moop: return {-f1, -f2};
    case Mode::soop_f1: return {-f1, 0.0};
    case Mode::soop_f2: return {0.0, -f2};
  }
  return {};
}

std::vector<std::string> extra_objectives(const EvolutionConfig& c) {
  std::vector<std::string> out;
  for (const auto& n : c.episode.objectives) {
    if (n != "f1" && n != "f2") out.push_back(n);
  }
  return out;
}

double estimated_steps(const EvolutionConfig& c) {
  const auto* kind = controllers::KindRegistry::instance().find(c.controller);
  const double episodes =
      (kind && kind->learns() ? 2.0 : 1.0) *
      (c.starts == StartAssignment::all ? static_cast<double>(std::max<std::size_t>(1, c.maze.starts.size())) : 1.0);
  const double evaluations =
      static_cast<double>(c.population) * (c.generations() + 1.0) * (c.reevaluate_survivors ? 2.0 : 1.0);
  return evaluations * episodes * c.episode.max_steps;
}

void validate(const EvolutionConfig& c, const std::string& where) {
  const auto* kind = controllers::KindRegistry::instance().find(c.controller);
  if (kind == nullptr) {
    throw InputError(fmt::format("{}: controller: unknown controller kind '{}' (known: {})", where, c.controller,
                                 controllers::KindRegistry::instance().known()));
  }
  try {
    kind->check(c.params);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: params: {}", where, e.what()));
  }
  if (c.population < 2) throw InputError(fmt::format("{}: population: {} must be >= 2", where, c.population));
  if (c.groups < 1 || c.population / c.groups < 2) {
    throw InputError(fmt::format("{}: groups: {} groups of a population of {} leave fewer than 2 per group", where,
                                 c.groups, c.population));
  }
  if (c.generations() < 1) {
    throw InputError(fmt::format("{}: generations_phase1 + generations_phase2 must be >= 1", where));
  }
  if (c.maze.starts.empty()) throw InputError(fmt::format("{}: maze: has no start", where));
  const double steps = estimated_steps(c);
  if (steps > kMaxRunSteps) {
    throw InputError(
        fmt::format("{}: estimated work {:.3g} control steps (about {:.0f} CPU-hours at 1 us a step) is "
                    "beyond the limit of {:.0g} per run; lower population, generations or max_steps",
                    where, steps, steps * 1e-6 / 3600, kMaxRunSteps));
  }
  const double bytes = 4.0 * 8.0 * c.population * kind->gene_count(c.params);  // members, offspring, copies
  if (bytes > kMaxRunBytes) {
    throw InputError(
        fmt::format("{}: estimated memory {:.3g} GB for the population's genes is beyond the limit of {:.0f} GB", where,
                    bytes / 1e9, kMaxRunBytes / 1e9));
  }
  if (!c.initial.empty()) {
    if (static_cast<int>(c.initial.size()) != c.population) {
      throw InputError(
          fmt::format("{}: initial: {} members for a population of {}", where, c.initial.size(), c.population));
    }
    for (std::size_t i = 0; i < c.initial.size(); ++i) {
      Genome g;
      g.kind = c.controller;
      g.params = c.params;
      g.genes = c.initial[i];
      validate(g, fmt::format("{}: initial[{}]", where, i));
    }
  }
}

}  // namespace evonav::evolution
