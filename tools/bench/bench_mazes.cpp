// The maze tools: the reachability and difficulty check of the bundled mazes and of generated ones, the generator
// per family (its check included), and the OOD measure's nearest-neighbour search.
#include "evolution/study/ood.hpp"
#include "io/random.hpp"
#include "mazes/cspace.hpp"
#include "mazes/generate.hpp"

#include <benchmark/benchmark.h>

namespace {

using namespace evonav;

void BM_MazeCheck(benchmark::State& state, const char* file) {
  const auto maze = mazes::load_maze(std::string(EVONAV_SOURCE_DIR) + "/" + file);
  for (auto _ : state) benchmark::DoNotOptimize(mazes::check_maze(maze));
}
BENCHMARK_CAPTURE(BM_MazeCheck, testing, "mazes/testing.json")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MazeCheck, training, "mazes/training.json")->Unit(benchmark::kMillisecond);

void BM_MazeCheckGenerated(benchmark::State& state, const char* family) {
  const auto maze = mazes::generate_maze(family, 1).maze;
  for (auto _ : state) benchmark::DoNotOptimize(mazes::check_maze(maze));
}
BENCHMARK_CAPTURE(BM_MazeCheckGenerated, grid, "grid")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MazeCheckGenerated, pillars, "pillars")->Unit(benchmark::kMillisecond);

// One maze per iteration, a new seed each time, its reachability check included.
void BM_Generate(benchmark::State& state, const char* family) {
  std::uint64_t seed = 0;
  for (auto _ : state) benchmark::DoNotOptimize(mazes::generate_maze(family, seed++));
}
BENCHMARK_CAPTURE(BM_Generate, grid, "grid")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Generate, rooms, "rooms")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Generate, pillars, "pillars")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Generate, corridors, "corridors")->Unit(benchmark::kMillisecond);

// The nearest of 1,024 reference vectors for one input: a plain scan, and the search by norms that the test uses.
void BM_OodNearest(benchmark::State& state) {
  auto rng = io::stream(1, "bench-ood");
  const auto draw = [&] {
    controllers::Inputs x{};
    for (auto& v : x) v = rng.uniform() < 0.6 ? 0.0 : rng.uniform();  // sensors read 0 most of the time
    return x;
  };
  study::OodReference ref;
  for (std::size_t i = 0; i < study::kOodSample; ++i) ref.sample.push_back(draw());
  if (state.range(0) == 1) {
    std::sort(ref.sample.begin(), ref.sample.end(), [](const auto& a, const auto& b) {
      double na = 0, nb = 0;
      for (std::size_t k = 0; k < a.size(); ++k) na += a[k] * a[k], nb += b[k] * b[k];
      return na < nb;
    });
    for (const auto& x : ref.sample) {
      double n = 0;
      for (double v : x) n += v * v;
      ref.norms.push_back(std::sqrt(n));
    }
  }
  const auto query = draw();
  for (auto _ : state) benchmark::DoNotOptimize(study::nearest_distance(query, ref));
}
BENCHMARK(BM_OodNearest)->Arg(0)->Arg(1);

}  // namespace
BENCHMARK_MAIN();
