// What a CPNC's Kohonen layer does in one episode (`evonav genome inspect`): for each neuron, the steps it won,
// the wheel speeds it commands, how close its prototype comes to any input the robot read, and whether it is
// dead (won no step). With `learn`, an Interact #a runs first and the frozen episode after it is inspected
// (the scored episode), with the learnt prototypes.
#pragma once

#include "engine/episode.hpp"
#include "evolution/genome.hpp"

#include <vector>

namespace evonav::evolution {

struct NeuronReport {
  int neuron = 0;
  int steps_won = 0;
  double share = 0.0;  // of the steps made
  double wheel_left = 0.0, wheel_right = 0.0;
  double nearest_input = 0.0;  // Euclidean distance from the prototype to the nearest input read
  bool dead = false;
  std::vector<double> prototype;  // 8 IR values, then 8 target values
};

struct GenomeInspection {
  engine::EpisodeResult episode;  // recorded
  engine::ClusterStats stats;
  std::vector<NeuronReport> neurons;
};

// Throws io::InputError if the genome's kind has no classes.
GenomeInspection inspect_genome(const Genome& g, const mazes::Maze& maze, const engine::RobotSpec& robot,
                                const engine::Pose& start, engine::EpisodeOptions options, bool learn);

}  // namespace evonav::evolution
