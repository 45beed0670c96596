// Animations: one frame at 480 x 300 (drawing only), and a whole 100-frame GIF of that size written to disk
// (drawing, palette mapping, LZW), on one core. The episode is a 198-step spiral through the training maze with
// every input changing, so each frame redraws rays, cones, trail and panel.
#include "mazes/maze.hpp"
#include "render/animation.hpp"
#include "render/gif.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace evonav;

render::AnimationSpec spiral(int steps) {
  render::AnimationSpec spec;
  for (int i = 0; i <= steps; ++i) {
    engine::StepRecord s;
    s.step = i;
    const double a = 0.05 * i, r = 5 + 0.12 * i;
    s.pose = {50 + r * std::cos(a), 30 + r * std::sin(a) * 0.8, a + 1.5};
    for (int k = 0; k < 16; ++k) s.inputs[k] = 0.5 + 0.5 * std::sin(0.3 * i + k);
    s.controller_class = (i / 7) % 9;
    s.wheel_left = 0.5 * std::sin(0.1 * i);
    s.wheel_right = 0.5 * std::cos(0.1 * i);
    s.f1_term = 0.5;
    spec.episode.trajectory.push_back(s);
  }
  spec.episode.steps = steps;
  spec.max_steps = steps;
  return spec;
}

render::AnimationOptions small() {
  render::AnimationOptions o;
  o.width = 480;
  o.height = 300;
  o.frame_every = 2;
  return o;
}

void BM_AnimationFrame(benchmark::State& state) {
  const auto maze = mazes::load_maze(std::string(EVONAV_SOURCE_DIR) + "/mazes/training.json");
  const auto spec = spiral(198);
  int step = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(render::animation_frame(maze, spec, small(), step));
    step = (step + 2) % 199;
  }
}
BENCHMARK(BM_AnimationFrame)->Unit(benchmark::kMillisecond);

void BM_Gif100Frames(benchmark::State& state) {
  const auto maze = mazes::load_maze(std::string(EVONAV_SOURCE_DIR) + "/mazes/training.json");
  const auto spec = spiral(198);
  const std::string path = "/tmp/evonav_bench_animation.gif";
  for (auto _ : state) render::write_animation(maze, spec, small(), path);
  state.counters["frames"] = static_cast<double>(render::animation_steps(198, 2).size());
  std::remove(path.c_str());
}
BENCHMARK(BM_Gif100Frames)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
