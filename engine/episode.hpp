// One interaction sequence (SPEC 4): from a start pose with every target present, read the sensors, ask the
// controller, move; stop at a collision, at the step budget or (test-maze evaluation) at the first touch.
//
// F1 term per step: V (1 - sqrt(dv)) (1 - I), V = |wL + wR| / (2 max_wheel), dv = |wL - wR| / (2 max_wheel)
//   (both in [0, 1]; for max_wheel = 0.5 these are the paper's |wL + wR| and |wL - wR|), I = max IR value
//   read before the move.
// F2 term per step: H if the step touched a target, else 1 / (1 + d), d = distance from the centre to the
//   nearest present target after the move.
// F1 and F2 are the sums over the steps made, divided by max_steps. A colliding step scores nothing.
// A29 on_contact: `end` (SPEC 2) ends the episode at the colliding step; `stop` puts the robot back where the
//   step began, the step counts as made (and scores nothing), and the episode goes on.
// Clustering diagnostics (always recorded, for controllers with classes): the steps each class won and the
//   mean distance from an input to its winner's prototype (quantisation error).
#pragma once

#include "controllers/controller.hpp"
#include "engine/pose.hpp"
#include "engine/robot.hpp"
#include "io/enum_names.hpp"
#include "mazes/maze.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace evonav::engine {

class Objective;  // engine/objectives.hpp

class World;
class TargetField;

enum class OnContact { end, stop };
inline constexpr io::EnumNames<OnContact, 2> kOnContactNames{{{OnContact::end, "end"}, {OnContact::stop, "stop"}}};
inline std::string to_string(OnContact v) { return io::name_of(kOnContactNames, v); }
// "end" or "stop"; throws std::invalid_argument otherwise.
inline OnContact on_contact_from_string(const std::string& s) { return io::value_of(kOnContactNames, s, "on_contact"); }

// F1's speed term V (paper 3.4: "the sum of the wheel speeds (forward or backward)").
enum class F1Speed {
  abs,      // |wL + wR| (the paper's words; SPEC 4)
  forward,  // max(0, wL + wR): a labelled deviation that does not reward reversing
};
inline constexpr io::EnumNames<F1Speed, 2> kF1SpeedNames{{{F1Speed::abs, "abs"}, {F1Speed::forward, "forward"}}};
inline std::string to_string(F1Speed v) { return io::name_of(kF1SpeedNames, v); }
// Throws std::invalid_argument naming the allowed values.
inline F1Speed f1_speed_from_string(const std::string& s) { return io::value_of(kF1SpeedNames, s, "f1_speed"); }

// What an episode's scores are read under: a run's config and a genome's recorded environment hold these
// (evolution/config.hpp, evolution/genome.hpp), which keep them flat in their JSON.
struct EpisodeReadings {
  int max_steps = 200;
  double target_score = 50.0;             // H
  OnContact on_contact = OnContact::end;  // A29 switch
  F1Speed f1_speed = F1Speed::abs;        // labelled deviation: abs is the paper's F1
  // The objectives MOOP optimises, by name (engine/objectives.hpp); empty: the paper's f1 and f2. F1 and F2 are
  // scored in every episode; the others named here are scored too.
  std::vector<std::string> objectives;

  bool operator==(const EpisodeReadings&) const = default;
};

// One episode: its readings and how this episode is run.
struct EpisodeOptions : EpisodeReadings {
  bool learn = false;          // Interact #a: call the controller's learning hook every step
  bool stop_on_touch = false;  // test-maze evaluation: the first touch ends the episode ("reached")
  bool record = false;         // keep the trajectory
  bool conduct = false;        // count EpisodeResult's near_wall_steps and closing_steps (left 0 otherwise)
  // When set, every step's 16 inputs are appended to it: what a measure of the inputs needs, at a fraction of the
  // cost of `record`.
  std::vector<controllers::Inputs>* inputs = nullptr;
  int learn_step_offset = 0;  // A23 lifetime: learning step j of this episode is step offset + j of the life
  // The seed of this episode's noise stream, when the robot spec has noise (RobotSpec::noisy): the caller derives it
  // from what identifies the episode (run seed, generation, individual, maze, start), so an episode's noise is the
  // same on any thread. The sensors draw first, in sensor order, then the wheels, every step.
  std::uint64_t noise_seed = 0;

  // The objectives of `objectives` besides f1 and f2, in order, scored into EpisodeResult::extra.
  std::vector<const Objective*> extra;

  EpisodeOptions() = default;
  // Throws std::invalid_argument for an objective that is not registered.
  explicit EpisodeOptions(const EpisodeReadings& readings);
};

enum class EndReason { budget, collision, reached };
inline constexpr io::EnumNames<EndReason, 3> kEndReasonNames{
    {{EndReason::budget, "budget"}, {EndReason::collision, "collision"}, {EndReason::reached, "reached"}}};
inline std::string to_string(EndReason v) { return io::name_of(kEndReasonNames, v); }

struct StepRecord {
  int step = 0;  // 0 is the start pose; step j is the pose after the j-th move
  Pose pose;
  double wheel_left = 0.0, wheel_right = 0.0;  // wheel speeds of this step (the clamped commands when instant)
  double f1_term = 0.0, f2_term = 0.0;
  int controller_class = -1;     // e.g. the winning Kohonen neuron
  controllers::Inputs inputs{};  // sensor values read before this step's move
  std::vector<int> touched;      // target indices touched by this step
  bool reappeared = false;
  bool collided = false;
};

// The events of a step as text, `|`-joined: `touch:I` for each target touched, `reappear`, `collision` (empty if
// none); the `event` column of `evonav drive` and of Python trajectories.
std::string event_text(const StepRecord& r);

inline constexpr double kNearWallReading = 0.1;  // an IR value: a wall within 90% of ir_range

struct EpisodeResult {
  double f1 = 0.0;
  double f2 = 0.0;
  int steps = 0;  // steps made, the colliding one included
  EndReason end = EndReason::budget;
  std::vector<int> touched;   // target indices in the order they were touched
  int first_touch_step = -1;  // step of the first touch, -1 if none
  double path_length = 0.0;   // cm travelled by the centre
  Pose start;
  Pose final_pose;
  int contacts = 0;                    // blocked steps (on_contact = stop) or the colliding one (end)
  // With EpisodeOptions::conduct, conduct that does not depend on the maze's layout: steps whose IR readings (those the controller acted on) put a
  // wall within range (some reading at least kNearWallReading), and steps after the first whose F2 term rose (the
  // straight line to the nearest present target got shorter, or a target was touched).
  int near_wall_steps = 0, closing_steps = 0;
  std::vector<int> class_steps;        // steps won by each class (controllers with classes; empty otherwise)
  double quantisation_error = 0.0;     // mean distance from a step's input to its winner's prototype
  std::vector<StepRecord> trajectory;  // only with EpisodeOptions::record; trajectory[0] is the start
  // The objectives of EpisodeOptions::extra with their values, in order.
  std::vector<std::pair<std::string, double>> extra;
};

// Clustering figures of one episode (paper: the Kohonen layer "clusters what the robot senses").
struct ClusterStats {
  bool valid = false;      // false for controllers without classes
  int classes = 0;         // neurons
  int used = 0;            // classes that won at least one step
  int used_5pct = 0;       // classes that won at least 5% of the steps
  int dead = 0;            // classes that won no step
  double top_share = 0.0;  // share of the steps won by the most frequent class
  double quantisation_error = 0.0;
};
ClusterStats cluster_stats(const EpisodeResult& r);

// One episode step by step, for callers that choose the wheels themselves (the Python MazeEnv): the sensing,
// motion, contact rule and scoring of run_episode, which is built on it.
class EpisodeStepper {
 public:
  EpisodeStepper(World& world, const EpisodeOptions& options);
  ~EpisodeStepper();
  // Places the robot at `start` with every target present. Throws std::invalid_argument for a start touching a wall.
  void reset(const Pose& start);
  // The same, with the episode's noise drawn from `noise_seed` (EpisodeOptions::noise_seed) from now on.
  void reset(const Pose& start, std::uint64_t noise_seed);
  // The 16 sensor values at the current pose; the next advance() scores I from them.
  const controllers::Inputs& sense();
  struct Step {
    double wheel_left = 0.0,
           wheel_right = 0.0;  // the wheel speeds of this step: clamped commands (A30 instant) or ramped
    double f1_term = 0.0, f2_term = 0.0;
    bool collided = false;
    int touched = 0;     // targets touched by this step
    double moved = 0.0;  // cm travelled by the centre
    bool done = false;   // the episode ended with this step
    EndReason end = EndReason::budget;
  };
  // Moves for one control step with these wheel commands (clamped to the robot's range).
  Step advance(double wheel_left, double wheel_right);
  int steps() const { return steps_; }
  bool done() const { return done_; }
  // The sums of the terms of EpisodeOptions::extra so far, in order.
  const std::vector<double>& extra_sums() const { return extra_sums_; }
  const TargetField& targets() const;
  const World& world() const { return world_; }

 private:
  World& world_;
  EpisodeOptions options_;
  struct Parts;
  std::unique_ptr<Parts> parts_;
  controllers::Inputs x_{};
  double wheel_left_ = 0.0, wheel_right_ = 0.0;  // A30 ramp: the speeds of the last step (0 at rest)
  std::vector<double> extra_sums_;
  bool geodesic_ = false;          // some objective reads the geodesic distance
  std::vector<char> running_max_;  // per objective of options_.extra: keeps its largest term, not the sum
  double start_geodesic_ = 0.0;
  double nearest_geodesic(mazes::Vec2 centre) const;
  int steps_ = 0;
  bool done_ = false;
};

// Runs one episode in `world` (whose robot is re-placed at `start`). Throws std::invalid_argument for a start
// pose that touches a wall.
EpisodeResult run_episode(World& world, const Pose& start, controllers::Controller& controller,
                          const EpisodeOptions& options);
// Convenience: builds the world for this one episode.
EpisodeResult run_episode(const mazes::Maze& maze, const RobotSpec& spec, const Pose& start,
                          controllers::Controller& controller, const EpisodeOptions& options);

}  // namespace evonav::engine
