// Every number and switch of an evolution run (SPEC 6), with the paper's defaults. Its JSON form (config files,
// RUN/config.json, `evonav config defaults`) is in config_file.hpp.
#pragma once

#include "controllers/kind.hpp"
#include "engine/episode.hpp"
#include "engine/robot.hpp"
#include "evolution/curriculum.hpp"
#include "evolution/fresh.hpp"
#include "evolution/schedule.hpp"
#include "evolution/search/search.hpp"
#include "evolution/training.hpp"
#include "io/enum_names.hpp"
#include "mazes/maze.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace evonav::evolution {

// soop: a single objective, the one entry of the config's `objectives` (f2_geodesic, progress, reach, ...).
enum class Mode { moop, soop_f1, soop_f2, soop };
inline constexpr io::EnumNames<Mode, 4> kModeNames{
    {{Mode::moop, "moop"}, {Mode::soop_f1, "soop-f1"}, {Mode::soop_f2, "soop-f2"}, {Mode::soop, "soop"}}};

// A warm start: where the genome came from (a genome file, FILE#K or baseline:NAME, as given), the SHA-256 of that
// file's bytes (of the baseline's genome text for a baseline), and its genes. The evolution strategies take the genes
// as their first mean; NSGA-II, novelty and MAP-Elites start from a population of the genome and its mutants (each
// gene mutated as a child's is, stream "initial"). Empty `from`: none.
struct WarmStart {
  std::string from, sha256;
  std::vector<double> genes;
  bool operator==(const WarmStart&) const = default;
};

struct EvolutionConfig {
  std::string controller = "cpnc";
  Mode mode = Mode::moop;
  controllers::ControllerParams params;
  int population = 56;
  int groups = 4;  // phase 1: group g evolves on its own from start g (mod the maze's starts)
  int generations_phase1 = 50;
  int generations_phase2 = 250;
  double crossover_phase1 = 1.0;  // CPNC: per pair of parents; plain SBX: per pair of parents
  double crossover_phase2 = 0.5;  // CPNC: per class-matched neuron pair; plain SBX: per pair of parents
  double eta_c = 20.0;
  double eta_m = 20.0;
  double mutation_probability = 0.0;                  // per mutable gene; 0 means 1 / (number of mutable genes) (A13)
  engine::EpisodeReadings episode;                    // max_steps, H, A29 on_contact, f1_speed (flat in the JSON)
  StartAssignment starts = StartAssignment::inherit;  // A15 switch
  bool reevaluate_survivors = false;                  // A19 switch
  std::uint64_t seed = 1;
  std::string name = "run";  // label written into the origin of saved genomes
  std::string maze_file = "mazes/training.json";
  mazes::Maze maze;  // loaded from maze_file (and embedded in RUN/config.json)
  engine::RobotSpec robot;
  // Training beyond one maze (training.hpp). With training_mazes empty, `maze` is the one training maze; otherwise
  // `maze` and `maze_file` are the list's first (the maze a genome's environment names).
  mazes::MazeList training_mazes;
  // maze_schedule fresh: the sources its mazes are generated from (`maze` is then their first seed's maze, which
  // gives the start slots and the genomes' environment, not a training maze unless a generation draws it).
  std::vector<FreshSource> fresh_mazes;
  // maze_schedule fresh: levels of a maze measure the run advances through (curriculum.hpp); none by default.
  Curriculum curriculum;
  // Not a config field: the level of each generation (index generation - 1) of a curriculum run, read with the run
  // folder's config.json from its curriculum.csv, so that replays make a generation's mazes again.
  std::vector<int> curriculum_levels;
  int mazes_per_evaluation = 0;  // K: training mazes per evaluation; 0 means all of them
  MazeSchedule maze_schedule = MazeSchedule::fixed;
  int maze_rotate_every = 10;  // generations per sample (rotate)
  Aggregate aggregate = Aggregate::mean;
  MazeLearning maze_learning = MazeLearning::reset;  // a learning kind over several mazes (training.hpp)
  GroupsBy groups_by = GroupsBy::start;               // phase-1 groups over several mazes (training.hpp)
  StartPoses start_poses = StartPoses::fixed;
  double start_heading_min_deg = -180.0, start_heading_max_deg = 180.0;  // random
  double start_jitter_cm = 0.0, start_jitter_deg = 0.0;                  // fixed
  double start_min_path_cm = 0.0;  // random: the least shortest path from a start to every target (0: none)
  // Validation (training.hpp): every validation_every generations (and at the last) the front (MOOP) or the best
  // individual (SOOP) is evaluated on these mazes; `champion` chooses what the run's genome files name, and
  // early_stop_patience > 0 ends the run after that many validations without a better validated champion.
  mazes::MazeList validation_mazes;
  int validation_every = 10;
  Champion champion = Champion::train;
  int early_stop_patience = 0;
  // A budget (0: none; else 1..10^12): the run ends before the first generation that would take its count of
  // evaluations past budget_evaluations, or of training episodes past budget_episodes (episodes_per_evaluation).
  long long budget_evaluations = 0;
  long long budget_episodes = 0;
  // The search algorithm: `nsga2` (the paper's, SPEC 6), or one of evolution/search/ (openai_es, cmaes, xnes,
  // novelty, map_elites), and the settings those declare (each in its own file), by name: search.number("es_sigma").
  std::string algorithm = "nsga2";
  SearchSettings search = default_search_settings();
  // Optional initial population (genes per member) instead of random genomes, e.g. pre-trained controllers for the
  // adaptation study; its size must equal `population`.
  std::vector<std::vector<double>> initial;
  // A warm start (initial_genome): the genome the search starts from, as read when the run was configured.
  WarmStart initial_genome;

  int generations() const { return generations_phase1 + generations_phase2; }
  bool budgeted() const { return budget_evaluations > 0 || budget_episodes > 0; }
  // The mazes an evaluation chooses from: training_mazes, or `maze` alone.
  std::vector<mazes::Maze> training_set() const;
  int mazes_per_evaluation_or_all() const;
  // The start slots of a maze: the first maze's starts (fixed) or one per group (random).
  int start_slots() const;
  StartSampling start_sampling() const;
  // The episode options of a scored training episode: its readings, and the conduct counts when the search's
  // descriptor is wall_and_heading.
  engine::EpisodeOptions episode_options() const {
    engine::EpisodeOptions o(episode);
    o.conduct = search.choice("behaviour") == "wall_and_heading";
    return o;
  }
  std::string case_name() const;  // "cpnc-moop", ...
};

inline std::string to_string(Mode m) { return io::name_of(kModeNames, m); }
// "cpnc-moop", ...: the name of a (controller, mode) case.
std::string case_name(const std::string& controller, Mode m);
// The objectives NSGA-II minimises for a mode (paper 3.5): moop (-F1, -F2); a SOOP holds the other at 0.
std::vector<double> selection_objectives(Mode m, double f1, double f2);
// Throws std::invalid_argument listing the allowed modes.
inline Mode mode_from_string(const std::string& s) { return io::value_of(kModeNames, s, "mode"); }

// The config's objectives besides F1 and F2, in order (what Evaluation::extra and Individual::extra hold).
std::vector<std::string> extra_objectives(const EvolutionConfig& c);

// A line per setting that is not its default but cannot change this run ("maze_schedule=rotate has no effect: the
// run trains on one maze"), for a warning: study plans share configs between kinds, so such settings are allowed.
std::vector<std::string> inapplicable_settings(const EvolutionConfig& c);

// The run's training schedule, viewing `c`'s maze lists (so `c` must outlive it).
TrainingSchedule training_schedule(const EvolutionConfig& c);

// What the run's search algorithm is built from: its settings, these bounds, the run's seed and population, and
// the run's breeding operator (crossover_phase2, eta_c, eta_m, mutation_probability).
SearchSetup search_setup(const EvolutionConfig& c, const std::vector<controllers::GeneBounds>& bounds,
                         const std::vector<controllers::GeneBounds>& initial);

// The training episodes one evaluation runs: an Interact #a and #b per maze and start for a learning kind, #b alone
// otherwise, over the mazes_per_evaluation mazes and, with `starts: all`, every start slot. Validation is not counted.
long long episodes_per_evaluation(const EvolutionConfig& c);

// Control steps a run may simulate at most (population x evaluations x episodes x max_steps).
double estimated_steps(const EvolutionConfig& c);
// Resource guards: a run above this many control steps (days of CPU) or this much memory is refused up front.
inline constexpr double kMaxRunSteps = 2e11;
inline constexpr double kMaxRunBytes = 4e9;

// Checks the whole config (ranges, kind, groups vs population, resource guards); throws io::InputError naming
// the field.
void validate(const EvolutionConfig& c, const std::string& where);

}  // namespace evonav::evolution
