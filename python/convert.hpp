// What the Python module's bindings share: the wrapped types, and the conversions between Python values and the
// library's, each checking what crosses (finite numbers, ranges, the caller's robot or the genome's recorded one).
// Bad input throws std::invalid_argument or io::InputError, which the module raises as ValueError.
#pragma once

#include "controllers/kind.hpp"
#include "engine/episode.hpp"
#include "engine/robot.hpp"
#include "evolution/config.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome.hpp"
#include "mazes/maze.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace evonav::python {

namespace py = pybind11;

inline constexpr double kDeg = std::numbers::pi / 180.0;
// The episode budget's range, the CLI's (drive --steps).
inline constexpr int kMaxSteps = 10'000'000;

struct Robot {
  engine::RobotSpec spec;
};

struct Genome {
  evolution::Genome g;
};

struct Controller {
  std::unique_ptr<controllers::Controller> c;
};

struct EpisodeResult {
  engine::EpisodeResult r;
};

// The world a genome runs in, as `evonav drive` and `test` choose it: the robot and episode readings the genome
// records (its `environment`), unless the caller gives a robot; without a record, SPEC's robot and readings.
struct Setting {
  engine::RobotSpec robot;
  engine::EpisodeOptions options;
};
Setting setting_of(const evolution::Genome* g, const py::object& robot);

// A Python dict/list/str/number as JSON (through the json module: the exact text Python would write; a NaN or
// infinity is ValueError), and back.
nlohmann::json to_json_value(const py::object& o);
py::object from_json_value(const nlohmann::json& j);

py::array_t<double> matrix(const std::vector<std::vector<double>>& rows, std::size_t cols);
py::array_t<double> vector_array(const double* begin, std::size_t n);

// A robot given as None (`fallback`), an evonav.Robot, a spec file's path or a dict of spec fields.
engine::RobotSpec robot_from(const py::object& spec, const engine::RobotSpec& fallback = {});
// A maze given as an evonav.Maze or a file path.
mazes::Maze maze_arg(const py::object& m, const engine::RobotSpec& robot);

// A number that must be finite; `what` names the argument.
double finite(const py::handle& v, const std::string& what);
// (x, y, heading_deg), each finite.
engine::Pose pose_from(const py::sequence& p);
// 16 finite controller inputs.
controllers::Inputs inputs_from(const py::array_t<double, py::array::c_style | py::array::forcecast>& a);
// An episode budget in 1..kMaxSteps; None takes `fallback` (a genome's recorded max_steps).
int steps_from(const py::object& steps, int fallback);
// The start pose: a start index of the maze, or an explicit pose (x, y, heading_deg).
engine::Pose start_of(const mazes::Maze& maze, int start, const py::object& pose);
// `base` with the caller's steps and options (stop_on_touch, target_score, on_contact) over it.
engine::EpisodeOptions options_from(engine::EpisodeOptions base, const py::object& steps, const py::object& options);
// The trajectory as a numpy record array (step, x, y, heading (deg), wl, wr, f1_term, f2_term, event, class).
py::object trajectory_array(const std::vector<engine::StepRecord>& t);

// The bindings, one function per part of the module (module.cpp, maze_env.cpp).
void bind_maze(py::module_& m);
void bind_robot(py::module_& m);
void bind_controller(py::module_& m);
void bind_genome(py::module_& m);
void bind_episodes(py::module_& m);  // EpisodeResult, run_episode
void bind_outside(py::module_& m);   // gene_count, gene_bounds, Genome.from_genes, evaluate
void bind_search(py::module_& m);    // Search, evolve
void bind_imitate(py::module_& m);   // imitate

// The JSON of `config`: None (no fields), a dict of config fields or a config file's path, which `source` names.
nlohmann::json config_fields(const py::object& config, std::string& source);
// A run config for genomes of `kind` from `config`: None (the defaults), a dict of config fields or a config file's
// path. Without a maze in it a plain arena stands in, and *has_maze (when given) says so.
evolution::EvolutionConfig kind_config(const std::string& kind, const py::object& config, bool* has_maze = nullptr);
void bind_evaluate(py::module_& m);

// Every genome runs under `set` (the first genome's robot and readings, or `robot`): else std::invalid_argument.
void check_same_setting(const std::vector<Genome>& genomes, const Setting& set, const py::object& robot);
// (F1, F2) from a pair of finite numbers, or nothing from None.
std::optional<evolution::Objectives> objectives_arg(const py::object& v);
void bind_maze_env(py::module_& m);
void bind_maze_tools(py::module_& m);                  // generate_maze, maze_families, MazeSet
void add_maze_methods(py::class_<mazes::Maze>& maze);  // Maze.check, to_text, generator, measures

}  // namespace evonav::python
