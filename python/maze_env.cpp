// MazeEnv: a Gymnasium-style environment over one episode stepper (without depending on gymnasium).
#include "python/convert.hpp"

#include "engine/world.hpp"
#include "io/random.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <numbers>

namespace evonav::python {

namespace {

// A Gymnasium-style environment (without depending on gymnasium): observation = the 16 sensor values, action =
// the two wheel speeds, reward = the step's F1 or F2 term / max_steps (so an episode's rewards sum to F1 or F2).
// The episode readings (budget, contact rule, F1 speed, target score) are a genome's recorded ones or SPEC's.
class MazeEnv {
 public:
  MazeEnv(mazes::Maze maze, engine::RobotSpec robot, engine::EpisodeOptions options, int start,
          const std::string& reward)
      : maze_(std::move(maze)), robot_(robot), start_(start), max_steps_(options.max_steps), f2_(reward == "f2") {
    if (reward != "f1" && reward != "f2")
      throw std::invalid_argument("reward '" + reward + "' is unknown (allowed: f1, f2)");
    start_of(maze_, start, py::none());  // a start the maze has
    world_ = std::make_unique<engine::World>(maze_, robot_);
    options.record = false;
    options.learn = false;
    stepper_ = std::make_unique<engine::EpisodeStepper>(*world_, options);
  }
  py::tuple reset(const py::object& seed, const py::object& options) {
    // Gymnasium's convention: reset(seed=s) picks the episode's noise stream, and a reset without a seed goes on to
    // the next stream of the last seed (0 until one is given).
    if (!seed.is_none() &&
        (!py::isinstance<py::int_>(seed) || py::isinstance<py::bool_>(seed) || seed.cast<py::int_>() < py::int_(0))) {
      throw std::invalid_argument(
          fmt::format("seed: expected None or a non-negative integer, got {}", py::repr(seed).cast<std::string>()));
    }
    if (!seed.is_none()) {
      seed_ = seed.cast<std::uint64_t>();
      episode_ = 0;
    } else if (started_) {
      ++episode_;
    }
    int start = start_;
    engine::Pose p = evolution::start_pose(maze_, start_);
    if (!options.is_none()) {
      if (!py::isinstance<py::dict>(options))
        throw std::invalid_argument("options: expected a dict (keys: pose, start)");
      const auto d = options.cast<py::dict>();
      for (const auto& [key, value] : d) {
        const auto k = py::str(key).cast<std::string>();
        if (k != "pose" && k != "start")
          throw std::invalid_argument("options: unknown key '" + k + "' (allowed: pose, start)");
      }
      if (d.contains("pose") && d.contains("start"))
        throw std::invalid_argument("options: give pose or start, not both");
      if (d.contains("pose")) {
        p = pose_from(d["pose"].cast<py::sequence>());
        start = 0;
      }
      if (d.contains("start")) {
        if (!py::isinstance<py::int_>(d["start"]) || py::isinstance<py::bool_>(d["start"])) {
          throw std::invalid_argument("options: start: expected a start index (int)");
        }
        start = d["start"].cast<int>();
        p = start_of(maze_, start, py::none());
      }
    }
    stepper_->reset(p, noise_seed(start));
    started_ = true;
    const auto& x = stepper_->sense();
    return py::make_tuple(vector_array(x.data(), x.size()), info());
  }
  py::tuple step(const py::array_t<double, py::array::c_style | py::array::forcecast>& action) {
    if (action.ndim() != 1 || action.shape(0) != 2) throw std::invalid_argument("action: expected 2 wheel speeds");
    if (!started_) throw std::runtime_error("step() before reset(): call reset() first");
    if (stepper_->done()) throw std::runtime_error("step() after the episode ended: call reset()");
    for (int i = 0; i < 2; ++i) {
      const double v = action.data()[i];
      if (!std::isfinite(v) || std::abs(v) > robot_.max_wheel) {
        throw std::invalid_argument(
            fmt::format("action[{}]: {} is out of range, allowed [{}, {}] rad/s (as evonav drive "
                        "--wheels)",
                        i, v, -robot_.max_wheel, robot_.max_wheel));
      }
    }
    const auto s = stepper_->advance(action.data()[0], action.data()[1]);
    const double reward = (f2_ ? s.f2_term : s.f1_term) / max_steps_;
    const bool terminated = s.done && s.end == engine::EndReason::collision;
    const bool truncated = s.done && !terminated;
    const auto& x = stepper_->sense();
    py::dict i = info();
    i["collided"] = s.collided;
    i["touched"] = s.touched;
    i["f1_term"] = s.f1_term;
    i["f2_term"] = s.f2_term;
    return py::make_tuple(vector_array(x.data(), x.size()), reward, terminated, truncated, i);
  }
  int max_steps() const { return max_steps_; }
  py::dict observation_space() const {
    py::dict d;
    d["shape"] = py::make_tuple(controllers::kInputs);
    d["low"] = 0.0;
    d["high"] = 1.0;
    d["dtype"] = "float64";
    return d;
  }
  py::dict action_space() const {
    py::dict d;
    d["shape"] = py::make_tuple(2);
    d["low"] = -robot_.max_wheel;
    d["high"] = robot_.max_wheel;
    d["dtype"] = "float64";
    return d;
  }

 private:
  // The noise stream of the episode: the first after reset(seed=s) is the one evaluate([g], maze, starts=[k],
  // seed=s) scores genome 0 from start k with (its stream ("noise", 0, 0), then ("scored", maze 0, k)); each reset
  // after it without a seed takes stream ("reset", n) of s for its n-th episode.
  std::uint64_t noise_seed(int start) const {
    if (episode_ == 0) {
      return io::stream_seed(io::stream_seed(seed_, "noise", 0, 0), "scored", 0, static_cast<std::uint64_t>(start));
    }
    return io::stream_seed(seed_, "reset", static_cast<std::uint64_t>(episode_));
  }
  py::dict info() const {
    py::dict d;
    const auto& p = world_->pose();
    d["pose"] = py::make_tuple(p.x, p.y, p.heading * 180.0 / std::numbers::pi);
    d["step"] = stepper_->steps();
    return d;
  }
  mazes::Maze maze_;
  engine::RobotSpec robot_;
  int start_, max_steps_;
  bool f2_;
  bool started_ = false;
  std::uint64_t seed_ = 0;
  long long episode_ = 0;  // episodes since the last seeded reset
  std::unique_ptr<engine::World> world_;
  std::unique_ptr<engine::EpisodeStepper> stepper_;
};

}  // namespace

void bind_maze_env(py::module_& m) {
  py::class_<MazeEnv>(m, "MazeEnv",
                      "A Gymnasium-style environment: reset(seed=None, options={'pose'|'start'}) -> "
                      "(obs, info), step(action) -> (obs, reward, terminated, truncated, info). "
                      "genome= takes its recorded robot and readings; an action outside +-max_wheel is "
                      "ValueError (not clipped). info: pose (x, y, heading_deg) and step; after step() "
                      "also collided, touched, f1_term, f2_term")
      .def(py::init([](const py::object& maze_obj, const py::object& robot, int start, const py::object& max_steps,
                       const std::string& reward, const py::object& genome) {
             const Genome* g = genome.is_none() ? nullptr : &genome.cast<const Genome&>();
             const Setting set = setting_of(g ? &g->g : nullptr, robot);
             const auto o = options_from(set.options, max_steps, py::none());
             return std::make_unique<MazeEnv>(maze_arg(maze_obj, set.robot), set.robot, o, start, reward);
           }),
           py::arg("maze"), py::arg("robot") = py::none(), py::arg("start") = 0, py::arg("max_steps") = py::none(),
           py::arg("reward") = "f2", py::arg("genome") = py::none())
      .def("reset", &MazeEnv::reset, py::arg("seed") = py::none(), py::arg("options") = py::none())
      .def("step", &MazeEnv::step, py::arg("action"))
      .def_property_readonly("max_steps", &MazeEnv::max_steps)
      .def_property_readonly("observation_space", &MazeEnv::observation_space)
      .def_property_readonly("action_space", &MazeEnv::action_space);
}

}  // namespace evonav::python
