#include "evolution/evaluate.hpp"

#include "engine/world.hpp"
#include "evolution/genome.hpp"
#include "io/random.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <deque>
#include <stdexcept>

namespace evonav::evolution {

struct Evaluator::Worlds {
  tbb::enumerable_thread_specific<std::vector<std::unique_ptr<engine::World>>> per_thread;
};

Evaluator::Evaluator(const mazes::Maze& maze, const engine::RobotSpec& robot, engine::EpisodeOptions options)
    : Evaluator(std::vector<mazes::Maze>{maze}, robot, std::move(options), Aggregate::mean) {}

Evaluator::Evaluator(std::vector<mazes::Maze> mazes, const engine::RobotSpec& robot, engine::EpisodeOptions options,
                     Aggregate aggregate, MazeLearning learning)
    : mazes_(std::move(mazes)),
      robot_(robot),
      options_(options),
      aggregate_(aggregate),
      learning_(learning),
      worlds_(std::make_unique<Worlds>()) {
  if (mazes_.empty()) throw std::invalid_argument("an evaluator needs at least one maze");
  options_.record = false;
  options_.learn = false;
  engine::init_box2d();
  share_fields({});
}

void Evaluator::share_fields(std::vector<std::shared_ptr<const mazes::SharedDistanceField>> fields) {
  fields_ = fields.size() == mazes_.size() ? std::move(fields)
                                           : mazes::shared_fields(mazes_, robot_.radius, robot_.touch_radius);
}

Evaluator::~Evaluator() = default;

void Evaluator::replace_mazes(std::vector<mazes::Maze> mazes,
                              std::vector<std::shared_ptr<const mazes::SharedDistanceField>> fields) {
  if (mazes.empty()) throw std::invalid_argument("an evaluator needs at least one maze");
  mazes_ = std::move(mazes);
  worlds_ = std::make_unique<Worlds>();  // the worlds of the mazes before go with them
  share_fields(std::move(fields));
}

engine::World& Evaluator::world(int maze) const {
  auto& worlds = worlds_->per_thread.local();
  if (worlds.empty()) worlds.resize(mazes_.size());
  auto& w = worlds.at(static_cast<std::size_t>(maze));
  if (!w) {
    w = std::make_unique<engine::World>(mazes_[static_cast<std::size_t>(maze)], robot_);
    w->share_distance_field(fields_.at(static_cast<std::size_t>(maze)));
  }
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

namespace {

// Objective sums of the episodes of one maze, and the running aggregate over the mazes.
struct Tally {
  double f1 = 0.0, f2 = 0.0;
  std::vector<double> extra;
  int episodes = 0;
};

void fold(Evaluation& e, const Tally& t, Aggregate how, bool first) {
  const double n = static_cast<double>(t.episodes);
  const auto take = [&](double& into, double sum) {
    const double v = sum / n;
    into = first ? v : how == Aggregate::min ? std::min(into, v) : into + v;
  };
  take(e.f1, t.f1);
  take(e.f2, t.f2);
  for (std::size_t k = 0; k < e.extra.size(); ++k) take(e.extra[k], t.extra[k]);
}

// The figures of an evaluation's scored episodes besides its objectives, summed, then averaged by finish().
struct Sums {
  int touches = 0, reached = 0;
  double behaviour[2] = {0.0, 0.0}, conduct[2] = {0.0, 0.0};

  void add(const engine::EpisodeResult& r, const mazes::Maze& maze, Evaluation& e) {
    touches += static_cast<int>(r.touched.size());
    reached += r.touched.empty() ? 0 : 1;
    behaviour[0] += r.final_pose.x / maze.width;
    behaviour[1] += r.final_pose.y / maze.height;
    conduct[0] += static_cast<double>(r.near_wall_steps) / std::max(1, r.steps);
    conduct[1] += static_cast<double>(r.closing_steps) / std::max(1, r.steps - 1);
    const Clustering c = clustering_of(engine::cluster_stats(r));
    e.clustering.valid = c.valid;
    e.clustering.used += c.used;
    e.clustering.used_5pct += c.used_5pct;
    e.clustering.dead += c.dead;
    e.clustering.top_share += c.top_share;
    e.clustering.quantisation_error += c.quantisation_error;
  }

  void finish(Evaluation& e, std::size_t episodes) const {
    const double n = static_cast<double>(episodes);
    for (double* v : {&e.clustering.used, &e.clustering.used_5pct, &e.clustering.dead, &e.clustering.top_share,
                      &e.clustering.quantisation_error}) {
      *v /= n;
    }
    e.touches = touches / static_cast<int>(episodes);
    e.reached = reached / n;
    e.behaviour = {behaviour[0] / n, behaviour[1] / n};
    e.wall_and_heading = {conduct[0] / n, conduct[1] / n};
  }
};

// reset_mean: the mean over mazes of what Interact #a learnt, kept as a sum of (learnt - genome) gene by gene, so
// that a gene learning does not touch gets + 0 and keeps its bits.
struct MeanWriteBack {
  std::vector<double> sum;
  long long steps = 0;
  int count = 0;

  void add(const controllers::Controller& c, std::span<const double> genes, int a_steps) {
    std::vector<double> g(genes.begin(), genes.end());
    c.learnt_genes(g);
    sum.resize(g.size(), 0.0);
    for (std::size_t k = 0; k < g.size(); ++k) sum[k] += g[k] - genes[k];
    steps += a_steps;
    ++count;
  }

  void write(Evaluation& e, std::span<const double> genes, const controllers::ControllerParams& p) const {
    if (count == 0) return;
    for (std::size_t k = 0; k < e.genes.size(); ++k) e.genes[k] = genes[k] + sum[k] / count;
    if (p.alpha_schedule == controllers::AlphaSchedule::lifetime) e.learning_steps += steps / count;  // A23
  }
};

}  // namespace

Evaluation Evaluator::evaluate(const controllers::ControllerKind& kind, const controllers::ControllerParams& params,
                               const EvalRequest& request) const {
  Evaluation e;
  e.genes.assign(request.genes.begin(), request.genes.end());
  e.learning_steps = request.learning_steps;
  e.extra.assign(options_.extra.size(), 0.0);
  std::vector<EvalEpisode> episodes = request.episodes;
  if (episodes.empty()) {
    for (const int s : request.starts) episodes.push_back({0, s, start_pose(mazes_.front(), s)});
  }
  const bool noisy = robot_.noisy();
  const bool learning = kind.learns() && request.learn;
  // carry and learn_first: one controller for the whole evaluation; under the lifetime schedule (A23) its learning
  // steps count on from episode to episode.
  const bool carried = learning && (learning_ == MazeLearning::carry || learning_ == MazeLearning::learn_first);
  std::unique_ptr<controllers::Controller> shared = carried ? kind.build(request.genes, params) : nullptr;
  long long lived = 0;
  const auto interact_a = [&](controllers::Controller& c, const EvalEpisode& ep) {
    engine::EpisodeOptions learn = options_;
    learn.learn = true;
    learn.learn_step_offset = learning_offset(params, request.learning_steps + lived);
    if (noisy) {
      learn.noise_seed = io::stream_seed(request.noise_seed, "learn", static_cast<std::uint64_t>(ep.maze),
                                         static_cast<std::uint64_t>(ep.slot));
    }
    const auto a = engine::run_episode(world(ep.maze), ep.pose, c, learn);
    if (carried) lived += a.steps;
    return a;
  };
  if (carried && learning_ == MazeLearning::learn_first)
    std::for_each(episodes.begin(), episodes.end(), [&](auto& ep) { interact_a(*shared, ep); });
  MeanWriteBack mean;  // reset_mean
  Sums sums;
  int mazes = 0;
  Tally tally;
  tally.extra.assign(e.extra.size(), 0.0);
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const EvalEpisode& ep = episodes[i];
    std::unique_ptr<controllers::Controller> own = carried ? nullptr : kind.build(request.genes, params);
    controllers::Controller& controller = carried ? *shared : *own;
    if (learning && learning_ != MazeLearning::learn_first) {
      const auto a = interact_a(controller, ep);  // Interact #a
      const bool own_slot = params.lamarckian && !carried && ep.slot == request.own_start;
      if (own_slot && learning_ == MazeLearning::reset && ep.maze == episodes.front().maze) {
        controller.learnt_genes(e.genes);                                                                // A12
        if (params.alpha_schedule == controllers::AlphaSchedule::lifetime) e.learning_steps += a.steps;  // A23
      } else if (own_slot && learning_ == MazeLearning::reset_mean) {
        mean.add(controller, request.genes, a.steps);
      }
    }
    engine::EpisodeOptions scored = options_;
    if (noisy) {
      scored.noise_seed = io::stream_seed(request.noise_seed, "scored", static_cast<std::uint64_t>(ep.maze),
                                          static_cast<std::uint64_t>(ep.slot));
    }
    const auto r = engine::run_episode(world(ep.maze), ep.pose, controller, scored);  // Interact #b
    tally.f1 += r.f1;
    tally.f2 += r.f2;
    for (std::size_t k = 0; k < e.extra.size(); ++k) tally.extra[k] += r.extra[k].second;
    ++tally.episodes;
    sums.add(r, mazes_[static_cast<std::size_t>(ep.maze)], e);
    if (i + 1 == episodes.size() || episodes[i + 1].maze != ep.maze) {  // the last episode of this maze
      fold(e, tally, aggregate_, mazes == 0);
      ++mazes;
      tally = Tally{0.0, 0.0, std::vector<double>(e.extra.size(), 0.0), 0};
    }
  }
  mean.write(e, request.genes, params);
  if (carried && params.lamarckian) {
    shared->learnt_genes(e.genes);
    if (params.alpha_schedule == controllers::AlphaSchedule::lifetime) e.learning_steps += lived;
  }
  if (aggregate_ == Aggregate::mean && mazes > 1) {
    e.f1 /= mazes;
    e.f2 /= mazes;
    for (double& v : e.extra) v /= mazes;
  }
  sums.finish(e, episodes.size());
  return e;
}

const std::vector<double>& descriptor(const Evaluation& e, const std::string& name) {
  return name == "wall_and_heading" ? e.wall_and_heading : e.behaviour;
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
