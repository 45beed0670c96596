#include "evolution/evaluate.hpp"

#include "engine/world.hpp"
#include "evolution/genome_file.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <deque>
#include <stdexcept>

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

Clustering clustering_of(const engine::ClusterStats& s) {
  Clustering c;
  c.valid = s.valid;
  c.used = s.used;
  c.used_5pct = s.used_5pct;
  c.dead = s.dead;
  c.top_share = s.top_share;
  c.quantisation_error = s.quantisation_error;
  return c;
}

int learning_offset(const controllers::ControllerParams& p, long long lived) {
  if (p.alpha_schedule != controllers::AlphaSchedule::lifetime) return 0;
  return static_cast<int>(std::min<long long>(lived, 1'000'000'000));
}

Evaluation Evaluator::evaluate(const controllers::ControllerKind& kind, const controllers::ControllerParams& params,
                               const EvalRequest& request) const {
  Evaluation e;
  e.genes.assign(request.genes.begin(), request.genes.end());
  e.learning_steps = request.learning_steps;
  engine::World& w = world();
  e.extra.assign(options_.extra.size(), 0.0);
  int touches = 0;
  for (const int s : request.starts) {
    auto controller = kind.build(request.genes, params);
    const engine::Pose start = start_pose(maze_, s);
    if (kind.learns() && request.learn) {
      engine::EpisodeOptions learn = options_;
      learn.learn = true;
      learn.learn_step_offset = learning_offset(params, request.learning_steps);
      const auto a = engine::run_episode(w, start, *controller, learn);  // Interact #a
      if (params.lamarckian && s == request.own_start) {
        controller->learnt_genes(e.genes);                                                               // A12
        if (params.alpha_schedule == controllers::AlphaSchedule::lifetime) e.learning_steps += a.steps;  // A23
      }
    }
    const auto r = engine::run_episode(w, start, *controller, options_);  // Interact #b
    e.f1 += r.f1;
    e.f2 += r.f2;
    for (std::size_t k = 0; k < e.extra.size(); ++k) e.extra[k] += r.extra[k].second;
    touches += static_cast<int>(r.touched.size());
    const Clustering c = clustering_of(engine::cluster_stats(r));
    e.clustering.valid = c.valid;
    e.clustering.used += c.used;
    e.clustering.used_5pct += c.used_5pct;
    e.clustering.dead += c.dead;
    e.clustering.top_share += c.top_share;
    e.clustering.quantisation_error += c.quantisation_error;
  }
  const double n = static_cast<double>(request.starts.size());
  e.f1 /= n;
  e.f2 /= n;
  for (double& v : e.extra) v /= n;
  for (double* v : {&e.clustering.used, &e.clustering.used_5pct, &e.clustering.dead, &e.clustering.top_share,
                    &e.clustering.quantisation_error}) {
    *v /= n;
  }
  e.touches = touches / static_cast<int>(request.starts.size());
  return e;
}

struct EvaluationBatch::Tasks {
  Tasks(const Evaluator& e, const controllers::ControllerKind& k, const controllers::ControllerParams& p)
      : evaluator(e), kind(k), params(p) {}
  const Evaluator& evaluator;
  const controllers::ControllerKind& kind;
  const controllers::ControllerParams& params;
  // Deques: an element keeps its address while later ones are added and evaluated.
  std::deque<std::vector<double>> genes;
  std::deque<EvalRequest> requests;
  std::deque<Evaluation> results;
  // Isolated: a batch inside one of several parallel runs is not cancelled by an error in another run (a group
  // bound to the enclosing parallel loop would be, and its unrun evaluations would read as default results).
  tbb::task_group_context context{tbb::task_group_context::isolated};
  tbb::task_group group{context};
};

EvaluationBatch::EvaluationBatch(const Evaluator& evaluator, const controllers::ControllerKind& kind,
                                 const controllers::ControllerParams& params)
    : tasks_(std::make_unique<Tasks>(evaluator, kind, params)) {}

EvaluationBatch::~EvaluationBatch() {
  try {
    tasks_->group.wait();
  } catch (...) {  // finish() was not reached (an error elsewhere): the evaluations' own errors are moot
  }
}

void EvaluationBatch::add(const EvalRequest& request) {
  auto& t = *tasks_;
  const auto& genes = t.genes.emplace_back(request.genes.begin(), request.genes.end());
  EvalRequest& r = t.requests.emplace_back(request);
  r.genes = genes;
  Evaluation& out = t.results.emplace_back();
  t.group.run([&t, &r, &out] { out = t.evaluator.evaluate(t.kind, t.params, r); });
}

std::vector<Evaluation> EvaluationBatch::finish() {
  auto& t = *tasks_;
  if (t.group.wait() == tbb::canceled) throw std::runtime_error("an evaluation batch was cancelled before it finished");
  std::vector<Evaluation> out(std::make_move_iterator(t.results.begin()), std::make_move_iterator(t.results.end()));
  t.genes.clear();
  t.requests.clear();
  t.results.clear();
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
    learn.inputs = nullptr;  // the inputs asked for are the scored episode's
    learn.stop_on_touch = false;
    learn.learn_step_offset = learning_offset(g.params, g.learning_steps);
    engine::run_episode(world, start, *controller, learn);
  }
  engine::EpisodeOptions frozen = options;
  frozen.learn = false;
  return engine::run_episode(world, start, *controller, frozen);
}

engine::EpisodeResult test_genome(const Genome& g, const mazes::Maze& testing, const engine::Pose& start,
                                  const engine::EpisodeOptions& options, const mazes::Maze& training,
                                  const engine::EpisodeOptions& learn, const engine::RobotSpec& robot, TestLearn how) {
  const auto& kind = g.kind_ref();
  if (how == TestLearn::none || !kind.learns()) return run_genome(g, testing, robot, start, options, false);
  auto controller = kind.build(g.genes, g.params);
  engine::EpisodeOptions a = learn;
  a.learn = true;
  a.record = false;
  a.stop_on_touch = false;
  a.learn_step_offset = learning_offset(g.params, g.learning_steps);
  if (how == TestLearn::training) {
    const int own = g.origin && g.origin->start >= 0 ? g.origin->start : 0;
    engine::run_episode(training, robot, start_pose(training, own), *controller, a);
  } else {
    engine::run_episode(testing, robot, start, *controller, a);
  }
  engine::EpisodeOptions frozen = options;
  frozen.learn = false;
  return engine::run_episode(testing, robot, start, *controller, frozen);
}
}  // namespace evonav::evolution
