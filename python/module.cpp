// The Python module `evonav`: mazes, robot sensing, genome files, controllers, episodes, batch evaluation and a
// Gymnasium-style environment, over the library layers (a front end beside tools/, no model logic here).
// Numbers cross as numpy arrays; every call that runs episodes releases the GIL. Bad input raises ValueError
// (io::InputError and std::invalid_argument) with the library's message, which names the file, field or value.
#include "controllers/kind.hpp"
#include "engine/episode.hpp"
#include "engine/sensors.hpp"
#include "engine/targets.hpp"
#include "engine/world.hpp"
#include "evolution/config_file.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome_file.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "mazes/maze.hpp"

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <fmt/format.h>

#include <memory>
#include <numbers>
#include <optional>

namespace py = pybind11;
using namespace evonav;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A Python dict/list/str/number as JSON (through the json module: the exact text Python would write).
nlohmann::json to_json_value(const py::object& o) {
  // allow_nan=False: a NaN or infinity is ValueError here ("Out of range float values are not JSON compliant").
  const auto text = py::module_::import("json").attr("dumps")(o, py::arg("allow_nan") = false).cast<std::string>();
  return io::parse_json(text, "Python value");
}

py::object from_json_value(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

py::array_t<double> matrix(const std::vector<std::vector<double>>& rows, std::size_t cols) {
  py::array_t<double> a({rows.size(), cols});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (std::size_t k = 0; k < cols; ++k) m(i, k) = rows[i][k];
  }
  return a;
}

py::array_t<double> vector_array(const double* begin, std::size_t n) {
  py::array_t<double> a(n);
  std::copy(begin, begin + n, a.mutable_data());
  return a;
}

struct Robot {
  engine::RobotSpec spec;
};

// A robot given as None (`fallback`), an evonav.Robot, a spec file's path or a dict of spec fields.
engine::RobotSpec robot_from(const py::object& spec, const engine::RobotSpec& fallback = {}) {
  if (spec.is_none()) return fallback;
  if (py::isinstance<Robot>(spec)) return spec.cast<const Robot&>().spec;
  if (py::isinstance<py::str>(spec)) return engine::load_robot_spec(spec.cast<std::string>());
  return engine::parse_robot_spec(to_json_value(spec), "robot spec");
}

// A number that must be finite; `what` names the argument.
double finite(const py::handle& v, const std::string& what) {
  const double x = v.cast<double>();
  if (!std::isfinite(x)) throw std::invalid_argument(fmt::format("{}: {} is not a finite number", what, x));
  return x;
}

engine::Pose pose_from(const py::sequence& p) {
  if (p.size() != 3) throw std::invalid_argument(fmt::format("pose: expected (x, y, heading_deg), got {} values", p.size()));
  const double x = finite(p[0], "pose x"), y = finite(p[1], "pose y"), h = finite(p[2], "pose heading_deg");
  if (!std::isfinite(h * kDeg)) {
    throw std::invalid_argument(fmt::format("pose heading_deg: {} is too large (allowed: |heading| < 1e300 degrees)", h));
  }
  return {x, y, h * kDeg};
}

controllers::Inputs inputs_from(const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 1 || a.shape(0) != controllers::kInputs) {
    throw std::invalid_argument(fmt::format("inputs: expected 16 values, got shape ({})", a.ndim() == 1 ? a.shape(0) : -1));
  }
  controllers::Inputs x{};
  std::copy(a.data(), a.data() + controllers::kInputs, x.begin());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) throw std::invalid_argument(fmt::format("inputs[{}]: {} is not a finite number", i, x[i]));
  }
  return x;
}

// The episode budget: the CLI's range (drive --steps); None takes `fallback` (a genome's recorded max_steps).
constexpr int kMaxSteps = 10'000'000;
int steps_from(const py::object& steps, int fallback) {
  if (steps.is_none()) return fallback;
  if (!py::isinstance<py::int_>(steps) || py::isinstance<py::bool_>(steps)) {
    throw std::invalid_argument(fmt::format("steps: expected an integer, got {}", py::repr(steps).cast<std::string>()));
  }
  const auto n = steps.cast<long long>();
  if (n < 1 || n > kMaxSteps) throw std::invalid_argument(fmt::format("steps = {}: allowed 1..{}", n, kMaxSteps));
  return static_cast<int>(n);
}

struct Genome {
  evolution::Genome g;
};

struct Controller {
  std::unique_ptr<controllers::Controller> c;
};

// The start pose: a start index of the maze, or an explicit pose (x, y, heading_deg).
engine::Pose start_of(const mazes::Maze& maze, int start, const py::object& pose) {
  if (!pose.is_none()) return pose_from(pose.cast<py::sequence>());
  if (start < 0 || start >= static_cast<int>(maze.starts.size())) {
    throw std::invalid_argument(fmt::format("start {}: the maze '{}' has starts 0..{}", start, maze.name, maze.starts.size() - 1));
  }
  return evolution::start_pose(maze, start);
}

// The world a genome runs in, as `evonav drive` and `test` choose it: the robot and episode readings the genome
// records (its `environment`), unless the caller gives a robot; without a record, SPEC's robot and readings.
struct Setting {
  engine::RobotSpec robot;
  engine::EpisodeOptions options;
};
Setting setting_of(const evolution::Genome* g, const py::object& robot) {
  const auto* env = g && g->environment ? &*g->environment : nullptr;
  Setting s;
  s.robot = robot_from(robot, env ? env->robot : engine::RobotSpec{});
  if (env) s.options = evolution::episode_options(*env);
  return s;
}

// `base` with the caller's steps and options (stop_on_touch, target_score, on_contact) over it.
engine::EpisodeOptions options_from(engine::EpisodeOptions o, const py::object& steps, const py::object& options) {
  o.max_steps = steps_from(steps, o.max_steps);
  if (!options.is_none()) {
    const auto j = to_json_value(options);
    const io::JsonFields f(j, "options");
    f.only({"stop_on_touch", "target_score", "on_contact"});
    o.stop_on_touch = f.boolean_or("stop_on_touch", o.stop_on_touch);
    o.target_score = f.number_or("target_score", o.target_score, 0.0, 1e9);
    try {
      o.on_contact = engine::on_contact_from_string(f.string_or("on_contact", engine::to_string(o.on_contact)));
    } catch (const std::invalid_argument& e) {
      f.fail("on_contact", e.what());
    }
  }
  return o;
}

// The trajectory as a numpy record array (step, x, y, heading (deg), wl, wr, f1_term, f2_term, event, class).
py::object trajectory_array(const std::vector<engine::StepRecord>& t) {
  const std::size_t n = t.size();
  py::array_t<long long> step(n), cls(n);
  py::array_t<double> x(n), y(n), h(n), wl(n), wr(n), f1(n), f2(n);
  py::list ev;
  for (std::size_t i = 0; i < n; ++i) {
    step.mutable_data()[i] = t[i].step;
    x.mutable_data()[i] = t[i].pose.x;
    y.mutable_data()[i] = t[i].pose.y;
    h.mutable_data()[i] = t[i].pose.heading * 180.0 / std::numbers::pi;
    wl.mutable_data()[i] = t[i].wheel_left;
    wr.mutable_data()[i] = t[i].wheel_right;
    f1.mutable_data()[i] = t[i].f1_term;
    f2.mutable_data()[i] = t[i].f2_term;
    cls.mutable_data()[i] = t[i].controller_class;
    ev.append(engine::event_text(t[i]));
  }
  auto np = py::module_::import("numpy");
  py::list cols;
  for (const py::object& c : {py::object(step), py::object(x), py::object(y), py::object(h), py::object(wl),
                              py::object(wr), py::object(f1), py::object(f2), np.attr("array")(ev, "U64"),
                              py::object(cls)}) {
    cols.append(c);
  }
  return np.attr("rec").attr("fromarrays")(cols, py::arg("names") = "step,x,y,heading,wl,wr,f1_term,f2_term,event,class");
}

struct EpisodeResult {
  engine::EpisodeResult r;
};

// A Gymnasium-style environment (without depending on gymnasium): observation = the 16 sensor values, action =
// the two wheel speeds, reward = the step's F1 or F2 term / max_steps (so an episode's rewards sum to F1 or F2).
// The episode readings (budget, contact rule, F1 speed, target score) are a genome's recorded ones or SPEC's.
class MazeEnv {
 public:
  MazeEnv(mazes::Maze maze, engine::RobotSpec robot, engine::EpisodeOptions options, int start, const std::string& reward)
      : maze_(std::move(maze)), robot_(robot), start_(start), max_steps_(options.max_steps), f2_(reward == "f2") {
    if (reward != "f1" && reward != "f2") throw std::invalid_argument("reward '" + reward + "' is unknown (allowed: f1, f2)");
    check_start(start);
    world_ = std::make_unique<engine::World>(maze_, robot_);
    options.record = false;
    options.learn = false;
    stepper_ = std::make_unique<engine::EpisodeStepper>(*world_, options);
  }
  py::tuple reset(const py::object& seed, const py::object& options) {
    // The environment draws no random numbers; a seed is accepted (Gymnasium passes one) if it is one.
    if (!seed.is_none() && (!py::isinstance<py::int_>(seed) || py::isinstance<py::bool_>(seed) || seed.cast<py::int_>() < py::int_(0))) {
      throw std::invalid_argument(fmt::format("seed: expected None or a non-negative integer, got {}",
                                              py::repr(seed).cast<std::string>()));
    }
    engine::Pose p = evolution::start_pose(maze_, start_);
    if (!options.is_none()) {
      if (!py::isinstance<py::dict>(options)) throw std::invalid_argument("options: expected a dict (keys: pose, start)");
      const auto d = options.cast<py::dict>();
      for (const auto& [key, value] : d) {
        const auto k = py::str(key).cast<std::string>();
        if (k != "pose" && k != "start") throw std::invalid_argument("options: unknown key '" + k + "' (allowed: pose, start)");
      }
      if (d.contains("pose") && d.contains("start")) throw std::invalid_argument("options: give pose or start, not both");
      if (d.contains("pose")) p = pose_from(d["pose"].cast<py::sequence>());
      if (d.contains("start")) {
        if (!py::isinstance<py::int_>(d["start"]) || py::isinstance<py::bool_>(d["start"])) {
          throw std::invalid_argument("options: start: expected a start index (int)");
        }
        const int k = d["start"].cast<int>();
        check_start(k);
        p = evolution::start_pose(maze_, k);
      }
    }
    stepper_->reset(p);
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
        throw std::invalid_argument(fmt::format("action[{}]: {} is out of range, allowed [{}, {}] rad/s (as evonav drive "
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
  py::dict info() const {
    py::dict d;
    const auto& p = world_->pose();
    d["pose"] = py::make_tuple(p.x, p.y, p.heading * 180.0 / std::numbers::pi);
    d["step"] = stepper_->steps();
    return d;
  }
  void check_start(int start) const {
    if (start < 0 || start >= static_cast<int>(maze_.starts.size())) {
      throw std::invalid_argument(fmt::format("start {}: the maze '{}' has starts 0..{}", start, maze_.name, maze_.starts.size() - 1));
    }
  }
  mazes::Maze maze_;
  engine::RobotSpec robot_;
  int start_, max_steps_;
  bool f2_;
  bool started_ = false;
  std::unique_ptr<engine::World> world_;
  std::unique_ptr<engine::EpisodeStepper> stepper_;
};

mazes::Maze maze_arg(const py::object& m, const engine::RobotSpec& robot) {
  if (py::isinstance<py::str>(m)) return mazes::load_maze(m.cast<std::string>(), robot.radius);
  return m.cast<mazes::Maze>();
}

}  // namespace

PYBIND11_MODULE(evonav, m) {
  m.doc() = "evonav: Khepera-like robots in Box2D mazes, counter-propagation and feed-forward neuro-controllers";
  m.attr("__version__") = EVONAV_VERSION;
  py::register_exception<io::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  engine::init_box2d();

  py::class_<mazes::Maze>(m, "Maze", "A maze: arena, walls, obstacles, targets and start poses (cm, degrees)")
      .def_static("load", [](const std::string& path) { return mazes::load_maze(path); }, py::arg("path"))
      .def_static("from_json", [](const std::string& text) {
        return mazes::parse_maze(io::parse_json(text, "maze JSON"), "maze JSON");
      }, py::arg("text"))
      .def_readonly("name", &mazes::Maze::name)
      .def_readonly("width", &mazes::Maze::width)
      .def_readonly("height", &mazes::Maze::height)
      .def_property_readonly("segments", [](const mazes::Maze& z) {
        std::vector<std::vector<double>> r;
        for (const auto& s : z.segments) r.push_back({s.a.x, s.a.y, s.b.x, s.b.y});
        return matrix(r, 4);
      })
      .def_property_readonly("boxes", [](const mazes::Maze& z) {
        std::vector<std::vector<double>> r;
        for (const auto& b : z.boxes) r.push_back({b.lo.x, b.lo.y, b.hi.x, b.hi.y});
        return matrix(r, 4);
      })
      .def_property_readonly("circles", [](const mazes::Maze& z) {
        std::vector<std::vector<double>> r;
        for (const auto& c : z.circles) r.push_back({c.centre.x, c.centre.y, c.radius});
        return matrix(r, 3);
      })
      .def_property_readonly("targets", [](const mazes::Maze& z) {
        std::vector<std::vector<double>> r;
        for (const auto& t : z.targets) r.push_back({t.x, t.y});
        return matrix(r, 2);
      })
      .def_property_readonly("starts", [](const mazes::Maze& z) {
        std::vector<std::vector<double>> r;
        for (const auto& s : z.starts) r.push_back({s.position.x, s.position.y, s.heading * 180.0 / std::numbers::pi});
        return matrix(r, 3);
      })
      .def("to_json", [](const mazes::Maze& z) { return mazes::to_json(z).dump(); });

  py::class_<Robot>(m, "Robot", "A robot spec (SPEC 2-3); default: the Khepera of the paper")
      .def(py::init([](const py::object& spec) { return Robot{robot_from(spec)}; }), py::arg("spec") = py::none())
      .def_property_readonly("spec", [](const Robot& r) { return from_json_value(engine::to_json(r.spec)); })
      .def("sense", [](const Robot& r, const mazes::Maze& maze, const py::sequence& pose, const std::vector<int>& consumed) {
        const controllers::Inputs x = engine::sense_at(maze, r.spec, pose_from(pose), consumed);
        py::dict d;
        d["ir"] = vector_array(x.data(), engine::kSensorPlaces);
        d["target"] = vector_array(x.data() + engine::kSensorPlaces, engine::kSensorPlaces);
        return d;
      }, py::arg("maze"), py::arg("pose"), py::arg("consumed") = std::vector<int>{});

  py::class_<Controller>(m, "Controller", "A controller built from a genome")
      .def("act", [](Controller& c, const py::array_t<double, py::array::c_style | py::array::forcecast>& inputs) {
        const auto w = c.c->act(inputs_from(inputs));
        py::dict d;
        const double wheels[2] = {w.left, w.right};
        d["wheels"] = vector_array(wheels, 2);
        d["winner"] = c.c->last_class() >= 0 ? py::object(py::int_(c.c->last_class())) : py::object(py::none());
        return d;
      }, py::arg("inputs"))
      .def("learn", [](Controller& c, const py::array_t<double, py::array::c_style | py::array::forcecast>& inputs, long long step) {
        if (step < 0 || step > 1'000'000'000) throw std::invalid_argument(fmt::format("step = {}: allowed 0..1000000000", step));
        c.c->learn(inputs_from(inputs), static_cast<int>(step));
      }, py::arg("inputs"), py::arg("step"));

  py::class_<Genome>(m, "Genome", "A genome file: controller kind, parameters, genes, objectives, origin")
      .def_static("load", [](const std::string& path) { return Genome{evolution::load_genome(path)}; }, py::arg("path"))
      .def_static("random", [](const std::string& kind, std::uint64_t seed, int neurons) {
        controllers::ControllerParams p;
        p.neurons = neurons;
        auto rng = evolution::stream(seed, "genome-random");  // the stream of `evonav genome random`
        return Genome{evolution::random_genome(kind, p, rng)};
      }, py::arg("kind"), py::arg("seed"), py::arg("neurons") = 9)
      .def("save", [](const Genome& g, const std::string& path) { evolution::save_genome(path, g.g); }, py::arg("path"))
      // A read-only copy: `g.genes[0] = x` raises; set genes whole with `g.genes = array`.
      .def_property("genes", [](const Genome& g) {
                      auto a = vector_array(g.g.genes.data(), g.g.genes.size());
                      a.attr("setflags")(py::arg("write") = false);
                      return a;
                    },
                    [](Genome& g, const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
                      evolution::Genome next = g.g;
                      next.genes.assign(a.data(), a.data() + a.size());
                      evolution::validate(next, "genes");
                      g.g = std::move(next);
                    },
                    "the genes, as a read-only copy; set them whole (g.genes = array), which checks count and bounds")
      .def_property_readonly("kind", [](const Genome& g) { return g.g.kind; })
      .def_property_readonly("params", [](const Genome& g) { return from_json_value(evolution::params_to_json(g.g.params)); })
      .def_property_readonly("objectives", [](const Genome& g) -> py::object {
        if (!g.g.objectives) return py::none();
        return py::make_tuple(g.g.objectives->f1, g.g.objectives->f2);
      })
      .def_property_readonly("origin", [](const Genome& g) -> py::object {
        if (!g.g.origin) return py::none();
        py::dict d;
        d["run"] = g.g.origin->run;
        d["case"] = g.g.origin->case_name;
        d["generation"] = g.g.origin->generation;
        d["seed"] = g.g.origin->seed;
        d["start"] = g.g.origin->start;
        return d;
      })
      .def("controller", [](const Genome& g) { return Controller{g.g.kind_ref().build(g.g.genes, g.g.params)}; })
      .def("to_json", [](const Genome& g) { return evolution::genome_text(g.g); });

  py::class_<EpisodeResult>(m, "EpisodeResult", "One episode: F1, F2, end reason, touched targets, trajectory")
      .def_property_readonly("f1", [](const EpisodeResult& e) { return e.r.f1; })
      .def_property_readonly("f2", [](const EpisodeResult& e) { return e.r.f2; })
      .def_property_readonly("steps", [](const EpisodeResult& e) { return e.r.steps; })
      .def_property_readonly("end", [](const EpisodeResult& e) { return engine::to_string(e.r.end); })
      .def_property_readonly("touched", [](const EpisodeResult& e) { return e.r.touched; })
      .def_property_readonly("first_touch_step", [](const EpisodeResult& e) { return e.r.first_touch_step; })
      .def_property_readonly("path_length", [](const EpisodeResult& e) { return e.r.path_length; })
      .def_property_readonly("class_steps", [](const EpisodeResult& e) { return e.r.class_steps; })
      .def_property_readonly("trajectory", [](const EpisodeResult& e) { return trajectory_array(e.r.trajectory); });

  m.def("run_episode", [](const py::object& maze_obj, const Genome& genome, int start, const py::object& pose,
                          const py::object& steps, bool learn, const py::object& robot, const py::object& options) {
    const Setting set = setting_of(&genome.g, robot);
    const auto maze = maze_arg(maze_obj, set.robot);
    const auto p = start_of(maze, start, pose);
    auto o = options_from(set.options, steps, options);
    o.record = true;
    o.learn = learn;
    o.learn_step_offset = evolution::learning_offset(genome.g.params, genome.g.learning_steps);
    EpisodeResult out;
    {
      py::gil_scoped_release release;
      auto c = genome.g.kind_ref().build(genome.g.genes, genome.g.params);
      out.r = engine::run_episode(maze, set.robot, p, *c, o);
    }
    return out;
  }, py::arg("maze"), py::arg("genome"), py::arg("start") = 0, py::arg("pose") = py::none(), py::arg("steps") = py::none(),
     py::arg("learn") = false, py::arg("robot") = py::none(), py::arg("options") = py::none(),
     "One episode of the genome's controller, as `evonav drive --genome` (learn=True runs it as Interact #a), under "
     "the robot and episode readings the genome records unless robot/options say otherwise; steps=None: the "
     "genome's recorded max_steps (SPEC's 200 without a record)");

  m.def("evaluate", [](const std::vector<Genome>& genomes, const py::object& maze_obj, const std::vector<int>& starts,
                       const py::object& steps, bool learn, int threads, const py::object& robot) {
    // One world for the batch: the genomes must record the same robot and readings, unless `robot` is given.
    const Setting set = setting_of(genomes.empty() ? nullptr : &genomes.front().g, robot);
    for (std::size_t i = 1; i < genomes.size(); ++i) {
      const Setting other = setting_of(&genomes[i].g, robot);
      const auto& a = set.options;
      const auto& b = other.options;
      if (engine::to_json(other.robot) != engine::to_json(set.robot) || a.max_steps != b.max_steps ||
          a.target_score != b.target_score || a.on_contact != b.on_contact || a.f1_speed != b.f1_speed) {
        throw std::invalid_argument(fmt::format("genomes[{}] records another robot or other episode readings than "
                                                "genomes[0]; evaluate them in separate calls",
                                                i));
      }
    }
    const auto maze = maze_arg(maze_obj, set.robot);
    if (starts.empty()) throw std::invalid_argument("starts: give at least one start index");
    for (int s : starts) start_of(maze, s, py::none());
    if (threads < 0 || threads > 1024) throw std::invalid_argument(fmt::format("threads = {}: allowed 0..1024", threads));
    const auto o = options_from(set.options, steps, py::none());
    py::array_t<double> out({genomes.size(), std::size_t{2}});
    std::vector<double> f(genomes.size() * 2);
    {
      py::gil_scoped_release release;
      const evolution::Evaluator ev(maze, set.robot, o);
      tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : threads);
      arena.execute([&] {
        // learn=True: Interact #a then #b from each start, as in evolution; learn=False: the frozen episodes only.
        tbb::parallel_for(std::size_t{0}, genomes.size(), [&](std::size_t i) {
          const auto& g = genomes[i].g;
          evolution::EvalRequest req{g.genes, starts, starts.front()};
          req.learn = learn;
          req.learning_steps = g.learning_steps;
          const auto e = ev.evaluate(g.kind_ref(), g.params, req);
          f[2 * i] = e.f1;
          f[2 * i + 1] = e.f2;
        });
      });
    }
    std::copy(f.begin(), f.end(), out.mutable_data());
    return out;
  }, py::arg("genomes"), py::arg("maze"), py::arg("starts") = std::vector<int>{0}, py::arg("steps") = py::none(),
     py::arg("learn") = true, py::arg("threads") = 0, py::arg("robot") = py::none(),
     "F1, F2 of each genome as an (n, 2) array: the mean over `starts`; learn=True runs Interact #a then #b for "
     "learning kinds, as evolution does. The genomes' recorded robot and readings apply (they must agree) unless "
     "robot= is given; steps=None: their recorded max_steps. The same bytes at any thread count.");

  py::class_<MazeEnv>(m, "MazeEnv", "A Gymnasium-style environment: reset(seed=None, options={'pose'|'start'}) -> "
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
      }), py::arg("maze"), py::arg("robot") = py::none(), py::arg("start") = 0, py::arg("max_steps") = py::none(),
          py::arg("reward") = "f2", py::arg("genome") = py::none())
      .def("reset", &MazeEnv::reset, py::arg("seed") = py::none(), py::arg("options") = py::none())
      .def("step", &MazeEnv::step, py::arg("action"))
      .def_property_readonly("max_steps", &MazeEnv::max_steps)
      .def_property_readonly("observation_space", &MazeEnv::observation_space)
      .def_property_readonly("action_space", &MazeEnv::action_space);
}
