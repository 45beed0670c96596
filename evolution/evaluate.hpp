// Evaluating genomes in a maze (paper 3.5): a learning kind runs Interact #a (learning on) and then Interact #b
// (frozen) from the same start; F1 and F2 come from #b. Other kinds run #b only. Evaluation uses no randomness,
// so batches run in parallel (oneTBB) with results independent of the thread count. Each thread keeps its own
// Box2D world of the maze.
#pragma once

#include "controllers/kind.hpp"
#include "engine/episode.hpp"
#include "engine/robot.hpp"
#include "mazes/maze.hpp"

#include <memory>
#include <span>
#include <vector>

namespace evonav::engine {
class World;
}

namespace evonav::evolution {

struct Evaluation {
  double f1 = 0.0;
  double f2 = 0.0;
  int touches = 0;                 // targets touched in Interact #b (averaged over starts for `all`, rounded down)
  std::vector<double> genes;       // the genome after evaluation: learnt first layer when Lamarckian (A12)
};

// One evaluation request: genes of `kind` evaluated from the maze's start points `starts` (objectives averaged);
// the Lamarckian write-back takes the weights learnt from `own_start`.
struct EvalRequest {
  std::span<const double> genes;
  std::vector<int> starts;
  int own_start = 0;
};

class Evaluator {
 public:
  Evaluator(const mazes::Maze& maze, const engine::RobotSpec& robot, engine::EpisodeOptions options);
  ~Evaluator();

  Evaluation evaluate(const controllers::ControllerKind& kind, const controllers::ControllerParams& params,
                      const EvalRequest& request) const;
  // All requests, in parallel; results in request order.
  std::vector<Evaluation> evaluate_all(const controllers::ControllerKind& kind,
                                       const controllers::ControllerParams& params,
                                       const std::vector<EvalRequest>& requests) const;


  const mazes::Maze& maze() const { return maze_; }
  const engine::EpisodeOptions& options() const { return options_; }

 private:
  engine::World& world() const;
  mazes::Maze maze_;
  engine::RobotSpec robot_;
  engine::EpisodeOptions options_;
  struct Worlds;
  std::unique_ptr<Worlds> worlds_;
};

engine::Pose start_pose(const mazes::Maze& maze, int start);

struct Genome;
// Whether a genome's recorded objectives came from an episode after learning from its stored genes: true for a
// learning kind without Lamarckian write-back (A12). A Lamarckian genome already holds the weights learnt in
// Interact #a, so its frozen episode is the scored one.
bool scored_after_learning(const Genome& g);
// Runs the controller of `g` from `start` (recorded when options.record), after an Interact #a from the same
// start when `learn_first` (and the kind learns). With learn_first = scored_after_learning(g) and the training
// options, this replays exactly the episode the genome was scored on.
engine::EpisodeResult run_genome(const Genome& g, const mazes::Maze& maze, const engine::RobotSpec& robot,
                                 const engine::Pose& start, const engine::EpisodeOptions& options, bool learn_first);

}  // namespace evonav::evolution
