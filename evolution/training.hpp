// Training beyond one maze: which of the mazes a run trains on (mazes/maze_list.hpp) an evaluation uses in a
// generation, and the start poses of its episodes. Every choice is drawn from the run seed's named streams, per
// sample epoch, so a run stays a pure function of its config at any thread count.
//
// Sample epochs. The maze schedule cuts the generations into epochs: `fixed` has one (the first K mazes of the
// list, for the whole run), `rotate` a new one every `maze_rotate_every` generations, `per_generation` one per
// generation. Epoch e draws its K distinct mazes from stream ("mazes", e) by a partial Fisher-Yates shuffle (draw j
// in [i, N) with below(N - i), swap it to place i, for i = 0..K-1). When the epoch changes, the members are evaluated
// again in the new epoch before the generation's offspring, so that survival compares every individual in the same
// mazes.
//
// Start poses. An individual keeps its start slot (phase-1 group g uses slot g mod S, and a child its parent's,
// A15). With `start_poses: fixed`, slot s of a maze is its start s mod its starts (S = the first maze's starts),
// moved by up to `start_jitter_cm` (uniform in a disc) and `start_jitter_deg` when these are set. With `random`,
// S = groups and the slots of a maze are drawn uniformly over its free configuration space: positions uniform in the
// arena shrunk by the radius, headings uniform in [start_heading_min_deg, start_heading_max_deg), keeping in draw
// order the first poses that stand clear of every wall, do not touch a target, and reach every target
// (mazes::reachable_points). The draws of maze m in epoch e come from stream ("starts", e, m) (jitter: "jitter");
// every individual of an epoch meets the same poses, so selection compares controllers, not their luck of draw.
// `start_min_path_cm` > 0 also keeps only poses at least that far (by the shortest path) from every target.
#pragma once

#include "engine/pose.hpp"
#include "io/enum_names.hpp"
#include "mazes/distance_field.hpp"
#include "mazes/maze.hpp"
#include "mazes/maze_list.hpp"
#include "mazes/maze_set.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace evonav::io {
class JsonFields;
}

namespace evonav::evolution {

// fresh: a new sample of generated mazes every generation (evolution/fresh.hpp).
enum class MazeSchedule { fixed, rotate, per_generation, fresh };
inline constexpr io::EnumNames<MazeSchedule, 4> kMazeScheduleNames{{{MazeSchedule::fixed, "fixed"},
                                                                     {MazeSchedule::rotate, "rotate"},
                                                                     {MazeSchedule::per_generation, "per_generation"},
                                                                     {MazeSchedule::fresh, "fresh"}}};
// How an objective is taken over the mazes of an evaluation (each maze's value is the mean over its starts).
enum class Aggregate { mean, min };
inline constexpr io::EnumNames<Aggregate, 2> kAggregateNames{{{Aggregate::mean, "mean"}, {Aggregate::min, "min"}}};
// How a learning kind's lifetime learning (CPNC's Kohonen layer) meets the mazes of one evaluation. `reset`: each
// episode's controller starts from the genome (Interact #a, then the scored #b, in every maze), and the Lamarckian
// write-back takes the weights learnt from the individual's own slot in the first maze. `reset_mean`: the same
// episodes, and the write-back takes the mean of the weights learnt from that slot in every maze. `carry`: one
// controller for the whole evaluation, its learnt weights carried from episode to episode (#a, #b in each maze in
// turn). `learn_first`: one controller runs Interact #a in every episode, then the scored #b of every episode with the
// weights learnt over all of them. Under `carry` and `learn_first` the write-back takes the weights at the end.
enum class MazeLearning { reset, reset_mean, carry, learn_first };
inline constexpr io::EnumNames<MazeLearning, 4> kMazeLearningNames{{{MazeLearning::reset, "reset"},
                                                                     {MazeLearning::reset_mean, "reset_mean"},
                                                                     {MazeLearning::carry, "carry"},
                                                                     {MazeLearning::learn_first, "learn_first"}}};
// A15: where an individual is evaluated in phase 2.
enum class StartAssignment { inherit, all };
inline constexpr io::EnumNames<StartAssignment, 2> kStartAssignmentNames{
    {{StartAssignment::inherit, "inherit"}, {StartAssignment::all, "all"}}};
// What a phase-1 group holds fixed over several mazes: its start slot in every maze of the evaluation (`start`), or
// one maze of the evaluation's sample, maze g mod K, from every start slot (`maze`). Phase 2 is the same for both.
enum class GroupsBy { start, maze };
inline constexpr io::EnumNames<GroupsBy, 2> kGroupsByNames{{{GroupsBy::start, "start"}, {GroupsBy::maze, "maze"}}};
enum class StartPoses { fixed, random };
inline constexpr io::EnumNames<StartPoses, 2> kStartPosesNames{
    {{StartPoses::fixed, "fixed"}, {StartPoses::random, "random"}}};
// Which genomes a run's best_f1, best_f2 and front files name: the last population's (train) or the best on the
// validation mazes over the run (validation).
enum class Champion { train, validation };
inline constexpr io::EnumNames<Champion, 2> kChampionNames{
    {{Champion::train, "train"}, {Champion::validation, "validation"}}};

// The sample epoch of generation g (1-based) under a schedule.
int sample_epoch(MazeSchedule schedule, int rotate_every, int generation);
// The K maze indices (into a list of n) of epoch e: the first K for `fixed`, else drawn from stream ("mazes", e).
std::vector<int> maze_sample(MazeSchedule schedule, int n, int k, std::uint64_t seed, int epoch);

struct StartSampling {
  StartPoses poses = StartPoses::fixed;
  double heading_min_deg = -180.0, heading_max_deg = 180.0;  // random
  double jitter_cm = 0.0, jitter_deg = 0.0;                  // fixed
  // random: the least shortest path (cm, in the free configuration space) from a drawn pose to every target's touch
  // disc; 0 for none. Checked on the distance field (mazes/distance_field.hpp) with its one-cell slack, so that the
  // exact path is never shorter.
  double min_path_cm = 0.0;
  double radius = 2.75, touch_radius = 2.75;                 // of the robot
  bool varied() const { return poses == StartPoses::random || jitter_cm > 0.0 || jitter_deg > 0.0; }
};
// The poses of slots 0..slots-1 of maze `m` (its index in the training list) in epoch e. Throws std::runtime_error
// when no reachable pose turns up in 4,096 draws.
// `field`, when given, is the maze's distance field for the robot (its field is made there if needed, and kept).
std::vector<engine::Pose> slot_poses(const mazes::Maze& maze, int m, int slots, const StartSampling& how,
                                     std::uint64_t seed, int epoch, const mazes::SharedDistanceField* field = nullptr);

}  // namespace evonav::evolution
