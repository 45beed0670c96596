// A run's training schedule: the mazes its individuals are scored in and the start slots they are scored from,
// generation by generation (training.hpp gives the rules). It is built from the run config (training_schedule,
// config.hpp), a fresh run's made ready once (prepare_fresh, epochs.hpp), and handed to the epochs and their sampling
// in place of the whole config. It views the config's maze lists, which must outlive it; everything else it holds by
// value or shares.
#pragma once

#include "evolution/curriculum.hpp"
#include "evolution/fresh.hpp"
#include "evolution/training.hpp"
#include "mazes/maze.hpp"

#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace evonav::evolution {

struct TrainingSchedule {
  std::uint64_t seed = 1;
  double radius = 0.0, touch_radius = 0.0;  // the robot's, which made mazes and drawn poses are for
  // The mazes: the one maze (no training list), the training list, the fresh sources, the validation mazes a fresh
  // sample keeps clear of, and a curriculum with the levels a run recorded (for replays).
  const mazes::Maze* maze = nullptr;
  const std::vector<mazes::Maze>* training = nullptr;
  const std::vector<FreshSource>* fresh = nullptr;
  const std::vector<mazes::Maze>* validation = nullptr;
  const Curriculum* curriculum = nullptr;
  const std::vector<int>* curriculum_levels = nullptr;
  // The epochs: K mazes an evaluation, drawn by `maze_schedule` every `rotate_every` generations (rotate).
  int mazes_per_evaluation = 0;  // K as configured: 0 means every maze of the list
  MazeSchedule maze_schedule = MazeSchedule::fixed;
  int rotate_every = 10;
  // The starts: how a maze's slots are posed, how many there are, which an individual is scored from (A15), and
  // what a phase-1 group holds fixed.
  StartSampling starts;
  int slots = 1;
  StartAssignment assignment = StartAssignment::inherit;
  GroupsBy groups_by = GroupsBy::start;
  int phase1_generations = 0;
  // A fresh run's geometry that no fresh maze may have (fresh_exclusions) and its curriculum's levels
  // (curriculum_bands), made once by prepare_fresh (epochs.hpp) before its epochs are sampled.
  std::shared_ptr<const std::set<std::string>> excluded;
  std::shared_ptr<const std::vector<Band>> bands;

  bool is_fresh() const { return !fresh->empty(); }
  // Whether the run scores in its one maze from that maze's fixed starts (no list, no drawn or jittered poses).
  bool plain() const { return training->empty() && fresh->empty() && !starts.varied(); }
  // The list an epoch draws from: the training list, or the one maze.
  std::vector<mazes::Maze> training_set() const { return training->empty() ? std::vector{*maze} : *training; }
  int mazes_per_evaluation_or_all() const {
    const int n = training->empty() ? 1 : static_cast<int>(training->size());
    return mazes_per_evaluation > 0 ? mazes_per_evaluation : n;
  }
  // The sample epoch of generation g (1-based).
  int epoch_of(int generation) const { return sample_epoch(maze_schedule, rotate_every, generation); }
};

}  // namespace evonav::evolution
