// The maze tools: the reachability and difficulty check of the bundled mazes and of generated ones, the generator
// per family (its check included), and the OOD measure's nearest-neighbour search.
#include "io/random.hpp"
#include "mazes/cspace.hpp"
#include "mazes/distance_field.hpp"
#include "mazes/generate.hpp"
#include "trials/ood.hpp"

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

// The geodesic distance fields of one generated maze (every target; f2_geodesic and progress make them once per
// world), and one lookup (every step of such an objective does one per present target).
void BM_DistanceField(benchmark::State& state, const char* family) {
  const auto maze = mazes::generate_maze(family, 1).maze;
  for (auto _ : state) benchmark::DoNotOptimize(mazes::DistanceField(maze, 2.75, 2.75));
  state.counters["targets"] = static_cast<double>(maze.targets.size());
}
BENCHMARK_CAPTURE(BM_DistanceField, grid, "grid")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DistanceField, rooms, "rooms")->Unit(benchmark::kMillisecond);

void BM_DistanceLookup(benchmark::State& state) {
  const auto maze = mazes::generate_maze("grid", 1).maze;
  const mazes::DistanceField field(maze, 2.75, 2.75);
  auto rng = io::stream(3, "lookup");
  std::vector<mazes::Vec2> points;
  for (int i = 0; i < 1024; ++i) points.push_back({rng.uniform(0.0, maze.width), rng.uniform(0.0, maze.height)});
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(field.distance(0, points[i++ & 1023]));
}
BENCHMARK(BM_DistanceLookup);

// The nearest of 1,024 reference vectors for one input: a plain scan (0), and the search by norms over the input's
// non-zero values that the test uses (1).
void BM_OodNearest(benchmark::State& state) {
  auto rng = io::stream(1, "bench-ood");
  const auto draw = [&] {
    controllers::Inputs x{};
    // Sensors read 0 most of the time: in the test's trials about 2 of the 16 values are non-zero.
    for (auto& v : x) v = rng.uniform() < 0.875 ? 0.0 : rng.uniform();
    return x;
  };
  trials::OodReference ref;
  for (std::size_t i = 0; i < trials::kOodSample; ++i) ref.sample.push_back(draw());
  if (state.range(0) == 1) ref.index();
  const auto query = draw();
  for (auto _ : state) benchmark::DoNotOptimize(trials::nearest_distance(query, ref));
}
BENCHMARK(BM_OodNearest)->Arg(0)->Arg(1);

}  // namespace
BENCHMARK_MAIN();
