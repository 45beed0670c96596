// A check shared by the controller kinds' tests: an evolution run of a kind keeps its bytes at 1 and 2 threads.
#pragma once

#include "evolution/run.hpp"
#include "mazes/maze.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <filesystem>
#include <string>

namespace evonav::testing {

// A tiny run of `kind` with `neurons` in the paper's training maze (8 individuals, 1 + 2 generations, 40 steps),
// once at one thread and once at two, into TempDir()/evonav_NAME_one and _two: their run files must be equal.
inline void expect_run_bytes_at_one_and_two_threads(const std::string& kind, int neurons) {
  evolution::EvolutionConfig c;
  c.controller = kind;
  c.params.neurons = neurons;
  c.generations_phase1 = 1;
  c.generations_phase2 = 2;
  c.population = 8;
  c.groups = 2;
  c.episode.max_steps = 40;
  c.maze_file = source("mazes/training.json");
  c.maze = mazes::load_maze(c.maze_file);
  const auto base = ::testing::TempDir() + "evonav_" + kind + "_";
  for (const char* d : {"one", "two"}) std::filesystem::remove_all(base + d);
  {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
    ASSERT_TRUE(evolution::start_run(base + "one", c));
  }
  {
    tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
    ASSERT_TRUE(evolution::start_run(base + "two", c));
  }
  for (const char* f : {"generations.csv", "summary.csv", "population.json", "best_f2.json"})
    EXPECT_EQ(slurp(base + "one/" + f), slurp(base + "two/" + f)) << f;
}

}  // namespace evonav::testing
