// Conversions between Python values and the library's, with every number checked where it crosses.
#include "python/convert.hpp"

#include "evolution/config_file.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace evonav::python {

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

engine::RobotSpec robot_from(const py::object& spec, const engine::RobotSpec& fallback) {
  if (spec.is_none()) return fallback;
  if (py::isinstance<Robot>(spec)) return spec.cast<const Robot&>().spec;
  if (py::isinstance<py::str>(spec)) return engine::load_robot_spec(spec.cast<std::string>());
  return engine::parse_robot_spec(to_json_value(spec), "robot spec");
}

double finite(const py::handle& v, const std::string& what) {
  const double x = v.cast<double>();
  if (!std::isfinite(x)) throw std::invalid_argument(fmt::format("{}: {} is not a finite number", what, x));
  return x;
}

engine::Pose pose_from(const py::sequence& p) {
  if (p.size() != 3)
    throw std::invalid_argument(fmt::format("pose: expected (x, y, heading_deg), got {} values", p.size()));
  const double x = finite(p[0], "pose x"), y = finite(p[1], "pose y"), h = finite(p[2], "pose heading_deg");
  if (!std::isfinite(h * kDeg)) {
    throw std::invalid_argument(
        fmt::format("pose heading_deg: {} is too large (allowed: |heading| < 1e300 degrees)", h));
  }
  return {x, y, h * kDeg};
}

controllers::Inputs inputs_from(const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 1 || a.shape(0) != controllers::kInputs) {
    throw std::invalid_argument(
        fmt::format("inputs: expected 16 values, got shape ({})", a.ndim() == 1 ? a.shape(0) : -1));
  }
  controllers::Inputs x{};
  std::copy(a.data(), a.data() + controllers::kInputs, x.begin());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]))
      throw std::invalid_argument(fmt::format("inputs[{}]: {} is not a finite number", i, x[i]));
  }
  return x;
}

int steps_from(const py::object& steps, int fallback) {
  if (steps.is_none()) return fallback;
  if (!py::isinstance<py::int_>(steps) || py::isinstance<py::bool_>(steps)) {
    throw std::invalid_argument(fmt::format("steps: expected an integer, got {}", py::repr(steps).cast<std::string>()));
  }
  const auto n = steps.cast<long long>();
  if (n < 1 || n > kMaxSteps) throw std::invalid_argument(fmt::format("steps = {}: allowed 1..{}", n, kMaxSteps));
  return static_cast<int>(n);
}

engine::Pose start_of(const mazes::Maze& maze, int start, const py::object& pose) {
  if (!pose.is_none()) return pose_from(pose.cast<py::sequence>());
  if (start < 0 || start >= static_cast<int>(maze.starts.size())) {
    throw std::invalid_argument(
        fmt::format("start {}: the maze '{}' has starts 0..{}", start, maze.name, maze.starts.size() - 1));
  }
  return evolution::start_pose(maze, start);
}

Setting setting_of(const evolution::Genome* g, const py::object& robot) {
  const auto* env = g && g->environment ? &*g->environment : nullptr;
  Setting s;
  s.robot = robot_from(robot, env ? env->robot : engine::RobotSpec{});
  if (env) s.options = engine::EpisodeOptions(env->episode);
  return s;
}

engine::EpisodeOptions options_from(engine::EpisodeOptions o, const py::object& steps, const py::object& options) {
  o.max_steps = steps_from(steps, o.max_steps);
  if (!options.is_none()) {
    const auto j = to_json_value(options);
    const io::JsonFields f(j, "options");
    f.only({"stop_on_touch", "target_score", "on_contact"});
    o.stop_on_touch = f.boolean_or("stop_on_touch", o.stop_on_touch);
    o.target_score = f.number_or("target_score", o.target_score, 0.0, 1e9);
    o.on_contact = f.choice("on_contact", engine::kOnContactNames, o.on_contact);
  }
  return o;
}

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
  for (const py::object& c :
       {py::object(step), py::object(x), py::object(y), py::object(h), py::object(wl), py::object(wr), py::object(f1),
        py::object(f2), np.attr("array")(ev, "U64"), py::object(cls)}) {
    cols.append(c);
  }
  return np.attr("rec").attr("fromarrays")(cols,
                                           py::arg("names") = "step,x,y,heading,wl,wr,f1_term,f2_term,event,class");
}

mazes::Maze maze_arg(const py::object& m, const engine::RobotSpec& robot) {
  if (py::isinstance<py::str>(m)) return mazes::load_maze(m.cast<std::string>(), robot.radius);
  return m.cast<mazes::Maze>();
}

std::optional<evolution::Objectives> objectives_arg(const py::object& v) {
  if (v.is_none()) return std::nullopt;
  const auto pair = v.cast<std::vector<double>>();
  if (pair.size() != 2 || !std::isfinite(pair[0]) || !std::isfinite(pair[1])) {
    throw std::invalid_argument("objectives: give (F1, F2), two finite numbers, or None");
  }
  evolution::Objectives o;
  o.f1 = pair[0];
  o.f2 = pair[1];
  return o;
}

}  // namespace evonav::python
