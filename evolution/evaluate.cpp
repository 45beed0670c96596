#include "evolution/evaluate.hpp"

#include "engine/world.hpp"
#include "evolution/genome.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace evonav::evolution {

struct Evaluator::Worlds {
  tbb::enumerable_thread_specific<std::unique_ptr<engine::World>> per_thread;
};

Evaluator::Evaluator(const mazes::Maze& maze, const engine::RobotSpec& robot, engine::EpisodeOptions options)
    : maze_(maze), robot_(robot), options_(options), worlds_(std::make_unique<Worlds>()) {
  options_.record = false;
  options_.learn = false;
  engine::init_box2d();
}

Evaluator::~Evaluator() = default;

engine::World& Evaluator::world() const {
  auto& w = worlds_->per_thread.local();
  if (!w) w = std::make_unique<engine::World>(maze_, robot_);
  return *w;
}

engine::Pose start_pose(const mazes::Maze& maze, int start) {
  const auto& s = maze.starts.at(static_cast<std::size_t>(start) % maze.starts.size());
  return {s.position.x, s.position.y, s.heading};
}

Evaluation Evaluator::evaluate(const controllers::ControllerKind& kind, const controllers::ControllerParams& params,
                               const EvalRequest& request) const {
  Evaluation e;
  e.genes.assign(request.genes.begin(), request.genes.end());
  engine::World& w = world();
  int touches = 0;
  for (const int s : request.starts) {
    auto controller = kind.build(request.genes, params);
    const engine::Pose start = start_pose(maze_, s);
    if (kind.learns()) {
      engine::EpisodeOptions learn = options_;
      learn.learn = true;
      engine::run_episode(w, start, *controller, learn);  // Interact #a
      if (params.lamarckian && s == request.own_start) controller->learnt_genes(e.genes);  // A12
    }
    const auto r = engine::run_episode(w, start, *controller, options_);  // Interact #b
    e.f1 += r.f1;
    e.f2 += r.f2;
    touches += static_cast<int>(r.touched.size());
  }
  const double n = static_cast<double>(request.starts.size());
  e.f1 /= n;
  e.f2 /= n;
  e.touches = touches / static_cast<int>(request.starts.size());
  return e;
}

std::vector<Evaluation> Evaluator::evaluate_all(const controllers::ControllerKind& kind,
                                                const controllers::ControllerParams& params,
                                                const std::vector<EvalRequest>& requests) const {
  std::vector<Evaluation> out(requests.size());
  tbb::parallel_for(std::size_t{0}, requests.size(), [&](std::size_t i) { out[i] = evaluate(kind, params, requests[i]); });
  return out;
}

bool scored_after_learning(const Genome& g) { return g.kind_ref().learns() && !g.params.lamarckian; }

engine::EpisodeResult run_genome(const Genome& g, const mazes::Maze& maze, const engine::RobotSpec& robot,
                                 const engine::Pose& start, const engine::EpisodeOptions& options, bool learn_first) {
  const auto& kind = g.kind_ref();
  auto controller = kind.build(g.genes, g.params);
  engine::World world(maze, robot);
  if (learn_first && kind.learns()) {
    engine::EpisodeOptions learn = options;
    learn.learn = true;
    learn.record = false;
    learn.stop_on_touch = false;
    engine::run_episode(world, start, *controller, learn);
  }
  engine::EpisodeOptions frozen = options;
  frozen.learn = false;
  return engine::run_episode(world, start, *controller, frozen);
}

}  // namespace evonav::evolution
