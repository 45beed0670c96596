// Objectives: what an episode scores (paper 3.4: F1 and F2), as plug-in points. An objective has a name (its
// config and CSV name), a direction, a term per control step and an end-of-episode value made from the terms'
// sum (its normalisation). F1 and F2 are registered here; another objective is one class and one add() call
// (tests/test_objectives.cpp adds a third). A run names its objectives in its config (`objectives`, default
// ["f1", "f2"]); MOOP optimises all of them, SOOP-F1 and SOOP-F2 the one they name.
#pragma once

#include "engine/episode.hpp"
#include "engine/robot.hpp"
#include "io/registry.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace evonav::engine {

// What an objective sees of one control step that moved (a blocked or colliding step scores nothing, A29).
struct StepView {
  double wheel_left = 0.0, wheel_right = 0.0;  // the step's wheel speeds (rad/s)
  double speed_scale = 1.0;                    // 1 / (2 max_wheel)
  double ir_max = 0.0;                         // the largest IR reading before the move
  double moved = 0.0;                          // cm travelled by the centre
  int touched = 0;                             // targets touched by this step
  double nearest_target = 0.0;  // cm from the centre to the nearest present target after a step that touched none
  int step = 0;                 // the step's index, 1-based
  // With an objective that needs_geodesic(): the shortest path in the free configuration space from the centre to
  // the touch disc of the nearest present target after the step (0 on a touch; infinity when none is reachable),
  // and the same from the episode's start.
  double geodesic = 0.0, start_geodesic = 0.0;
  const RobotSpec* robot = nullptr;
  const EpisodeOptions* options = nullptr;
};

class Objective {
 public:
  virtual ~Objective() = default;
  virtual std::string name() const = 0;
  // Larger is better (true for F1 and F2); NSGA-II minimises the negated value.
  virtual bool maximise() const { return true; }
  // The term of one step.
  virtual double step(const StepView& s) const = 0;
  // The episode's value from the sum of its terms (the largest term when running_max()); F1 and F2 divide by the
  // step budget (paper 3.4).
  virtual double value(double sum, int steps, const EpisodeOptions& options) const;
  // Whether the episode keeps its largest term instead of the sum.
  virtual bool running_max() const { return false; }
  // Whether its terms read StepView::geodesic (the episode then looks the distance fields up every step).
  virtual bool needs_geodesic() const { return false; }
};

// F1's term (paper 3.4): V (1 - sqrt(dV)) (1 - i) with wheel speeds scaled by 1 / (2 max_wheel). Inline: the
// stepper calls it every step.
inline double f1_term(const StepView& s) {
  const double wl = s.wheel_left, wr = s.wheel_right, scale = s.speed_scale;
  const double v = s.options->f1_speed == F1Speed::abs ? std::abs(wl + wr) : std::max(0.0, wl + wr);
  return v * scale * (1.0 - std::sqrt(std::abs(wl - wr) * scale)) * (1.0 - s.ir_max);
}
// F2's term (paper 3.4): H on a step that touches a target, else 1 / (1 + d) to the nearest present target.
inline double f2_term(const StepView& s) {
  return s.touched > 0 ? s.options->target_score : 1.0 / (1.0 + s.nearest_target);
}

// The objectives that follow the maze, each in its own file: f2_geodesic (F2 with the geodesic distance),
// progress (the share of the start's geodesic distance covered at the best point) and reach (a touch or none).
std::unique_ptr<Objective> make_f2_geodesic();
std::unique_ptr<Objective> make_progress();
std::unique_ptr<Objective> make_reach();

// Objectives by name. The built-in `f1` and `f2` are always present.
class ObjectiveRegistry : public io::Registry<Objective> {
 public:
  static ObjectiveRegistry& instance();

 private:
  ObjectiveRegistry();
};

// The default objectives of a run: the paper's.
inline const std::vector<std::string>& paper_objectives() {
  static const std::vector<std::string> names = {"f1", "f2"};
  return names;
}

}  // namespace evonav::engine
