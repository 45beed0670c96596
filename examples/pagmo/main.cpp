// evonav as a pagmo2 problem: an FFNC's genes to (-F1, -F2), the mean over the training maze's four starts, with
// bounds from the kind's gene layout and batch_fitness through evonav's Evaluator (in parallel). pagmo's nsga2 (with
// that batch evaluator) and moead evolve it. evonav's own NSGA-II (the paper's two-phase procedure) runs on the same
// number of evaluations and seeds, as the paper runs it (each evaluation from the member's own start, A15) and with
// `starts: all` (each from the four starts, the problem pagmo sees). Every final population is scored again the same
// way (mean over the four starts), and its non-dominated set's hypervolume from (0, 0) in (F1, F2) is printed, with
// the evaluations per second.
//
//   pagmo-evonav MAZE [--population 56] [--generations 300] [--seeds 5]
#include "controllers/kind.hpp"
#include "evolution/config_file.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/procedure.hpp"
#include "mazes/maze.hpp"

#include <tbb/parallel_for.h>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/hypervolume.hpp>
#include <pagmo/utils/multi_objective.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace {

using evonav::evolution::EvalRequest;
using evonav::evolution::Evaluator;

const std::vector<int> kStarts = {0, 1, 2, 3};

struct Shared {
  const evonav::controllers::ControllerKind* kind = nullptr;
  evonav::controllers::ControllerParams params;
  std::unique_ptr<Evaluator> evaluator;
  std::atomic<long long> evaluations{0};
};

// The user-defined problem. pagmo copies problems, so the evaluator (one Box2D world per thread) is shared.
struct NavigationProblem {
  std::shared_ptr<Shared> s;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    EvalRequest r;
    r.genes = x;
    r.starts = kStarts;
    const auto e = s->evaluator->evaluate(*s->kind, s->params, r);
    ++s->evaluations;
    return {-e.f1, -e.f2};  // pagmo minimises
  }
  pagmo::vector_double batch_fitness(const pagmo::vector_double& dvs) const {
    const std::size_t n = s->kind->gene_count(s->params), count = dvs.size() / n;
    pagmo::vector_double out(2 * count);
    tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) {
      const pagmo::vector_double x(dvs.begin() + i * n, dvs.begin() + (i + 1) * n);
      const auto f = fitness(x);
      out[2 * i] = f[0];
      out[2 * i + 1] = f[1];
    });
    return out;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    pagmo::vector_double lo, hi;
    for (const auto& b : s->kind->bounds(s->params)) lo.push_back(b.lo), hi.push_back(b.hi);
    return {lo, hi};
  }
  pagmo::vector_double::size_type get_nobj() const { return 2; }
  pagmo::thread_safety get_thread_safety() const { return pagmo::thread_safety::constant; }
  std::string get_name() const { return "evonav FFNC navigation (training maze, 4 starts)"; }
};

// Hypervolume from (0, 0) of the non-dominated (F1, F2) of genes scored by the problem.
double front_hypervolume(const NavigationProblem& p, const std::vector<pagmo::vector_double>& genes) {
  std::vector<pagmo::vector_double> f;
  for (const auto& x : genes) f.push_back(p.fitness(x));
  const auto front = pagmo::non_dominated_front_2d(f);
  std::vector<pagmo::vector_double> points;
  for (auto i : front) points.push_back(f[i]);
  return pagmo::hypervolume(points).compute({0.0, 0.0});
}

struct Outcome {
  double hypervolume = 0, seconds = 0;
  long long evaluations = 0;
};

template <class Algorithm>
Outcome run_pagmo(Algorithm algo, const NavigationProblem& udp, int population, unsigned seed) {
  const auto t0 = std::chrono::steady_clock::now();
  const long long before = udp.s->evaluations;
  pagmo::problem prob(udp);
  pagmo::population pop(prob, static_cast<pagmo::population::size_type>(population), seed);
  algo.set_seed(seed);
  pop = algo.evolve(pop);
  Outcome o;
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.evaluations = udp.s->evaluations - before;
  o.hypervolume = front_hypervolume(udp, pop.get_x());
  return o;
}

Outcome run_evonav(const std::string& maze_file, const NavigationProblem& udp, int population, int generations,
                   unsigned seed, const std::string& starts) {
  nlohmann::json j = {{"controller", "ffnc"},     {"mode", "moop"},         {"seed", seed},
                      {"population", population}, {"maze_file", maze_file}, {"generations_phase2", generations - 50},
                      {"starts", starts}};
  const auto t0 = std::chrono::steady_clock::now();
  evonav::evolution::Evolution evo(evonav::evolution::config_from_json(j, "pagmo-evonav"));
  while (!evo.done()) evo.step();
  Outcome o;
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.evaluations = evo.state().evaluations;  // requested, the ones it answered from a stored result included
  std::vector<pagmo::vector_double> genes;
  for (const auto& ind : evo.population()) genes.push_back(ind.genes);
  o.hypervolume = front_hypervolume(udp, genes);
  return o;
}

int arg(int argc, char** argv, const std::string& name, int fallback) {
  for (int i = 2; i + 1 < argc; ++i) {
    if (argv[i] == name) return std::atoi(argv[i + 1]);
  }
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: pagmo-evonav MAZE [--population 56] [--generations 300] [--seeds 5]\n");
    return 2;
  }
  const int population = arg(argc, argv, "--population", 56), generations = arg(argc, argv, "--generations", 300);
  const int seeds = arg(argc, argv, "--seeds", 5);
  if (population < 8 || population % 4 != 0 || generations < 51 || seeds < 1) {
    std::fprintf(stderr, "pagmo-evonav: --population a multiple of 4 from 8, --generations from 51, --seeds from 1\n");
    return 2;
  }
  try {
    const std::string maze_file = argv[1];
    auto shared = std::make_shared<Shared>();
    shared->kind = &evonav::controllers::KindRegistry::instance().get("ffnc");
    const evonav::engine::RobotSpec robot;
    evonav::engine::EpisodeOptions options;  // SPEC's 200 steps
    shared->evaluator = std::make_unique<Evaluator>(evonav::mazes::load_maze(maze_file, robot.radius), robot, options);
    const NavigationProblem udp{shared};

    // The same budget of evaluations: the initial population and `generations` generations of offspring.
    const auto gens = static_cast<unsigned>(generations);
    // An evaluation of this problem runs the four starts' episodes; one of evonav's own runs one (its start, A15).
    std::printf("algorithm,seed,hypervolume,evaluations,episodes_per_evaluation,seconds,evaluations_per_second\n");
    for (int s = 1; s <= seeds; ++s) {
      const auto seed = static_cast<unsigned>(s);
      pagmo::nsga2 nsga2(gens, 0.95, 20.0, 1.0 / shared->kind->gene_count(shared->params), 20.0, seed);
      nsga2.set_bfe(pagmo::bfe{pagmo::member_bfe{}});
      const auto neighbours = static_cast<pagmo::population::size_type>(std::min(20, population - 1));
      pagmo::moead moead(gens, "grid", "tchebycheff", neighbours, 1.0, 0.5, 20.0, 0.9, 2, true, seed);
      const std::pair<const char*, Outcome> rows[] = {
          {"pagmo-nsga2", run_pagmo(nsga2, udp, population, seed)},
          {"pagmo-moead", run_pagmo(moead, udp, population, seed)},
          {"evonav-nsga2", run_evonav(maze_file, udp, population, generations, seed, "inherit")},
          {"evonav-nsga2-all", run_evonav(maze_file, udp, population, generations, seed, "all")}};
      for (const auto& [name, o] : rows) {
        const int episodes = std::string(name) == "evonav-nsga2" ? 1 : static_cast<int>(kStarts.size());
        std::printf("%s,%d,%.6f,%lld,%d,%.3f,%.0f\n", name, s, o.hypervolume, o.evaluations, episodes, o.seconds,
                    o.evaluations / o.seconds);
      }
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pagmo-evonav: %s\n", e.what());
    return 1;
  }
  return 0;
}
