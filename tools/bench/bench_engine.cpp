// Speed of one control step (physics + 16 sensors) in the training maze, with its breakdown.
// Run: build/tools/bench/bench_engine --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "controllers/controller.hpp"
#include "controllers/cpnc.hpp"
#include "engine/episode.hpp"
#include "engine/sensors.hpp"
#include "engine/targets.hpp"
#include "engine/world.hpp"
#include "io/lanes.hpp"
#include "io/random.hpp"
#include "mazes/maze.hpp"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

namespace {

using namespace evonav;

// A scripted wall follower: turns away from what the front sensors see, hugs the right-hand wall.
controllers::Wheels wall_follower(const controllers::Inputs& x) {
  const double front = std::max({x[1], x[2], x[3], x[4]});
  if (front > 0.1) return {-0.2, 0.2};  // obstacle ahead: spin left
  if (x[5] < 0.05) return {0.5, 0.3};   // lost the right wall: curve right
  if (x[5] > 0.5) return {0.3, 0.5};    // too close on the right: curve left
  return {0.5, 0.5};
}

struct Fixture {
  mazes::Maze maze = mazes::load_maze(EVONAV_SOURCE_DIR "/mazes/training.json");
  engine::RobotSpec spec;
  engine::World world{maze, spec};
  engine::SensorArray sensors{spec};
  engine::TargetField targets{maze.targets, spec.radius};
  controllers::Inputs x{};
  engine::Pose start() const { return {maze.starts[0].position.x, maze.starts[0].position.y, maze.starts[0].heading}; }
  int steps = 0;
  // One control step of the episode loop; restarts after a collision or 200 steps.
  void control_step() {
    sensors.read(world, targets, x);
    const auto w = wall_follower(x);
    const bool hit = world.step(w.left, w.right);
    targets.update(world.pose().position());
    if (hit || ++steps == 200) restart();
  }
  void restart() {
    world.place(start());
    targets.reset();
    steps = 0;
  }
};

void BM_ControlStep(benchmark::State& state) {
  Fixture f;
  f.restart();
  for (auto _ : state) {
    f.control_step();
    benchmark::DoNotOptimize(f.x);
  }
}
BENCHMARK(BM_ControlStep);

// Breakdown of BM_ControlStep: the same loop with a clock read around each part (the clock reads add
// ~20 ns per part; the counters are mean ns per control step).
// The wall follower as a controller, for whole episodes.
class WallFollower final : public controllers::Controller {
 public:
  controllers::Wheels act(const controllers::Inputs& x) override { return wall_follower(x); }
};

// Control steps of whole episodes (run_episode, 200 steps or a collision) without noise, with every noise channel at
// 0 but a seed given, with every channel on, and with the sensor channels only (range(0): 0 none, 1 zero, 2 on,
// 3 sensors); counters: ns per step. range(1):
// 0 the wall follower (whose path the noise changes, and with it the walls near the robot), 1 a robot spinning on its
// start (the same place whatever the noise: the noise's own cost).
void BM_EpisodeStepNoise(benchmark::State& state) {
  const auto maze = mazes::load_maze(EVONAV_SOURCE_DIR "/mazes/training.json");
  engine::RobotSpec spec;
  if (state.range(0) >= 2) {
    spec.ir_noise_sd = spec.target_noise_sd = 0.02;
    spec.ir_dropout = 0.01;
    spec.wheel_noise_sd = state.range(0) == 2 ? 0.05 : 0.0;
  }
  engine::World world(maze, spec);
  WallFollower follower;
  controllers::ConstantController spinner(0.2, -0.2);
  controllers::Controller& c = state.range(1) == 0 ? static_cast<controllers::Controller&>(follower) : spinner;
  engine::EpisodeOptions o;
  o.max_steps = 200;
  long long steps = 0;
  std::uint64_t episode = 0;
  for (auto _ : state) {
    const auto& s = maze.starts[++episode % 4];
    if (state.range(0) > 0) o.noise_seed = episode;
    steps += engine::run_episode(world, {s.position.x, s.position.y, s.heading}, c, o).steps;
  }
  state.counters["ns_per_step"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate |
                                                                                      benchmark::Counter::kInvert);
}
BENCHMARK(BM_EpisodeStepNoise)->ArgsProduct({{0, 1, 2, 3}, {0, 1}});

// One standard normal (io::Rng::normal, the ziggurat), the noise's unit of work: a step with every channel on draws
// 18 of them and 8 uniforms.
void BM_Normal(benchmark::State& state) {
  io::Rng rng(1);
  for (auto _ : state) benchmark::DoNotOptimize(rng.normal());
}
BENCHMARK(BM_Normal);

void BM_ControlStepBreakdown(benchmark::State& state) {
  using Clock = std::chrono::steady_clock;
  Fixture f;
  f.restart();
  double physics = 0, ir = 0, target = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    f.sensors.read_ir(f.world, f.x);
    const auto t1 = Clock::now();
    f.sensors.read_targets(f.world, f.targets, f.x);
    const auto t2 = Clock::now();
    const auto w = wall_follower(f.x);
    const bool hit = f.world.step(w.left, w.right);
    const auto t3 = Clock::now();
    f.targets.update(f.world.pose().position());
    if (hit || ++f.steps == 200) f.restart();
    ir += std::chrono::duration<double, std::nano>(t1 - t0).count();
    target += std::chrono::duration<double, std::nano>(t2 - t1).count();
    physics += std::chrono::duration<double, std::nano>(t3 - t2).count();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["physics_ns"] = physics / n;
  state.counters["ir_ns"] = ir / n;
  state.counters["target_ns"] = target / n;
}
BENCHMARK(BM_ControlStepBreakdown);

void BM_WorldBuild(benchmark::State& state) {
  const auto maze = mazes::load_maze(EVONAV_SOURCE_DIR "/mazes/training.json");
  const engine::RobotSpec spec;
  for (auto _ : state) {
    engine::World w(maze, spec);
    benchmark::DoNotOptimize(&w);
  }
}
BENCHMARK(BM_WorldBuild);

// Per-episode fixed cost after many collision-free episodes in one world (Box2D's move buffer used to
// grow by one entry per episode that ended without a physics step). Arg = episodes run before the timed ones; a
// flat cost shows as the same time per episode for every Arg.
void BM_EpisodeAfterManyFreeEpisodes(benchmark::State& state) {
  const auto maze = mazes::load_maze(EVONAV_SOURCE_DIR "/mazes/training.json");
  const engine::RobotSpec spec;
  engine::World world(maze, spec);
  controllers::ConstantController still(0.0, 0.0);
  engine::EpisodeOptions o;
  o.max_steps = 1;
  const engine::Pose start{maze.starts[0].position.x, maze.starts[0].position.y, maze.starts[0].heading};
  for (long i = 0; i < state.range(0); ++i) engine::run_episode(world, start, still, o);
  for (auto _ : state) benchmark::DoNotOptimize(engine::run_episode(world, start, still, o).f2);
}
BENCHMARK(BM_EpisodeAfterManyFreeEpisodes)->Arg(0)->Arg(10000)->Arg(100000)->Iterations(2000);

// A 1-step episode in a maze of Arg short walls (a 1000 x 1000 cm arena with a clear centre): the start's clearance
// check and the per-step queries go through Box2D's tree, so the cost grows slowly with the walls. With a second
// argument of 1, every maze finds the nearby walls by scanning them all (World::set_nearby_scan_limit), for
// choosing the default limit: where scanning and the tree cost the same.
void BM_OneStepEpisodeByWalls(benchmark::State& state) {
  const int limit = engine::World::nearby_scan_limit();
  engine::World::set_nearby_scan_limit(state.range(1) ? 1 << 30 : 0);
  mazes::Maze maze;
  maze.name = "many";
  maze.width = maze.height = 1000.0;
  std::uint64_t seed = 7;
  const auto next = [&] {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(seed >> 11) / 9007199254740992.0;
  };
  while (static_cast<long>(maze.segments.size()) < state.range(0)) {
    const mazes::Vec2 a{10 + 980 * next(), 10 + 980 * next()};
    if (std::hypot(a.x - 500, a.y - 500) < 50) continue;
    maze.segments.push_back({a, {a.x + 3, a.y + 1}});
  }
  maze.targets = {{990, 990}};
  maze.starts = {{{500, 500}, 0.0}};
  const engine::RobotSpec spec;
  engine::World world(maze, spec);
  controllers::ConstantController c(0.5, 0.5);
  engine::EpisodeOptions o;
  o.max_steps = 1;
  for (auto _ : state) benchmark::DoNotOptimize(engine::run_episode(world, {500, 500, 0}, c, o).f2);
  engine::World::set_nearby_scan_limit(limit);
}
BENCHMARK(BM_OneStepEpisodeByWalls)->ArgsProduct({{10, 30, 60, 100, 200}, {0, 1}})->ArgsProduct({{1000, 10000}, {0}});

// The CPNC's forward pass (normalisation, winner search over 9 neurons, its distance) at a vector width of Arg doubles
// (2: SSE2, 4: AVX2 where the processor has it), over 64 fixed random inputs in turn.
void BM_CpncAct(benchmark::State& state) {
  const int native = io::vector_width();
  if (!io::set_vector_width(static_cast<int>(state.range(0)))) {
    state.SkipWithError("this processor lacks that vector width");
    return;
  }
  std::uint64_t seed = 11;
  const auto next = [&] {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(seed >> 11) / 9007199254740992.0;
  };
  controllers::ControllerParams p;
  std::vector<double> genes(controllers::Layout{p.neurons}.count());
  for (double& g : genes) g = next();
  controllers::Cpnc cpnc(genes, p);
  std::vector<controllers::Inputs> inputs(64);
  for (auto& x : inputs) {
    for (double& v : x) v = next() < 0.5 ? 0.0 : next();
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cpnc.act(inputs[k]));
    k = (k + 1) % inputs.size();
  }
  io::set_vector_width(native);
}
BENCHMARK(BM_CpncAct)->Arg(2)->Arg(4);

}  // namespace

BENCHMARK_MAIN();
