#include "engine/episode.hpp"

#include "engine/objectives.hpp"
#include "engine/sensors.hpp"
#include "engine/targets.hpp"
#include "engine/world.hpp"
#include "io/random.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace evonav::engine {

EpisodeOptions::EpisodeOptions(const EpisodeReadings& readings) : EpisodeReadings(readings) {
  for (const auto& name : objectives) {
    if (name != "f1" && name != "f2") extra.push_back(&ObjectiveRegistry::instance().get(name));
  }
}

std::string event_text(const StepRecord& r) {
  std::string e;
  const auto add = [&e](const std::string& s) { e += e.empty() ? s : "|" + s; };
  for (int t : r.touched) add("touch:" + std::to_string(t));
  if (r.reappeared) add("reappear");
  if (r.collided) add("collision");
  return e;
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

struct EpisodeStepper::Parts {
  SensorArray sensors;
  TargetField targets;
  double speed_scale;
  io::Rng noise{0};
};

namespace {

// Sensor noise of one step on the readings x (RobotSpec's noise fields): Gaussian on each value, clipped to [0, 1];
// an IR sensor that drops out reads 0.
void add_sensor_noise(const RobotSpec& spec, io::Rng& rng, controllers::Inputs& x) {
  for (int k = 0; k < 2 * kSensorPlaces; ++k) {
    const double sd = k < kSensorPlaces ? spec.ir_noise_sd : spec.target_noise_sd;
    // min and max rather than clamp: the same value, without a branch that most IR readings (0, in the open)
    // would mispredict half the time.
    if (sd > 0.0) x[k] = std::min(std::max(x[k] + sd * rng.normal(), 0.0), 1.0);
    if (k < kSensorPlaces && spec.ir_dropout > 0.0 && rng.uniform() < spec.ir_dropout) x[k] = 0.0;
  }
}

}  // namespace

EpisodeStepper::EpisodeStepper(World& world, const EpisodeOptions& options)
    : world_(world),
      options_(options),
      parts_(std::make_unique<Parts>(Parts{SensorArray(world.spec()),
                                           TargetField(world.maze().targets, world.spec().touch_radius),
                                           1.0 / (2.0 * world.spec().max_wheel)})) {  // A5, A27
  if (options.max_steps < 1)
    throw std::invalid_argument("max_steps = " + std::to_string(options.max_steps) + " must be >= 1");
  for (const Objective* o : options.extra) {
    geodesic_ = geodesic_ || o->needs_geodesic();
    running_max_.push_back(o->running_max() ? 1 : 0);
  }
}

double EpisodeStepper::nearest_geodesic(mazes::Vec2 centre) const {
  const auto& field = world_.distance_field();
  double best = mazes::DistanceField::kInfinity;
  for (int t = 0; t < parts_->targets.size(); ++t) {
    if (parts_->targets.present(t)) best = std::min(best, field.distance(t, centre));
  }
  return best;
}

EpisodeStepper::~EpisodeStepper() = default;

const TargetField& EpisodeStepper::targets() const { return parts_->targets; }

void EpisodeStepper::reset(const Pose& start) {
  world_.place(start);
  parts_->targets.reset();
  extra_sums_.assign(options_.extra.size(), 0.0);
  if (geodesic_) start_geodesic_ = nearest_geodesic(start.position());
  wheel_left_ = wheel_right_ = 0.0;
  steps_ = 0;
  done_ = false;
  parts_->noise = io::Rng(options_.noise_seed);
}

void EpisodeStepper::reset(const Pose& start, std::uint64_t noise_seed) {
  options_.noise_seed = noise_seed;
  reset(start);
}

const controllers::Inputs& EpisodeStepper::sense() {
  parts_->sensors.read(world_, parts_->targets, x_);
  if (world_.spec().sensor_noise()) add_sensor_noise(world_.spec(), parts_->noise, x_);
  return x_;
}

EpisodeStepper::Step EpisodeStepper::advance(double wheel_left, double wheel_right) {
  const RobotSpec& spec = world_.spec();
  Step s;
  s.wheel_left = std::clamp(wheel_left, -spec.max_wheel, spec.max_wheel);
  s.wheel_right = std::clamp(wheel_right, -spec.max_wheel, spec.max_wheel);
  if (spec.motor == MotorModel::ramp) {  // A30: each wheel moves towards its command by at most max_change
    const double m = spec.motor_max_change;
    s.wheel_left = wheel_left_ + std::clamp(s.wheel_left - wheel_left_, -m, m);
    s.wheel_right = wheel_right_ + std::clamp(s.wheel_right - wheel_right_, -m, m);
  }
  // The ramp follows the commands; motor noise perturbs the speeds the wheels turn at in this step (what moves the
  // robot and what F1 scores).
  const double ramp_left = s.wheel_left, ramp_right = s.wheel_right;
  if (spec.wheel_noise_sd > 0.0) {
    auto& rng = parts_->noise;
    s.wheel_left =
        std::clamp(s.wheel_left * (1.0 + spec.wheel_noise_sd * rng.normal()), -spec.max_wheel, spec.max_wheel);
    s.wheel_right =
        std::clamp(s.wheel_right * (1.0 + spec.wheel_noise_sd * rng.normal()), -spec.max_wheel, spec.max_wheel);
  }
  const double wl = s.wheel_left, wr = s.wheel_right;
  const Pose before = world_.pose();
  s.collided = world_.step(wl, wr);
  ++steps_;
  wheel_left_ = ramp_left;
  wheel_right_ = ramp_right;
  if (s.collided) {
    if (options_.on_contact == OnContact::stop) {  // A29: stay, count the step, go on
      world_.put_back(before);
      wheel_left_ = wheel_right_ = 0.0;  // blocked: the wheels stand
    } else {
      s.moved = mazes::distance(before.position(), world_.pose().position());
      s.end = EndReason::collision;
      s.done = done_ = true;
      return s;
    }
  } else {
    auto& targets = parts_->targets;
    s.moved = std::abs(spec.wheel_radius * (wl + wr) / 2.0) * spec.dt;
    StepView view;
    view.wheel_left = wl;
    view.wheel_right = wr;
    view.speed_scale = parts_->speed_scale;
    view.ir_max = *std::max_element(x_.begin(), x_.begin() + kSensorPlaces);
    view.moved = s.moved;
    view.robot = &spec;
    view.options = &options_;
    s.f1_term = f1_term(view);
    s.touched = view.touched = targets.update(world_.pose().position());
    if (s.touched == 0) view.nearest_target = targets.nearest_distance_after_update();
    s.f2_term = f2_term(view);
    view.step = steps_;
    if (geodesic_) {
      view.geodesic = s.touched > 0 ? 0.0 : nearest_geodesic(world_.pose().position());
      view.start_geodesic = start_geodesic_;
    }
    for (std::size_t k = 0; k < options_.extra.size(); ++k) {
      const double term = options_.extra[k]->step(view);
      extra_sums_[k] = running_max_[k] ? std::max(extra_sums_[k], term) : extra_sums_[k] + term;
    }
    if (s.touched > 0 && options_.stop_on_touch) {
      s.end = EndReason::reached;
      s.done = done_ = true;
      return s;
    }
  }
  if (steps_ >= options_.max_steps) s.done = done_ = true;  // end = budget
  return s;
}

EpisodeResult run_episode(World& world, const Pose& start, controllers::Controller& controller,
                          const EpisodeOptions& options) {
  EpisodeStepper stepper(world, options);
  stepper.reset(start);
  controller.begin_episode(options.learn);

  EpisodeResult result;
  result.start = world.pose();
  if (options.record) {
    // Reserved for a typical episode, not the budget: a budget of 10^8 steps must not claim gigabytes up front.
    result.trajectory.reserve(static_cast<std::size_t>(std::min(options.max_steps, 4096)) + 1);
    StepRecord first;
    first.pose = result.start;
    result.trajectory.push_back(first);
  }
  double f1_sum = 0.0, f2_sum = 0.0, distance_sum = 0.0, last_f2 = -1.0;
  const int classes = controller.classes();
  result.class_steps.assign(static_cast<std::size_t>(classes), 0);
  while (!stepper.done()) {
    const int j = stepper.steps();
    const controllers::Inputs& x = stepper.sense();
    const controllers::Wheels w = controller.act(x);
    if (options.conduct)  // only for the descriptor that needs it: the loop is the hottest path of the project
      result.near_wall_steps += *std::max_element(x.begin(), x.begin() + 8) >= kNearWallReading ? 1 : 0;
    if (classes > 0) {
      const int c = controller.last_class();
      if (c >= 0 && c < classes) ++result.class_steps[static_cast<std::size_t>(c)];
      distance_sum += controller.last_distance();
    }
    if (options.learn) controller.learn(x, options.learn_step_offset + j);
    const auto s = stepper.advance(w.left, w.right);
    result.steps = stepper.steps();
    result.contacts += s.collided ? 1 : 0;
    result.path_length += s.moved;
    f1_sum += s.f1_term;
    f2_sum += s.f2_term;
    if (options.conduct) {
      result.closing_steps += last_f2 >= 0.0 && s.f2_term > last_f2 ? 1 : 0;
      last_f2 = s.f2_term;
    }
    if (s.touched > 0) {
      if (result.first_touch_step < 0) result.first_touch_step = result.steps;
      const auto& t = stepper.targets().touched();
      result.touched.insert(result.touched.end(), t.begin(), t.end());
    }
    if (options.inputs) options.inputs->push_back(x);
    if (options.record) {  // only when recording: the loop is the hottest path of the project
      StepRecord& rec = result.trajectory.emplace_back();
      rec.step = result.steps;
      rec.pose = world.pose();
      rec.wheel_left = s.wheel_left;
      rec.wheel_right = s.wheel_right;
      rec.controller_class = controller.last_class();
      rec.inputs = x;
      rec.collided = s.collided;
      rec.f1_term = s.f1_term;
      rec.f2_term = s.f2_term;
      if (!s.collided) {
        rec.touched = stepper.targets().touched();
        rec.reappeared = stepper.targets().reappeared();
      }
    }
    if (s.done) result.end = s.end;
  }
  if (classes > 0 && result.steps > 0) result.quantisation_error = distance_sum / result.steps;
  result.f1 = f1_sum / options.max_steps;
  result.f2 = f2_sum / options.max_steps;
  result.final_pose = world.pose();
  for (std::size_t k = 0; k < options.extra.size(); ++k) {
    result.extra.emplace_back(options.extra[k]->name(),
                              options.extra[k]->value(stepper.extra_sums()[k], result.steps, options));
  }
  return result;
}

EpisodeResult run_episode(const mazes::Maze& maze, const RobotSpec& spec, const Pose& start,
                          controllers::Controller& controller, const EpisodeOptions& options) {
  World world(maze, spec);
  return run_episode(world, start, controller, options);
}

}  // namespace evonav::engine
