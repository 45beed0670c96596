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

std::string to_string(OnContact v) { return v == OnContact::end ? "end" : "stop"; }

OnContact on_contact_from_string(const std::string& s) {
  if (s == "end") return OnContact::end;
  if (s == "stop") return OnContact::stop;
  throw std::invalid_argument("on_contact '" + s + "' is unknown (allowed: end, stop)");
}

ClusterStats cluster_stats(const EpisodeResult& r) {
  ClusterStats c;
  if (r.class_steps.empty()) return c;
  c.valid = true;
  c.classes = static_cast<int>(r.class_steps.size());
  int total = 0, top = 0;
  for (int n : r.class_steps) {
    total += n;
    top = std::max(top, n);
  }
  for (int n : r.class_steps) {
    c.used += n > 0;
    c.used_5pct += n > 0 && 20 * n >= total;  // at least 5% of the steps
  }
  c.dead = c.classes - c.used;
  c.top_share = total > 0 ? static_cast<double>(top) / total : 0.0;
  c.quantisation_error = r.quantisation_error;
  return c;
}

EpisodeResult run_episode(World& world, const Pose& start, controllers::Controller& controller,
                          const EpisodeOptions& options) {
  if (options.max_steps < 1) throw std::invalid_argument("max_steps = " + std::to_string(options.max_steps) + " must be >= 1");
  const RobotSpec& spec = world.spec();
  const SensorArray sensors(spec);
  TargetField targets(world.maze().targets, spec.touch_radius);  // A5, A27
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
  double f1_sum = 0.0, f2_sum = 0.0, distance_sum = 0.0;
  const int classes = controller.classes();
  result.class_steps.assign(static_cast<std::size_t>(classes), 0);
  controllers::Inputs x{};
  for (int j = 0; j < options.max_steps; ++j) {
    sensors.read(world, targets, x);
    const controllers::Wheels w = controller.act(x);
    if (classes > 0) {
      const int c = controller.last_class();
      if (c >= 0 && c < classes) ++result.class_steps[static_cast<std::size_t>(c)];
      distance_sum += controller.last_distance();
    }
    if (options.learn) controller.learn(x, options.learn_step_offset + j);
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
      ++result.contacts;
      if (options.on_contact == OnContact::stop) {  // A29: stay, count the step, go on
        world.put_back(before);
        if (options.record) record().collided = true;
        continue;
      }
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
  if (classes > 0 && result.steps > 0) result.quantisation_error = distance_sum / result.steps;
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
