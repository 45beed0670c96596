// Evaluating genomes in a maze (paper 3.5): a learning kind runs Interact #a (learning on) and then Interact #b
// (frozen) from the same start; F1 and F2 come from #b. Other kinds run #b only. Evaluation uses no randomness,
// so batches run in parallel (oneTBB, EvaluationBatch below) with results independent of the thread count. Each
// thread keeps its own Box2D world of the maze.
#pragma once

#include "controllers/kind.hpp"
#include "engine/episode.hpp"
#include "engine/robot.hpp"
#include "evolution/training.hpp"
#include "mazes/distance_field.hpp"
#include "mazes/maze.hpp"

#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace evonav::engine {
class World;
}

namespace evonav::evolution {

// Clustering figures of a scored episode (engine::ClusterStats), averaged over the starts of an evaluation.
struct Clustering {
  bool valid = false;      // false for kinds without classes
  double used = 0.0;       // classes that won at least one step
  double used_5pct = 0.0;  // classes that won at least 5% of the steps
  double dead = 0.0;       // classes that won no step
  double top_share = 0.0;  // share of the steps of the most frequent class
  double quantisation_error = 0.0;
};
Clustering clustering_of(const engine::ClusterStats& s);

struct Evaluation {
  double f1 = 0.0;
  double f2 = 0.0;
  std::vector<double> extra;     // the objectives besides F1 and F2 (EpisodeOptions::extra), averaged over starts
  int touches = 0;               // targets touched in Interact #b (averaged over starts for `all`, rounded down)
  std::vector<double> genes;     // the genome after evaluation: learnt first layer when Lamarckian (A12)
  Clustering clustering;         // of Interact #b
  long long learning_steps = 0;  // A23 lifetime: the life's learning steps after this evaluation
  double reached = 0.0;          // share of the scored episodes (Interact #b) that touched a target
  // The behaviour descriptor final_position: the robot's final (x / width, y / height), averaged over the scored
  // episodes of the evaluation (over its mazes and starts alike), each in [0, 1].
  std::vector<double> behaviour;
  // The descriptor wall_and_heading, which does not depend on the maze's layout: the share of steps with a wall
  // within IR range and the share of steps (after the first) that closed on the nearest target in a straight line
  // (engine::EpisodeResult), averaged over the scored episodes likewise.
  std::vector<double> wall_and_heading;
};

// Evaluation::behaviour or ::wall_and_heading, by the descriptor's name (the setting behaviour, search.hpp).
const std::vector<double>& descriptor(const Evaluation& e, const std::string& name);

// One episode of an evaluation: maze `maze` of the evaluator's list, from start slot `slot` at `pose`.
struct EvalEpisode {
  int maze = 0;
  int slot = 0;
  engine::Pose pose;
};

// One evaluation request: genes of `kind` evaluated from the first maze's start points `starts` (objectives
// averaged), or, when `episodes` is given, in those episodes instead. Over several mazes, an objective is the mean
// over a maze's episodes, then the evaluator's aggregate (mean or min) over the mazes. For a learning kind the
// evaluator's MazeLearning (training.hpp) says where each episode's controller starts; by default from the genome
// (Interact #a, then the scored #b, in every maze), with the Lamarckian write-back of the weights learnt from slot
// `own_start` of the first maze.
struct EvalRequest {
  std::span<const double> genes;
  std::vector<int> starts;
  int own_start = 0;
  long long learning_steps = 0;  // A23 lifetime: learning steps the genome has lived through
  bool learn = true;             // false: the frozen episode only, without the Interact #a before it
  std::vector<EvalEpisode> episodes = {};
  // With a noisy robot: the evaluation's noise stream, from which each episode's comes (by maze and slot).
  std::uint64_t noise_seed = 0;
};

class Evaluator {
 public:
  Evaluator(const mazes::Maze& maze, const engine::RobotSpec& robot, engine::EpisodeOptions options);
  Evaluator(std::vector<mazes::Maze> mazes, const engine::RobotSpec& robot, engine::EpisodeOptions options,
            Aggregate aggregate, MazeLearning learning = MazeLearning::reset);
  ~Evaluator();

  Evaluation evaluate(const controllers::ControllerKind& kind, const controllers::ControllerParams& params,
                      const EvalRequest& request) const;

  // Evaluates in these mazes from now on (a fresh sample epoch); only between evaluations. `fields`, one per maze
  // (of this robot) or none, are the mazes' distance fields, perhaps made already.
  void replace_mazes(std::vector<mazes::Maze> mazes,
                     std::vector<std::shared_ptr<const mazes::SharedDistanceField>> fields = {});

  const mazes::Maze& maze() const { return mazes_.front(); }
  const std::vector<mazes::Maze>& mazes() const { return mazes_; }
  const engine::EpisodeOptions& options() const { return options_; }

 private:
  engine::World& world(int maze) const;
  void share_fields(std::vector<std::shared_ptr<const mazes::SharedDistanceField>> fields);
  std::vector<mazes::Maze> mazes_;
  // One distance field per maze, whichever thread's world asks for it first making it for all.
  std::vector<std::shared_ptr<const mazes::SharedDistanceField>> fields_;
  engine::RobotSpec robot_;
  engine::EpisodeOptions options_;
  Aggregate aggregate_ = Aggregate::mean;
  MazeLearning learning_ = MazeLearning::reset;
  struct Worlds;
  std::unique_ptr<Worlds> worlds_;
};

// Evaluations started one at a time: each runs on a worker thread while the caller goes on preparing the next
// requests (the procedure varies the next children meanwhile), so that work overlaps the evaluations. The results
// are those of Evaluator::evaluate, in the order the requests were added, at any thread count.
class EvaluationBatch {
 public:
  EvaluationBatch(const Evaluator& evaluator, const controllers::ControllerKind& kind,
                  const controllers::ControllerParams& params);
  ~EvaluationBatch();  // waits for the evaluations started
  EvaluationBatch(const EvaluationBatch&) = delete;
  EvaluationBatch& operator=(const EvaluationBatch&) = delete;

  void add(const EvalRequest& request);  // starts it; the batch keeps its own copy of the genes
  std::vector<Evaluation> finish();      // waits; the results in the order of add (rethrows an evaluation's error)

 private:
  struct Tasks;
  std::unique_ptr<Tasks> tasks_;
};

engine::Pose start_pose(const mazes::Maze& maze, int start);

// The step offset of an Interact #a (A23): the life's count of learning steps with the `lifetime` schedule (capped at
// 10^9), 0 with `episode`.
int learning_offset(const controllers::ControllerParams& p, long long lived);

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

// A26: how the generalisation test lets a learning kind learn before its frozen test episode.
enum class TestLearn {
  none,      // frozen as stored (A7)
  training,  // an Interact #a in the training maze from the genome's own start, then frozen
  testing,   // an Interact #a in the testing maze from the test start, then frozen
};
inline constexpr io::EnumNames<TestLearn, 3> kTestLearnNames{
    {{TestLearn::none, "none"}, {TestLearn::training, "training"}, {TestLearn::testing, "testing"}}};
inline std::string to_string(TestLearn v) { return io::name_of(kTestLearnNames, v); }
// Throws std::invalid_argument naming the allowed values.
inline TestLearn test_learn_from_string(const std::string& s) { return io::value_of(kTestLearnNames, s, "test_learn"); }

// The test episode of `g` in `testing` from `start` after the learning `how` asks for: an Interact #a of
// `learn` options (the training episode's length and contact rule) in `training` from the genome's origin
// start (or start 0), or in `testing` from `start`.
engine::EpisodeResult test_genome(const Genome& g, const mazes::Maze& testing, const engine::Pose& start,
                                  const engine::EpisodeOptions& options, const mazes::Maze& training,
                                  const engine::EpisodeOptions& learn, const engine::RobotSpec& robot, TestLearn how);

}  // namespace evonav::evolution
