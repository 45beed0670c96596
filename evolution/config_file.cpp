#include "evolution/config_file.hpp"

#include "engine/readings_file.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/params_file.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "mazes/maze_cache.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace evonav::evolution {

using io::InputError;
using io::JsonFields;

namespace {

// The search algorithm and its settings (those written only when changed too, with `every`).
void put_search(nlohmann::json& j, const EvolutionConfig& c, bool every = false) {
  j["algorithm"] = c.algorithm;
  put_settings(j, every_search_setting(), c.search, every);  // every algorithm's, as configs have always listed them
}

// The fields of training beyond one maze, only when they are used, so that a one-maze run keeps its bytes and hash.
void put_training(nlohmann::json& j, const EvolutionConfig& c) {
  if (!c.fresh_mazes.empty()) {
    j["fresh_mazes"] = to_json(c.fresh_mazes);
    if (c.curriculum.enabled()) j["curriculum"] = to_json(c.curriculum);  // only then: other runs keep their bytes
    j["mazes_per_evaluation"] = c.mazes_per_evaluation;
    j["maze_schedule"] = io::name_of(kMazeScheduleNames, c.maze_schedule);
    j["aggregate"] = io::name_of(kAggregateNames, c.aggregate);
  }
  if (!c.training_mazes.empty()) {
    j["training_mazes"] = to_json(c.training_mazes);
    j["mazes_per_evaluation"] = c.mazes_per_evaluation;
    j["maze_schedule"] = io::name_of(kMazeScheduleNames, c.maze_schedule);
    if (c.maze_schedule == MazeSchedule::rotate) j["maze_rotate_every"] = c.maze_rotate_every;
    j["aggregate"] = io::name_of(kAggregateNames, c.aggregate);
  }
  // Only when they differ from today's rule, so that other runs keep their bytes and hash.
  if (c.maze_learning != MazeLearning::reset) j["maze_learning"] = io::name_of(kMazeLearningNames, c.maze_learning);
  if (c.groups_by != GroupsBy::start) j["groups_by"] = io::name_of(kGroupsByNames, c.groups_by);
  if (c.start_poses == StartPoses::random) {
    j["start_poses"] = io::name_of(kStartPosesNames, c.start_poses);
    j["start_heading_min_deg"] = c.start_heading_min_deg;
    j["start_heading_max_deg"] = c.start_heading_max_deg;
  }
  if (c.start_jitter_cm > 0.0) j["start_jitter_cm"] = c.start_jitter_cm;
  if (c.start_min_path_cm > 0.0) j["start_min_path_cm"] = c.start_min_path_cm;  // only then: other configs keep bytes
  if (c.start_jitter_deg > 0.0) j["start_jitter_deg"] = c.start_jitter_deg;
  if (!c.validation_mazes.empty()) {
    j["validation_mazes"] = to_json(c.validation_mazes);
    j["validation_every"] = c.validation_every;
    j["champion"] = io::name_of(kChampionNames, c.champion);
    if (c.early_stop_patience > 0) j["early_stop_patience"] = c.early_stop_patience;
  }
  if (c.algorithm != "nsga2") put_search(j, c);  // only then, so that an NSGA-II run keeps its bytes and hash
  if (c.budget_evaluations > 0) j["budget_evaluations"] = c.budget_evaluations;
  if (c.budget_episodes > 0) j["budget_episodes"] = c.budget_episodes;
}

// An empty array stands for no list (what `config defaults` prints), so that its output reads back.
bool listed(const JsonFields& f, const std::string& key) {
  return f.has(key) && !(f.require(key).is_array() && f.require(key).empty());
}

void read_training(const JsonFields& f, EvolutionConfig& c, const std::string& near_file) {
  if (listed(f, "training_mazes")) {
    c.training_mazes = mazes::maze_list_from(f, "training_mazes", c.robot.radius, near_file);
    c.maze = c.training_mazes.mazes.front();
    c.maze_file = mazes::maze_ref(c.training_mazes, 0);
  }
  if (listed(f, "fresh_mazes")) {
    c.fresh_mazes = fresh_sources_from(f, "fresh_mazes");
    if (c.maze.name.empty() || !f.has("maze")) {  // the first source's first seed stands for the run's maze
      const auto& s = c.fresh_mazes.front();
      c.maze = mazes::cached_maze(s.family, s.lo, s.params, c.robot.radius).maze;
      c.maze_file = c.maze.name;
    }
  }
  if (f.has("curriculum") && !f.require("curriculum").is_null()) c.curriculum = curriculum_from(f, "curriculum");
  c.mazes_per_evaluation = static_cast<int>(f.integer_or("mazes_per_evaluation", c.mazes_per_evaluation, 0, 100000));
  c.maze_schedule = f.choice("maze_schedule", kMazeScheduleNames, c.maze_schedule);
  c.maze_rotate_every = static_cast<int>(f.integer_or("maze_rotate_every", c.maze_rotate_every, 1, 1000000));
  c.aggregate = f.choice("aggregate", kAggregateNames, c.aggregate);
  c.start_poses = f.choice("start_poses", kStartPosesNames, c.start_poses);
  c.maze_learning = f.choice("maze_learning", kMazeLearningNames, c.maze_learning);
  c.groups_by = f.choice("groups_by", kGroupsByNames, c.groups_by);
  c.start_heading_min_deg = f.number_or("start_heading_min_deg", c.start_heading_min_deg, -360.0, 360.0);
  c.start_heading_max_deg = f.number_or("start_heading_max_deg", c.start_heading_max_deg, -360.0, 360.0);
  c.start_jitter_cm = f.number_or("start_jitter_cm", c.start_jitter_cm, 0.0, 1000.0);
  c.start_jitter_deg = f.number_or("start_jitter_deg", c.start_jitter_deg, 0.0, 180.0);
  c.start_min_path_cm = f.number_or("start_min_path_cm", c.start_min_path_cm, 0.0, 10000.0);
  if (listed(f, "validation_mazes"))
    c.validation_mazes = mazes::maze_list_from(f, "validation_mazes", c.robot.radius, near_file);
  c.validation_every = static_cast<int>(f.integer_or("validation_every", c.validation_every, 1, 1000000));
  c.champion = f.choice("champion", kChampionNames, c.champion);
  c.early_stop_patience = static_cast<int>(f.integer_or("early_stop_patience", c.early_stop_patience, 0, 1000000));
  c.algorithm = f.string_or("algorithm", c.algorithm);
  read_settings(f, every_search_setting(), c.search);
  constexpr long long kMaxBudget = 1'000'000'000'000LL;
  // null stands for none (as `config defaults` prints it); a number must be 1..10^12.
  for (const auto& [key, slot] :
       {std::pair{"budget_evaluations", &c.budget_evaluations}, std::pair{"budget_episodes", &c.budget_episodes}}) {
    if (f.has(key) && !f.require(key).is_null()) *slot = f.integer(key, 1, kMaxBudget);
  }
}

EvolutionConfig parse_config(const nlohmann::json& j, const std::string& file, EvolutionConfig c,
                             const std::string& near_file);

// Every field a config file may hold: these, the search algorithms' settings after "algorithm", and "comment".
constexpr std::initializer_list<const char*> kRunFields = {"controller",
                                                           "mode",
                                                           "params",
                                                           "population",
                                                           "groups",
                                                           "generations_phase1",
                                                           "generations_phase2",
                                                           "crossover_phase1",
                                                           "crossover_phase2",
                                                           "eta_c",
                                                           "eta_m",
                                                           "mutation_probability",
                                                           "max_steps",
                                                           "target_score",
                                                           "objectives",
                                                           "starts",
                                                           "reevaluate_survivors",
                                                           "on_contact",
                                                           "f1_speed",
                                                           "seed",
                                                           "name",
                                                           "maze_file",
                                                           "maze",
                                                           "robot",
                                                           "version",
                                                           "initial",
                                                           "initial_genome",
                                                           "training_mazes",
                                                           "fresh_mazes",
                                                           "curriculum",
                                                           "mazes_per_evaluation",
                                                           "maze_schedule",
                                                           "maze_rotate_every",
                                                           "aggregate",
                                                           "start_poses",
                                                           "maze_learning",
                                                           "groups_by",
                                                           "start_heading_min_deg",
                                                           "start_heading_max_deg",
                                                           "start_jitter_cm",
                                                           "start_jitter_deg",
                                                           "start_min_path_cm",
                                                           "validation_mazes",
                                                           "validation_every",
                                                           "champion",
                                                           "early_stop_patience",
                                                           "budget_evaluations",
                                                           "budget_episodes",
                                                           "algorithm"};

std::vector<std::string> config_fields() {
  std::vector<std::string> out(kRunFields.begin(), kRunFields.end());
  for (const auto& s : every_search_setting()) out.push_back(s.name);
  out.push_back("comment");
  return out;
}

// "initial": gene arrays the first population starts from.
void read_initial(const JsonFields& f, const std::string& file, EvolutionConfig& c) {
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

// "initial_genome": a genome file, FILE#K or baseline:NAME to load (a path beside the config file as maze files are
// found), or the object a run's config.json holds (from, sha256, genes), which is read as it is.
void read_initial_genome(const JsonFields& f, EvolutionConfig& c, const std::string& near_file) {
  const auto& v = f.require("initial_genome");
  if (v.is_null()) {
    c.initial_genome = {};
    return;
  }
  if (v.is_object()) {
    const auto o = f.object("initial_genome");
    o.only({"from", "sha256", "genes"});
    c.initial_genome.from = o.string("from");
    c.initial_genome.sha256 = o.string("sha256");
    c.initial_genome.genes.clear();
    const auto& genes = o.require("genes");
    if (!genes.is_array()) o.fail("genes", "expected an array of numbers");
    for (const auto& x : genes) c.initial_genome.genes.push_back(io::finite_number(x, o.field("genes")));
    return;
  }
  const auto spec = f.path("initial_genome");
  const auto parsed = parse_genome_spec(spec);
  std::string path = spec;  // as found from the config's folder
  if (parsed.baseline.empty()) {
    path = mazes::resolve_path(parsed.file, near_file);
    if (parsed.member != std::string::npos) path += spec.substr(spec.rfind('#'));
  }
  Genome g;
  try {
    g = load_genome(path);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", f.field("initial_genome"), e.what()));
  }
  if (g.kind != c.controller) {
    throw InputError(fmt::format("{}: {} is a genome of kind '{}', the run's kind is '{}'", f.field("initial_genome"),
                                 spec, g.kind, c.controller));
  }
  // Only the params the kind reads must agree (an FFNC genome holds the CPNC's switches at whatever they were).
  const auto& kind = controllers::KindRegistry::instance().get(c.controller);
  const auto theirs = params_to_json(kind.used_params(g.params)), ours = params_to_json(kind.used_params(c.params));
  if (theirs != ours) {
    std::vector<std::string> differ;  // "neurons 4, the run's 9"
    for (const auto& [key, value] : theirs.items()) {
      if (!ours.contains(key) || ours[key] != value)
        differ.push_back(
            fmt::format("{} {}, the run's {}", key, value.dump(), ours.value(key, nlohmann::json()).dump()));
    }
    throw InputError(fmt::format("{}: {} has other params than the run's: {}", f.field("initial_genome"), spec,
                                 fmt::join(differ, "; ")));
  }
  c.initial_genome.from = spec;
  c.initial_genome.sha256 = genome_source_sha256(path, g);
  c.initial_genome.genes = g.genes;
}

}  // namespace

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
  j["starts"] = io::name_of(kStartAssignmentNames, c.starts);
  j["reevaluate_survivors"] = c.reevaluate_survivors;
  // f1_speed only off the paper's F1, so the files (and config hashes) of the paper's F1 keep their bytes.
  engine::put_readings(j, c.episode, false);
  j["seed"] = c.seed;
  j["name"] = c.name;
  j["maze_file"] = c.maze_file;
  if (!c.maze.name.empty()) j["maze"] = mazes::to_json(c.maze);
  j["robot"] = engine::to_json(c.robot);
  if (!c.initial.empty()) j["initial"] = c.initial;
  if (!c.initial_genome.from.empty()) {  // only then, so that other configs keep their bytes and hashes
    j["initial_genome"] = {
        {"from", c.initial_genome.from}, {"sha256", c.initial_genome.sha256}, {"genes", c.initial_genome.genes}};
  }
  put_training(j, c);
  return j;
}

nlohmann::json to_json_with_every_field(const EvolutionConfig& c) {
  nlohmann::json j = to_json(c);
  engine::put_readings(j, c.episode, true);
  if (!j.contains("objectives")) j["objectives"] = {"f1", "f2"};
  j["training_mazes"] = c.training_mazes.empty() ? nlohmann::json::array() : to_json(c.training_mazes);
  j["fresh_mazes"] = to_json(c.fresh_mazes);
  j["curriculum"] = c.curriculum.enabled() ? to_json(c.curriculum) : nlohmann::json(nullptr);
  j["mazes_per_evaluation"] = c.mazes_per_evaluation;
  j["maze_schedule"] = io::name_of(kMazeScheduleNames, c.maze_schedule);
  j["maze_rotate_every"] = c.maze_rotate_every;
  j["aggregate"] = io::name_of(kAggregateNames, c.aggregate);
  j["maze_learning"] = io::name_of(kMazeLearningNames, c.maze_learning);
  j["groups_by"] = io::name_of(kGroupsByNames, c.groups_by);
  j["start_poses"] = io::name_of(kStartPosesNames, c.start_poses);
  j["start_heading_min_deg"] = c.start_heading_min_deg;
  j["start_heading_max_deg"] = c.start_heading_max_deg;
  j["start_jitter_cm"] = c.start_jitter_cm;
  j["start_jitter_deg"] = c.start_jitter_deg;
  j["start_min_path_cm"] = c.start_min_path_cm;
  j["validation_mazes"] = c.validation_mazes.empty() ? nlohmann::json::array() : to_json(c.validation_mazes);
  j["validation_every"] = c.validation_every;
  j["champion"] = io::name_of(kChampionNames, c.champion);
  j["early_stop_patience"] = c.early_stop_patience;
  // null for none (a budget in a file is 1..10^12).
  j["budget_evaluations"] = c.budget_evaluations > 0 ? nlohmann::json(c.budget_evaluations) : nlohmann::json(nullptr);
  put_search(j, c, true);
  j["budget_episodes"] = c.budget_episodes > 0 ? nlohmann::json(c.budget_episodes) : nlohmann::json(nullptr);
  if (!j.contains("initial")) j["initial"] = nlohmann::json::array();
  if (!j.contains("initial_genome")) j["initial_genome"] = nullptr;
  return j;
}

EvolutionConfig config_from_json(const nlohmann::json& j, const std::string& file, EvolutionConfig c) {
  return parse_config(j, file, std::move(c), "");
}

EvolutionConfig config_from_file(const std::string& path) {
  auto c = parse_config(io::read_json_file(path), path, EvolutionConfig{}, path);
  // A curriculum run's folder records the level of each generation beside its config.
  const auto levels = std::filesystem::path(path).parent_path() / "curriculum.csv";
  if (c.curriculum.enabled() && std::filesystem::exists(levels)) c.curriculum_levels = read_curriculum_levels(levels.string());
  return c;
}

namespace {

EvolutionConfig parse_config(const nlohmann::json& j, const std::string& file, EvolutionConfig c,
                             const std::string& near_file) {
  const JsonFields f(j, file);
  f.only(config_fields());
  c.controller = f.string_or("controller", c.controller);
  c.mode = f.choice("mode", kModeNames, c.mode);
  if (f.has("params")) {
    // Start from the current params so a partial "params" object overrides only what it names.
    nlohmann::json merged = params_to_json(c.params);
    merged.update(f.object("params").json());  // object() refuses a non-object, naming the field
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
  c.starts = f.choice("starts", kStartAssignmentNames, c.starts);
  c.reevaluate_survivors = f.boolean_or("reevaluate_survivors", c.reevaluate_survivors);
  c.episode = engine::readings_from(f, c.episode);
  c.seed = f.unsigned_or("seed", c.seed);
  c.name = f.string_or("name", c.name);
  if (f.has("robot")) c.robot = engine::parse_robot_spec(f.require("robot"), file);
  if (f.has("maze")) {
    c.maze = mazes::parse_maze(f.require("maze"), file + ": maze", c.robot.radius);
    c.maze_file = f.string_or("maze_file", c.maze_file);
  } else if (f.has("maze_file") || (c.maze.name.empty() && !listed(f, "training_mazes") && !listed(f, "fresh_mazes"))) {
    c.maze_file = f.path_or("maze_file", c.maze_file);
    try {
      c.maze = mazes::load_maze(mazes::resolve_path(c.maze_file, near_file), c.robot.radius);
    } catch (const InputError& e) {
      if (near_file.empty()) throw;
      throw InputError(fmt::format("{}: {}", f.field("maze_file"), e.what()));
    }
  }
  read_training(f, c, near_file);
  if (f.has("initial")) read_initial(f, file, c);
  if (f.has("initial_genome")) read_initial_genome(f, c, near_file);
  validate(c, file);
  return c;
}

}  // namespace

EvolutionConfig config_from_json(const nlohmann::json& j, const std::string& file) {
  const EvolutionConfig defaults;
  return config_from_json(j, file, defaults);
}

std::string config_hash(const EvolutionConfig& c) { return fmt::format("{:016x}", fnv1a(to_json(c).dump())); }

Environment environment_of(const EvolutionConfig& c) { return {c.robot, c.episode, c.maze_file, config_hash(c)}; }

}  // namespace evonav::evolution
