#include "evolution/config.hpp"

#include "evolution/genome.hpp"
#include "evolution/search/restarts.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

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
    case Mode::soop: break;  // its objective is the config's, not F1 or F2 (Evolution::selection_objectives)
  }
  return {};
}

std::vector<mazes::Maze> EvolutionConfig::training_set() const { return training_schedule(*this).training_set(); }

int EvolutionConfig::mazes_per_evaluation_or_all() const {
  return training_schedule(*this).mazes_per_evaluation_or_all();  // fresh: its K (validate refuses 0)
}

int EvolutionConfig::start_slots() const {
  return start_poses == StartPoses::random ? groups : static_cast<int>(std::max<std::size_t>(1, maze.starts.size()));
}

StartSampling EvolutionConfig::start_sampling() const {
  StartSampling s;
  s.poses = start_poses;
  s.heading_min_deg = start_heading_min_deg;
  s.heading_max_deg = start_heading_max_deg;
  s.jitter_cm = start_jitter_cm;
  s.jitter_deg = start_jitter_deg;
  s.min_path_cm = start_min_path_cm;
  s.radius = robot.radius;
  s.touch_radius = robot.touch_radius;
  return s;
}

std::vector<std::string> extra_objectives(const EvolutionConfig& c) {
  std::vector<std::string> out;
  for (const auto& n : c.episode.objectives) {
    if (n != "f1" && n != "f2") out.push_back(n);
  }
  return out;
}

std::vector<std::string> inapplicable_settings(const EvolutionConfig& c) {
  const EvolutionConfig d;
  std::vector<std::string> out;
  const auto note = [&](bool set, bool applies, const std::string& what, const std::string& why) {
    if (set && !applies) out.push_back(what + " has no effect: " + why);
  };
  // The settings of a group that were set (by name), so that a warning names those and not the whole group.
  using Fields = std::initializer_list<std::pair<const char*, bool>>;
  const auto set_of = [](Fields fields) {
    std::vector<std::string> names;
    for (const auto& [name, set] : fields) {
      if (set) names.push_back(name);
    }
    return names;
  };
  const auto note_group = [&](Fields fields, bool applies, const std::string& why_one, const std::string& why_many) {
    const auto names = set_of(fields);
    if (names.empty() || applies) return;
    out.push_back(fmt::format("{} {} no effect: {}", fmt::join(names, ", "), names.size() == 1 ? "has" : "have",
                              names.size() == 1 ? why_one : why_many));
  };
  const bool several = c.training_mazes.size() > 1 || !c.fresh_mazes.empty();
  note(c.maze_schedule != d.maze_schedule, several,
       fmt::format("maze_schedule={}", io::name_of(kMazeScheduleNames, c.maze_schedule)),
       "the run trains on one maze (give training_mazes)");
  note(c.mazes_per_evaluation != d.mazes_per_evaluation, several,
       fmt::format("mazes_per_evaluation={}", c.mazes_per_evaluation), "the run trains on one maze");
  note(c.maze_rotate_every != d.maze_rotate_every, several && c.maze_schedule == MazeSchedule::rotate,
       fmt::format("maze_rotate_every={}", c.maze_rotate_every), "it counts only with maze_schedule=rotate");
  note(c.aggregate != d.aggregate, several && c.mazes_per_evaluation_or_all() > 1,
       fmt::format("aggregate={}", io::name_of(kAggregateNames, c.aggregate)),
       "an evaluation uses one maze, so there is nothing to aggregate");
  note_group({{"start_heading_min_deg", c.start_heading_min_deg != d.start_heading_min_deg},
              {"start_heading_max_deg", c.start_heading_max_deg != d.start_heading_max_deg}},
             c.start_poses == StartPoses::random, "it counts only with start_poses=random",
             "they count only with start_poses=random");
  note(c.start_min_path_cm > 0.0, c.start_poses == StartPoses::random, "start_min_path_cm",
       "it counts only with start_poses=random");
  note_group({{"start_jitter_cm", c.start_jitter_cm > 0.0}, {"start_jitter_deg", c.start_jitter_deg > 0.0}},
             c.start_poses == StartPoses::fixed, "start_poses=random draws every pose anew",
             "start_poses=random draws every pose anew");
  const auto* kind = controllers::KindRegistry::instance().find(c.controller);
  note(c.maze_learning != d.maze_learning, kind && kind->learns(),
       fmt::format("maze_learning={}", io::name_of(kMazeLearningNames, c.maze_learning)),
       fmt::format("the controller kind {} has no lifetime learning", c.controller));
  const bool validated = !c.validation_mazes.empty();
  note(c.validation_every != d.validation_every, validated, fmt::format("validation_every={}", c.validation_every),
       "the run has no validation_mazes");
  note(c.champion != d.champion, validated, fmt::format("champion={}", io::name_of(kChampionNames, c.champion)),
       "the run has no validation_mazes");
  note(c.early_stop_patience != d.early_stop_patience, validated,
       fmt::format("early_stop_patience={}", c.early_stop_patience), "the run has no validation_mazes");
  // The search settings that the run's algorithm does not read (the algorithms declare what they read).
  for (auto& line : unread_search_settings(c.search, c.algorithm)) out.push_back(std::move(line));
  return out;
}

TrainingSchedule training_schedule(const EvolutionConfig& c) {
  TrainingSchedule t;
  t.seed = c.seed;
  t.radius = c.robot.radius;
  t.touch_radius = c.robot.touch_radius;
  t.maze = &c.maze;
  t.training = &c.training_mazes.mazes;
  t.fresh = &c.fresh_mazes;
  t.validation = &c.validation_mazes.mazes;
  t.curriculum = &c.curriculum;
  t.curriculum_levels = &c.curriculum_levels;
  t.mazes_per_evaluation = c.mazes_per_evaluation;
  t.maze_schedule = c.maze_schedule;
  t.rotate_every = c.maze_rotate_every;
  t.starts = c.start_sampling();
  t.slots = c.start_slots();
  t.assignment = c.starts;
  t.groups_by = c.groups_by;
  t.phase1_generations = c.generations_phase1;
  return t;
}

SearchSetup search_setup(const EvolutionConfig& c, const std::vector<controllers::GeneBounds>& bounds,
                         const std::vector<controllers::GeneBounds>& initial) {
  SearchSetup s;
  s.settings = c.search;
  s.bounds = bounds;
  s.initial = initial;
  s.seed = c.seed;
  s.population = c.population;
  s.breeding = {c.crossover_phase2, c.eta_c, c.eta_m, c.mutation_probability};
  s.episodes_per_evaluation = episodes_per_evaluation(c);
  s.start = c.initial_genome.genes;
  return s;
}

long long episodes_per_evaluation(const EvolutionConfig& c) {
  const auto* kind = controllers::KindRegistry::instance().find(c.controller);
  return (kind && kind->learns() ? 2LL : 1LL) * (c.starts == StartAssignment::all ? c.start_slots() : 1) *
         c.mazes_per_evaluation_or_all();
}

double estimated_steps(const EvolutionConfig& c) {
  const auto* kind = controllers::KindRegistry::instance().find(c.controller);
  const double episodes = (kind && kind->learns() ? 2.0 : 1.0) *
                          (c.starts == StartAssignment::all ? static_cast<double>(c.start_slots()) : 1.0) *
                          c.mazes_per_evaluation_or_all();
  const double evaluations =
      static_cast<double>(c.population) * (c.generations() + 1.0) * (c.reevaluate_survivors ? 2.0 : 1.0);
  return evaluations * episodes * c.episode.max_steps;
}

namespace {

// The checks of what a run selects on and how long it may run: mode soop's one objective, validation's needs, the
// budgets.
void validate_selection(const EvolutionConfig& c, const std::string& where) {
  if (c.algorithm != "nsga2") {
    const auto* search = SearchRegistry::instance().find(c.algorithm);
    if (search == nullptr) {
      throw InputError(fmt::format("{}: algorithm: '{}' is unknown (allowed: nsga2, {})", where, c.algorithm,
                                   SearchRegistry::instance().known()));
    }
    search->check(c.search, c.population, c.mode == Mode::moop, where);
  }
  const auto* factory = SearchRegistry::instance().find(c.algorithm);
  bool restarts = false;  // whether the algorithm declares the setting
  for (const auto& s : factory ? factory->settings() : std::vector<SearchSetting>{})
    restarts = restarts || s.name == "restarts";
  check_restarts(c.search, c.algorithm, restarts, !c.validation_mazes.empty(), where);
  if (c.mode == Mode::soop && c.episode.objectives.size() != 1) {
    throw InputError(
        fmt::format("{}: mode: 'soop' selects on one objective: give objectives as a list of one name "
                    "(e.g. [\"f2_geodesic\"]), not {}",
                    where, c.episode.objectives.size()));
  }
  if (c.champion == Champion::validation && c.validation_mazes.empty()) {
    throw InputError(fmt::format("{}: champion: 'validation' needs validation_mazes", where));
  }
  if (c.early_stop_patience > 0 && c.validation_mazes.empty()) {
    throw InputError(fmt::format("{}: early_stop_patience: needs validation_mazes", where));
  }
  // Generation 1: NSGA-II's random population and its offspring; another algorithm's one population.
  const long long first = (c.algorithm == "nsga2" ? 2LL : 1LL) * c.population;
  if (c.budget_evaluations > 0 && c.budget_evaluations < first) {
    throw InputError(fmt::format(
        "{}: budget_evaluations: {} is less than the first generation's {} evaluations "
        "(population {}{})",
        where, c.budget_evaluations, first, c.population, c.algorithm == "nsga2" ? " and as many offspring" : ""));
  }
  if (c.budget_episodes > 0 && c.budget_episodes < first * episodes_per_evaluation(c)) {
    throw InputError(fmt::format("{}: budget_episodes: {} is less than the first generation's {} episodes", where,
                                 c.budget_episodes, first * episodes_per_evaluation(c)));
  }
}

// Group g's phase-1 evaluation under groups_by maze runs every slot of one maze where phase 2 runs one slot of K
// mazes: the counts of episodes (and so the budgets) agree only when there are as many slots as mazes.
void validate_groups_by(const EvolutionConfig& c, const std::string& where) {
  if (c.groups_by != GroupsBy::maze) return;
  const int slots = c.start_slots(), k = c.mazes_per_evaluation_or_all();
  if (c.algorithm != "nsga2" || c.starts != StartAssignment::inherit || slots != k || k < 2) {
    throw InputError(fmt::format(
        "{}: groups_by: 'maze' needs algorithm nsga2, starts 'inherit' and as many start slots as mazes per "
        "evaluation, at least 2 (this run: algorithm {}, starts {}, {} slot{}, {} maze{})",
        where, c.algorithm, io::name_of(kStartAssignmentNames, c.starts), slots, slots == 1 ? "" : "s", k,
        k == 1 ? "" : "s"));
  }
}

// The training mazes: fresh or listed, K, and the start slots they give.
void validate_mazes(const EvolutionConfig& c, const std::string& where) {
  const bool fresh = c.maze_schedule == MazeSchedule::fresh;
  if (fresh != !c.fresh_mazes.empty()) {
    throw InputError(
        fmt::format("{}: maze_schedule: 'fresh' goes with fresh_mazes, and fresh_mazes with 'fresh'", where));
  }
  if (c.curriculum.enabled() && !fresh) {
    throw InputError(
        fmt::format("{}: curriculum: goes with maze_schedule 'fresh' (it chooses among fresh mazes)", where));
  }
  if (fresh && !c.training_mazes.empty())
    throw InputError(fmt::format("{}: fresh_mazes: give fresh_mazes or training_mazes, not both", where));
  if (fresh && (c.mazes_per_evaluation < 1 || c.mazes_per_evaluation > 1000)) {
    throw InputError(fmt::format("{}: mazes_per_evaluation: {} is out of range (fresh mazes: 1 to 1000 a generation)",
                                 where, c.mazes_per_evaluation));
  }
  const int n = fresh ? 1000 : c.training_mazes.empty() ? 1 : static_cast<int>(c.training_mazes.size());
  if (c.mazes_per_evaluation < 0 || c.mazes_per_evaluation > n) {
    throw InputError(
        fmt::format("{}: mazes_per_evaluation: {} is out of range (allowed: 0 for all, or 1 to the {} "
                    "training maze{})",
                    where, c.mazes_per_evaluation, n, n == 1 ? "" : "s"));
  }
  for (std::size_t i = 0; i < c.training_mazes.size(); ++i) {
    if (c.training_mazes.mazes[i].starts.empty() && c.start_poses == StartPoses::fixed) {
      throw InputError(fmt::format("{}: training_mazes: {} has no start (allowed with start_poses random only)", where,
                                   c.training_mazes.sources[i]));
    }
  }
  validate_groups_by(c, where);
}

}  // namespace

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
  validate_mazes(c, where);
  if (c.start_heading_min_deg >= c.start_heading_max_deg) {
    throw InputError(fmt::format("{}: start_heading_min_deg: {} must be below start_heading_max_deg {}", where,
                                 c.start_heading_min_deg, c.start_heading_max_deg));
  }
  if (!c.validation_mazes.empty())
    mazes::check_disjoint(c.training_set(), c.validation_mazes, where + ": validation_mazes");
  validate_selection(c, where);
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
  if (!c.initial_genome.from.empty()) {
    if (!c.initial.empty()) {
      throw InputError(
          fmt::format("{}: initial_genome: give initial (a whole first population) or initial_genome, "
                      "not both",
                      where));
    }
    Genome g;
    g.kind = c.controller;
    g.params = c.params;
    g.genes = c.initial_genome.genes;
    validate(g, fmt::format("{}: initial_genome ({})", where, c.initial_genome.from));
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
