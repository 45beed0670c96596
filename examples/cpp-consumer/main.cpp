// An outside program on evonav's public API: it loads a maze, makes a robot, drives it with a controller of its own
// for one episode, then evaluates a batch of random FFNC genomes with the Evaluator.
//
//   consumer MAZE WL WR STEPS     prints the episode as `evonav drive --wheels WL,WR --start 0` ends its CSV:
//                                 "# F1=... F2=... steps=... end=..." , then one line per evaluated genome
#include "controllers/controller.hpp"
#include "controllers/kind.hpp"
#include "engine/episode.hpp"
#include "engine/robot.hpp"
#include "evolution/evaluate.hpp"
#include "io/number.hpp"
#include "io/random.hpp"
#include "mazes/maze.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

namespace {

// A controller of this program's own: the same wheel speeds whatever it senses.
class Steady final : public evonav::controllers::Controller {
 public:
  Steady(double left, double right) : left_(left), right_(right) {}
  evonav::controllers::Wheels act(const evonav::controllers::Inputs&) override { return {left_, right_}; }

 private:
  double left_, right_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: consumer MAZE WL WR STEPS\n");
    return 2;
  }
  try {
    using namespace evonav;
    const engine::RobotSpec robot;  // the Khepera defaults
    const mazes::Maze maze = mazes::load_maze(argv[1], robot.radius);
    engine::EpisodeOptions options;
    options.max_steps = std::atoi(argv[4]);
    Steady steady(std::atof(argv[2]), std::atof(argv[3]));
    const auto e = engine::run_episode(maze, robot, evolution::start_pose(maze, 0), steady, options);
    std::printf("# F1=%s F2=%s steps=%d end=%s\n", io::number(e.f1).c_str(), io::number(e.f2).c_str(), e.steps,
                engine::to_string(e.end).c_str());

    // A batch: 8 random FFNC genomes, each from the maze's first two starts, through the Evaluator.
    const auto& kind = controllers::KindRegistry::instance().get("ffnc");
    const controllers::ControllerParams params;
    const evolution::Evaluator evaluator(maze, robot, options);
    io::Rng rng(7);
    for (int g = 0; g < 8; ++g) {
      std::vector<double> genes;
      for (const auto& b : kind.bounds(params)) genes.push_back(b.lo + (b.hi - b.lo) * rng.uniform());
      evolution::EvalRequest request;
      request.genes = genes;
      request.starts = {0, 1};
      const auto r = evaluator.evaluate(kind, params, request);
      std::printf("genome %d: F1=%s F2=%s\n", g, io::number(r.f1).c_str(), io::number(r.f2).c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
  return 0;
}
