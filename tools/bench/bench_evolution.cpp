// Speed of evolution: one evaluation, one generation, and one full run of the paper's procedure.
// Run: build/tools/bench/bench_evolution --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/procedure.hpp"

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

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

}  // namespace

BENCHMARK_MAIN();
