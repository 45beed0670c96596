#include "evolution/config.hpp"

#include "evolution/genome.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <stdexcept>

namespace evonav::evolution {

using io::InputError;
using io::JsonFields;

std::string to_string(Mode m) {
  switch (m) {
    case Mode::moop: return "moop";
    case Mode::soop_f1: return "soop-f1";
    case Mode::soop_f2: return "soop-f2";
  }
  return "?";
}

Mode mode_from_string(const std::string& s) {
  if (s == "moop") return Mode::moop;
  if (s == "soop-f1") return Mode::soop_f1;
  if (s == "soop-f2") return Mode::soop_f2;
  throw std::invalid_argument("mode '" + s + "' is unknown (allowed: moop, soop-f1, soop-f2)");
}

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

engine::EpisodeOptions EvolutionConfig::episode_options() const {
  engine::EpisodeOptions o;
  o.max_steps = max_steps;
  o.target_score = target_score;
  o.on_contact = on_contact;
  return o;
}

nlohmann::json to_json(const EvolutionConfig& c) {
  nlohmann::json j;
  j["controller"] = c.controller;
  j["mode"] = to_string(c.mode);
  j["params"] = params_to_json(c.params);
  j["population"] = c.population;
  j["groups"] = c.groups;
  j["generations_phase1"] = c.generations_phase1;
  j["generations_phase2"] = c.generations_phase2;
  j["crossover_phase1"] = c.crossover_phase1;
  j["crossover_phase2"] = c.crossover_phase2;
  j["eta_c"] = c.eta_c;
  j["eta_m"] = c.eta_m;
  j["mutation_probability"] = c.mutation_probability;
  j["max_steps"] = c.max_steps;
  j["target_score"] = c.target_score;
  j["starts"] = c.starts == StartAssignment::inherit ? "inherit" : "all";
  j["reevaluate_survivors"] = c.reevaluate_survivors;
  j["on_contact"] = engine::to_string(c.on_contact);
  j["seed"] = c.seed;
  j["name"] = c.name;
  j["maze_file"] = c.maze_file;
  if (!c.maze.name.empty()) j["maze"] = mazes::to_json(c.maze);
  j["robot"] = engine::to_json(c.robot);
  if (!c.initial.empty()) j["initial"] = c.initial;
  return j;
}

EvolutionConfig config_from_json(const nlohmann::json& j, const std::string& file, EvolutionConfig c) {
  const JsonFields f(j, file);
  f.only({"controller", "mode", "params", "population", "groups", "generations_phase1", "generations_phase2",
          "crossover_phase1", "crossover_phase2", "eta_c", "eta_m", "mutation_probability", "max_steps",
          "target_score", "starts", "reevaluate_survivors", "on_contact", "seed", "name", "maze_file", "maze", "robot", "version",
          "initial", "comment"});
  c.controller = f.string_or("controller", c.controller);
  if (f.has("mode")) {
    try {
      c.mode = mode_from_string(f.string("mode"));
    } catch (const std::invalid_argument& e) {
      f.fail("mode", e.what());
    }
  }
  if (f.has("params")) {
    // Start from the current params so a partial "params" object overrides only what it names.
    nlohmann::json merged = params_to_json(c.params);
    merged.update(f.require("params"));
    c.params = params_from_json(merged, file, "params");
  }
  c.population = static_cast<int>(f.integer_or("population", c.population, 2, 100000));
  c.groups = static_cast<int>(f.integer_or("groups", c.groups, 1, 1000));
  c.generations_phase1 = static_cast<int>(f.integer_or("generations_phase1", c.generations_phase1, 0, 1000000));
  c.generations_phase2 = static_cast<int>(f.integer_or("generations_phase2", c.generations_phase2, 0, 1000000));
  c.crossover_phase1 = f.number_or("crossover_phase1", c.crossover_phase1, 0.0, 1.0);
  c.crossover_phase2 = f.number_or("crossover_phase2", c.crossover_phase2, 0.0, 1.0);
  c.eta_c = f.number_or("eta_c", c.eta_c, 0.0, 1000.0);
  c.eta_m = f.number_or("eta_m", c.eta_m, 0.0, 1000.0);
  c.mutation_probability = f.number_or("mutation_probability", c.mutation_probability, 0.0, 1.0);
  c.max_steps = static_cast<int>(f.integer_or("max_steps", c.max_steps, 1, 1000000));
  c.target_score = f.number_or("target_score", c.target_score, 0.0, 1e9);
  if (f.has("starts")) {
    const auto s = f.string("starts");
    if (s != "inherit" && s != "all") f.fail("starts", fmt::format("'{}' is unknown (allowed: inherit, all)", s));
    c.starts = s == "inherit" ? StartAssignment::inherit : StartAssignment::all;
  }
  c.reevaluate_survivors = f.boolean_or("reevaluate_survivors", c.reevaluate_survivors);
  try {
    c.on_contact = engine::on_contact_from_string(f.string_or("on_contact", engine::to_string(c.on_contact)));
  } catch (const std::invalid_argument& e) {
    f.fail("on_contact", e.what());
  }
  c.seed = f.unsigned_or("seed", c.seed);
  c.name = f.string_or("name", c.name);
  if (f.has("robot")) c.robot = engine::parse_robot_spec(f.require("robot"), file);
  if (f.has("maze")) {
    c.maze = mazes::parse_maze(f.require("maze"), file + ": maze", c.robot.radius);
    c.maze_file = f.string_or("maze_file", c.maze_file);
  } else if (f.has("maze_file") || c.maze.name.empty()) {
    c.maze_file = f.string_or("maze_file", c.maze_file);
    c.maze = mazes::load_maze(c.maze_file, c.robot.radius);
  }
  if (f.has("initial")) {
    const auto& init = f.require("initial");
    if (!init.is_array()) f.fail("initial", "expected an array of gene arrays");
    c.initial.clear();
    for (std::size_t i = 0; i < init.size(); ++i) {
      if (!init[i].is_array()) f.fail("initial", fmt::format("member {} is not an array of genes", i));
      std::vector<double> genes;
      for (std::size_t k = 0; k < init[i].size(); ++k) {
        genes.push_back(io::finite_number(init[i][k], fmt::format("{}: initial[{}][{}]", file, i, k)));
      }
      c.initial.push_back(std::move(genes));
    }
  }
  validate(c, file);
  return c;
}

EvolutionConfig config_from_json(const nlohmann::json& j, const std::string& file) {
  const EvolutionConfig defaults;
  return config_from_json(j, file, defaults);
}

double estimated_steps(const EvolutionConfig& c) {
  const auto* kind = controllers::KindRegistry::instance().find(c.controller);
  const double episodes = (kind && kind->learns() ? 2.0 : 1.0) *
                          (c.starts == StartAssignment::all ? static_cast<double>(std::max<std::size_t>(1, c.maze.starts.size())) : 1.0);
  const double evaluations = static_cast<double>(c.population) * (c.generations() + 1.0) * (c.reevaluate_survivors ? 2.0 : 1.0);
  return evaluations * episodes * c.max_steps;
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
    throw InputError(fmt::format("{}: estimated work {:.3g} control steps (about {:.0f} CPU-hours at 1 us a step) is "
                                 "beyond the limit of {:.0g} per run; lower population, generations or max_steps",
                                 where, steps, steps * 1e-6 / 3600, kMaxRunSteps));
  }
  const double bytes = 4.0 * 8.0 * c.population * kind->gene_count(c.params);  // members, offspring, copies
  if (bytes > kMaxRunBytes) {
    throw InputError(fmt::format("{}: estimated memory {:.3g} GB for the population's genes is beyond the limit of {:.0f} GB",
                                 where, bytes / 1e9, kMaxRunBytes / 1e9));
  }
  if (!c.initial.empty()) {
    if (static_cast<int>(c.initial.size()) != c.population) {
      throw InputError(fmt::format("{}: initial: {} members for a population of {}", where, c.initial.size(), c.population));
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
