// The tests that both covariance-adapting evolution strategies (cmaes, xnes) pass through the ask/tell interface: on
// a sphere and on an ill-conditioned ellipsoid whose optimum is known, within the genes' bounds, and with their state
// carried across a resume. test_cmaes.cpp and test_xnes.cpp run them, each for its algorithm.
#pragma once

#include "evolution/config.hpp"
#include "evolution/search/search.hpp"
#include "mazes/maze.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace evonav::testing::strategies {

using namespace evonav::evolution;

const std::vector<double> kOptimum = {0.3, -0.5, 0.1, 0.7, -0.2};

// sum_i s_i (x_i - x*_i)^2 with s_i = 10^(c i / 4): c = 0 is the sphere, c = 6 a condition number of 10^6.
inline double ellipsoid(const std::vector<double>& x, double c) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    s += std::pow(10.0, c * static_cast<double>(i) / 4.0) * (x[i] - kOptimum[i]) * (x[i] - kOptimum[i]);
  return s;
}

inline EvolutionConfig strategy(const std::string& name) {
  EvolutionConfig c;
  c.controller = "ffnc";
  c.mode = Mode::soop_f2;
  c.algorithm = name;
  c.population = 20;
  c.groups = 1;
  c.search.set("es_initial_sigma", 0.3);
  c.maze_file = evonav::testing::source("mazes/training.json");
  c.maze = evonav::mazes::load_maze(c.maze_file);
  return c;
}

// The best value of the last generation after `generations`, minimising `f` (the strategies maximise -f).
inline double minimise(SearchAlgorithm& s, int generations, double c) {
  double best = 0.0;
  for (int g = 1; g <= generations; ++g) {
    const auto xs = s.ask(g);
    EXPECT_EQ(xs.size(), 20u);
    std::vector<double> fit;
    best = 1e300;
    for (const auto& x : xs) {
      for (double v : x) EXPECT_TRUE(v >= -1.0 && v <= 1.0);
      fit.push_back(-ellipsoid(x, c));
      best = std::min(best, -fit.back());
    }
    s.tell(fit, {});
  }
  return best;
}

class Strategy : public ::testing::TestWithParam<const char*> {};

TEST_P(Strategy, FindsTheOptimumOfASphere) {
  const std::vector<evonav::controllers::GeneBounds> box(5, {-1.0, 1.0});
  auto s = SearchRegistry::instance().get(GetParam()).make(search_setup(strategy(GetParam()), box, box));
  // From a random start in [-1, 1]^5 (a mean value near 1) to within 1e-4 of the optimum in 150 generations of 20.
  EXPECT_LT(minimise(*s, 150, 0.0), 1e-8);
  const auto mean = s->state().at("mean");
  for (std::size_t i = 0; i < kOptimum.size(); ++i) EXPECT_NEAR(mean[i].get<double>(), kOptimum[i], 1e-4) << i;
}

TEST_P(Strategy, LearnsTheShapeOfAnIllConditionedEllipsoid) {
  // A condition number of 10^6: a strategy with one step size for every axis stalls; one that adapts its
  // covariance reaches 1e-8 within 400 generations.
  const std::vector<evonav::controllers::GeneBounds> box(5, {-1.0, 1.0});
  auto s = SearchRegistry::instance().get(GetParam()).make(search_setup(strategy(GetParam()), box, box));
  EXPECT_LT(minimise(*s, 400, 6.0), 1e-8);
}

TEST_P(Strategy, ItsStateCarriesTheSearchAcrossAResume) {
  const std::vector<evonav::controllers::GeneBounds> box(5, {-1.0, 1.0});
  const auto& factory = SearchRegistry::instance().get(GetParam());
  auto s = factory.make(search_setup(strategy(GetParam()), box, box));
  minimise(*s, 30, 2.0);
  auto copy = factory.make(search_setup(strategy(GetParam()), box, box));
  copy->restore(nlohmann::json::parse(s->state().dump()));  // through the checkpoint's text
  EXPECT_EQ(copy->ask(31), s->ask(31));
  EXPECT_NE(input_error([&] {
              copy->restore({{"algorithm", "openai_es"}});
            }).find("expected '" + std::string(GetParam())),
            std::string::npos);
  auto bad = s->state();
  bad["mean"] = {1.0, 2.0};
  EXPECT_NE(input_error([&] { copy->restore(bad); }).find("mean: expected 5 numbers"), std::string::npos);
}

TEST_P(Strategy, SearchesOnOneObjectiveOnly) {
  auto c = strategy(GetParam());
  c.mode = Mode::moop;
  EXPECT_NE(input_error([&] { validate(c, "c.json"); }).find("searches on one objective"), std::string::npos);
  c = strategy(GetParam());
  c.population = 3;
  c.groups = 1;
  EXPECT_NE(input_error([&] { validate(c, "c.json"); }).find("population: 3 is too small"), std::string::npos);
}

}  // namespace evonav::testing::strategies
