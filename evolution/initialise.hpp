// A20 `kohonen_init = sampled`: the first prototypes of a CPNC are sensor vectors the robot really reads. One
// episode of random wheels (each pair uniform in [-max_wheel, max_wheel], held for `hold` steps, drawn from the
// caller's stream) is run from the individual's start in the maze being evolved in, and each prototype is one of
// the recorded inputs, picked at random (distinct steps while there are enough of them).
#pragma once

#include "controllers/controller.hpp"
#include "engine/episode.hpp"
#include "evolution/random.hpp"

#include <span>
#include <vector>

namespace evonav::evolution {

// The inputs read at every step of one random-wheel episode (the colliding step's included).
std::vector<controllers::Inputs> random_wheel_inputs(const mazes::Maze& maze, const engine::RobotSpec& robot,
                                                     engine::EpisodeOptions options, const engine::Pose& start,
                                                     Rng& rng, int steps = 200, int hold = 10);

// Overwrites the first `prototypes` blocks of kInputs genes with inputs picked from `recorded`.
void sample_prototypes(std::span<double> genes, int prototypes, const std::vector<controllers::Inputs>& recorded,
                       Rng& rng);

}  // namespace evonav::evolution
