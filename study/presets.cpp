// The experiment presets (experiment.hpp): the paper's numbers and the readings the studies recommend.
#include "study/experiment.hpp"

#include "io/json_fields.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace evonav::study {

using evolution::Mode;
using io::InputError;

ExperimentConfig experiment_preset(const std::string& name) {
  ExperimentConfig c;
  c.preset = name;
  if (name == "paper") return c;
  if (name == "quick") {
    c.runs = 4;
    c.run.generations_phase1 = 10;
    c.run.generations_phase2 = 40;
    c.adaptation_runs = 2;
    return c;
  }
  if (name == "tiny") {
    c.runs = 2;
    c.run.population = 8;
    c.run.groups = 2;
    c.run.generations_phase1 = 2;
    c.run.generations_phase2 = 3;
    c.run.episode.max_steps = 40;
    c.test_steps = 100;
    c.adaptation_runs = 1;
    return c;
  }
  if (name == "generalise") {
    // The regime docs/generalisation/REPORT.md recommends (R1, chosen on validation by the pre-registered rule): K = 4
    // of the 20 training mazes of mazes/sets/generalisation.json, a new sample every 10 generations, objectives
    // averaged, random start poses. The mazes themselves are loaded by the caller (they are bundled data).
    c.run.mazes_per_evaluation = 4;
    c.run.maze_schedule = evolution::MazeSchedule::rotate;
    c.run.maze_rotate_every = 10;
    c.run.aggregate = evolution::Aggregate::mean;
    c.run.start_poses = evolution::StartPoses::random;
    return c;
  }
  if (name == "generalist") {
    // Study III's winning arm for the kinds it keeps from Study II (docs/generalisation/study-3/PLAN.md, REPORT.md):
    // SOOP on one objective, its run from generalist_run() over the caller's copy of the study's maze set, each
    // kind's runs warm-started from its imitation of wall_follow (initial_genomes, the caller's copies of the
    // study's students), tested on the set's test and out-of-family splits beside the baselines.
    c.runs = 10;
    c.controllers = {"cpnc", "ffnc", "elman"};
    c.modes = {Mode::soop};
    c.adaptation_runs = 0;
    c.adaptation_modes = {Mode::soop};
    c.baselines = {"wall_follow", "bug"};
    c.run.mode = Mode::soop;
    return c;
  }
  throw InputError(fmt::format("--preset {}: unknown (allowed: paper, quick, tiny, generalise, generalist)", name));
}

nlohmann::json generalist_run(const std::string& set_file) {
  const auto split = [&](const char* s) { return set_file + ":" + s; };
  const nlohmann::json exclude = {split("test"), split("ood"), split("imitation")};
  return {{"mode", "soop"},
          {"objectives", {"progress"}},
          {"algorithm", "cmaes"},
          {"budget_episodes", 300000},
          {"population", 56},
          {"groups", 4},
          {"generations_phase1", 0},
          {"generations_phase2", 100000},
          {"max_steps", 400},
          {"maze_schedule", "fresh"},
          {"mazes_per_evaluation", 8},
          {"fresh_mazes",
           {{{"family", "grid"}, {"params", {{"cell", 12}}}, {"seeds", {8000000, 8999999}}, {"exclude", exclude}},
            {{"family", "rooms"}, {"seeds", {8000000, 8999999}}, {"exclude", exclude}}}},
          {"start_poses", "random"},
          {"start_min_path_cm", 20},
          {"validation_mazes", split("validation")},
          {"validation_every", 10},
          {"champion", "validation"}};
}

}  // namespace evonav::study
