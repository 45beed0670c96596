// The run config that the search algorithms' tests start from: an FFNC on SOOP-F2 in the paper's training maze,
// 20 members, 6 generations of 60 steps, with openai_es (a test sets its own algorithm and settings).
#pragma once

#include "evolution/config.hpp"
#include "mazes/maze.hpp"
#include "test_util.hpp"

namespace evonav::testing {

inline evolution::EvolutionConfig es_config() {
  evolution::EvolutionConfig c;
  c.controller = "ffnc";
  c.mode = evolution::Mode::soop_f2;
  c.algorithm = "openai_es";
  c.population = 20;
  c.groups = 1;
  c.generations_phase1 = 0;
  c.generations_phase2 = 6;
  c.episode.max_steps = 60;
  c.maze_file = source("mazes/training.json");
  c.maze = mazes::load_maze(c.maze_file);
  return c;
}

}  // namespace evonav::testing
