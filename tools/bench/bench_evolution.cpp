// Speed of evolution: one evaluation, one generation, and one full run of the paper's procedure.
// Run: build/tools/bench/bench_evolution --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/procedure.hpp"
#include "evolution/search/search.hpp"
#include "mazes/generate.hpp"

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <cmath>

namespace {

using namespace evonav;

evolution::EvolutionConfig config(const std::string& controller) {
  evolution::EvolutionConfig c;
  c.controller = controller;
  c.maze = mazes::load_maze(EVONAV_SOURCE_DIR "/mazes/training.json");
  return c;
}

void BM_EvaluateRandomGenome(benchmark::State& state, const std::string& controller) {
  const auto c = config(controller);
  evolution::Evaluator ev(c.maze, c.robot, {});
  auto rng = evolution::stream(1, "bench");
  std::vector<evolution::Genome> genomes;
  for (int i = 0; i < 64; ++i) genomes.push_back(evolution::random_genome(controller, {}, rng));
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& g = genomes[i++ % genomes.size()];
    benchmark::DoNotOptimize(ev.evaluate(g.kind_ref(), g.params, {g.genes, {static_cast<int>(i % 4)}, 0}));
  }
}
BENCHMARK_CAPTURE(BM_EvaluateRandomGenome, cpnc, std::string("cpnc"));
BENCHMARK_CAPTURE(BM_EvaluateRandomGenome, ffnc, std::string("ffnc"));

// A whole run: 56 individuals, 50 + 250 generations, moop, on `threads` threads; counters give evaluations/s.
void BM_FullRun(benchmark::State& state, const std::string& controller) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(state.range(0)));
  long long evaluations = 0;
  for (auto _ : state) {
    evolution::Evolution e(config(controller));
    while (!e.done()) e.step();
    evaluations += e.state().evaluations;
  }
  state.counters["evaluations_per_s"] =
      benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_FullRun, cpnc_moop, std::string("cpnc"))
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_FullRun, ffnc_moop, std::string("ffnc"))
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

// Whole runs of `c`, one an iteration, with their evaluations counted.
void run_whole(benchmark::State& state, const evolution::EvolutionConfig& c) {
  long long evaluations = 0;
  for (auto _ : state) {
    evolution::Evolution e(c);
    while (!e.done()) e.step();
    evaluations += e.state().evaluations;
  }
  state.counters["evaluations"] = static_cast<double>(evaluations);
}

// Runs of 56 individuals, 10 + 40 generations, CPNC MOOP, 2 threads, on several training mazes (range(0)):
// 0 the training maze alone; 1 K = 4 copies of it; 2 K = 4 different grid mazes; 3 that with validation every 10
// generations on 10 grid mazes; 4 the same on 50.
void BM_TrainingRun(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
  auto c = config("cpnc");
  c.generations_phase1 = 10;
  c.generations_phase2 = 40;
  const auto grid = [&](int first, int n) {
    mazes::MazeList list;
    for (int s = first; s < first + n; ++s) {
      list.mazes.push_back(mazes::generate_maze("grid", static_cast<std::uint64_t>(s)).maze);
      list.sources.push_back("grid-" + std::to_string(s));
      list.sha256.push_back("");
    }
    return list;
  };
  const auto variant = state.range(0);
  if (variant == 1) {
    for (int k = 0; k < 4; ++k) {
      c.training_mazes.mazes.push_back(c.maze);
      c.training_mazes.sources.push_back("training");
      c.training_mazes.sha256.push_back("");
    }
  } else if (variant >= 2) {
    c.training_mazes = grid(0, 4);
    c.maze = c.training_mazes.mazes.front();
  }
  if (variant >= 3) {
    c.validation_mazes = grid(1000, variant == 3 ? 10 : 50);
    c.validation_every = 10;
  }
  run_whole(state, c);
}
BENCHMARK(BM_TrainingRun)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

// Generations of 56 FFNCs, K = 8 grid mazes a generation from random starts, 200-step episodes, 2 threads: a fixed
// list of 8 (0), the same drawn anew every generation (1, maze_schedule fresh: each generation makes its 8 mazes
// and evaluates every member again), and fixed with openai_es instead of NSGA-II (2). Reported per generation.
void BM_Generation(benchmark::State& state) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
  auto c = config("ffnc");
  c.mode = evolution::Mode::soop_f2;
  c.generations_phase1 = 0;
  c.generations_phase2 = 10;
  c.start_poses = evolution::StartPoses::random;
  c.mazes_per_evaluation = 8;
  const auto variant = state.range(0);
  if (variant == 1) {
    c.maze_schedule = evolution::MazeSchedule::fresh;
    c.fresh_mazes = {{"grid", mazes::resolve_params(mazes::maze_family("grid"), {}), 100000, 199999, {}}};
    c.maze = mazes::generate_maze("grid", 100000).maze;
  } else {
    for (int s = 0; s < 8; ++s) {
      c.training_mazes.mazes.push_back(mazes::generate_maze("grid", static_cast<std::uint64_t>(s)).maze);
      c.training_mazes.sources.push_back("grid-" + std::to_string(s));
      c.training_mazes.sha256.push_back("");
    }
    c.maze = c.training_mazes.mazes.front();
  }
  if (variant == 2) c.algorithm = "openai_es";
  run_whole(state, c);
  state.counters["per_generation_ms"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * c.generations(),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_Generation)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

// Generations of each algorithm on K = 8 fresh grid mazes (56 FFNCs, random starts, 200-step episodes, 2 threads,
// SOOP-F2), per generation and per evaluation: NSGA-II evaluates its 56 members and 56 offspring each generation
// (a new epoch), every other algorithm its 56 samples.
void BM_FreshGeneration(benchmark::State& state, const std::string& algorithm) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
  auto c = config("ffnc");
  c.mode = evolution::Mode::soop_f2;
  c.algorithm = algorithm;
  c.generations_phase1 = 0;
  c.generations_phase2 = 10;
  c.start_poses = evolution::StartPoses::random;
  c.mazes_per_evaluation = 8;
  c.maze_schedule = evolution::MazeSchedule::fresh;
  c.fresh_mazes = {{"grid", mazes::resolve_params(mazes::maze_family("grid"), {}), 100000, 199999, {}}};
  c.maze = mazes::generate_maze("grid", 100000).maze;
  run_whole(state, c);
  state.counters["per_generation_ms"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * c.generations(),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["per_evaluation_ms"] = benchmark::Counter(state.counters["evaluations"],
                                                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_FreshGeneration, nsga2, std::string("nsga2"))->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK_CAPTURE(BM_FreshGeneration, openai_es, std::string("openai_es"))->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK_CAPTURE(BM_FreshGeneration, cmaes, std::string("cmaes"))->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK_CAPTURE(BM_FreshGeneration, xnes, std::string("xnes"))->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK_CAPTURE(BM_FreshGeneration, novelty, std::string("novelty"))->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK_CAPTURE(BM_FreshGeneration, map_elites, std::string("map_elites"))->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

// The algorithm's own work: one ask and one tell of 56 samples of the 163 FFNC genes, with made-up fitness and
// behaviour, no episode; to set against a generation's cost above.
void BM_SearchOverhead(benchmark::State& state, const std::string& algorithm) {
  auto c = config("ffnc");
  c.mode = evolution::Mode::soop_f2;
  c.algorithm = algorithm;
  const auto& kind = controllers::KindRegistry::instance().get("ffnc");
  auto search = evolution::SearchRegistry::instance().get(algorithm).make(
      evolution::search_setup(c, kind.bounds(c.params), kind.initial_bounds(c.params)));
  int generation = 0;
  for (auto _ : state) {
    const auto xs = search->ask(++generation);
    std::vector<double> fitness;
    std::vector<std::vector<double>> behaviour;
    for (const auto& x : xs) {
      fitness.push_back(-x[0] * x[0] - x[1] * x[1]);
      behaviour.push_back({0.5 + 0.5 * std::tanh(x[0]), 0.5 + 0.5 * std::tanh(x[1])});
    }
    search->tell(fitness, behaviour);
  }
}
BENCHMARK_CAPTURE(BM_SearchOverhead, openai_es, std::string("openai_es"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SearchOverhead, cmaes, std::string("cmaes"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SearchOverhead, xnes, std::string("xnes"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SearchOverhead, novelty, std::string("novelty"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SearchOverhead, map_elites, std::string("map_elites"))->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
