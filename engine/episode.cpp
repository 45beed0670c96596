#include "engine/episode.hpp"

#include "engine/sensors.hpp"
#include "engine/targets.hpp"
#include "engine/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace evonav::engine {

std::string to_string(EndReason reason) {
  switch (reason) {
    case EndReason::budget: return "budget";
    case EndReason::collision: return "collision";
    case EndReason::reached: return "reached";
  }
  return "?";
}

EpisodeResult run_episode(World& world, const Pose& start, controllers::Controller& controller,
                          const EpisodeOptions& options) {
  if (options.max_steps < 1) throw std::invalid_argument("max_steps must be >= 1");
  const RobotSpec& spec = world.spec();
  const SensorArray sensors(spec);
  TargetField targets(world.maze().targets, spec.radius);  // A5: touch radius = robot radius
  world.place(start);
  controller.begin_episode(options.learn);

  EpisodeResult result;
  result.start = world.pose();
  if (options.record) {
    result.trajectory.reserve(options.max_steps + 1);
    StepRecord first;
    first.pose = result.start;
    result.trajectory.push_back(first);
  }
  const double speed_scale = 1.0 / (2.0 * spec.max_wheel);
  double f1_sum = 0.0, f2_sum = 0.0;
  controllers::Inputs x{};
  for (int j = 0; j < options.max_steps; ++j) {
    sensors.read(world, targets, x);
    const controllers::Wheels w = controller.act(x);
    if (options.learn) controller.learn(x, j);
    const double wl = std::clamp(w.left, -spec.max_wheel, spec.max_wheel);
    const double wr = std::clamp(w.right, -spec.max_wheel, spec.max_wheel);
    const Pose before = world.pose();
    const bool collided = world.step(wl, wr);
    result.steps = j + 1;
    // The step's record, only when recording (the loop is the hottest path of the project).
    const auto record = [&]() -> StepRecord& {
      StepRecord& rec = result.trajectory.emplace_back();
      rec.step = j + 1;
      rec.pose = world.pose();
      rec.wheel_left = wl;
      rec.wheel_right = wr;
      rec.controller_class = controller.last_class();
      rec.inputs = x;
      return rec;
    };
    if (collided) {
      result.end = EndReason::collision;
      result.path_length += mazes::distance(before.position(), world.pose().position());
      if (options.record) record().collided = true;
      break;
    }
    result.path_length += std::abs(spec.wheel_radius * (wl + wr) / 2.0) * spec.dt;
    const double ir_max = *std::max_element(x.begin(), x.begin() + kSensorPlaces);
    const double f1 = std::abs(wl + wr) * speed_scale * (1.0 - std::sqrt(std::abs(wl - wr) * speed_scale)) * (1.0 - ir_max);
    const int touched = targets.update(world.pose().position());
    const double f2 = touched > 0 ? options.target_score : 1.0 / (1.0 + targets.nearest_distance(world.pose().position()));
    f1_sum += f1;
    f2_sum += f2;
    if (touched > 0) {
      if (result.first_touch_step < 0) result.first_touch_step = j + 1;
      result.touched.insert(result.touched.end(), targets.touched().begin(), targets.touched().end());
    }
    if (options.record) {
      StepRecord& rec = record();
      rec.f1_term = f1;
      rec.f2_term = f2;
      rec.touched = targets.touched();
      rec.reappeared = targets.reappeared();
    }
    if (touched > 0 && options.stop_on_touch) {
      result.end = EndReason::reached;
      break;
    }
  }
  result.f1 = f1_sum / options.max_steps;
  result.f2 = f2_sum / options.max_steps;
  result.final_pose = world.pose();
  return result;
}

EpisodeResult run_episode(const mazes::Maze& maze, const RobotSpec& spec, const Pose& start,
                          controllers::Controller& controller, const EpisodeOptions& options) {
  World world(maze, spec);
  return run_episode(world, start, controller, options);
}

}  // namespace evonav::engine
