// Mazes by the thousand from Python: the seeded families, the reachability and difficulty check and maze sets, the
// same functions as `evonav maze generate`, `maze check` and `maze set` (the same bytes: Maze.to_text is the file).
#include "mazes/cspace.hpp"
#include "mazes/generate.hpp"
#include "mazes/maze_set.hpp"
#include "python/convert.hpp"

#include <nlohmann/json.hpp>
#include <pybind11/stl.h>
#include <tbb/parallel_for.h>

namespace evonav::python {

namespace {

mazes::MazeParams params_of(const py::kwargs& kw) {
  mazes::MazeParams p;
  for (const auto& [k, v] : kw) p[k.cast<std::string>()] = v.cast<double>();
  return p;
}

void parallel(std::size_t n, const std::function<void(std::size_t)>& each) {
  tbb::parallel_for(std::size_t{0}, n, [&](std::size_t i) { each(i); });
}

py::object optional_json(bool has, const nlohmann::json& j) { return has ? from_json_value(j) : py::object(py::none()); }

}  // namespace

void add_maze_methods(py::class_<mazes::Maze>& maze) {
  maze.def(
          "check",
          [](const mazes::Maze& z, const py::object& robot, double turn_threshold_deg) {
            mazes::CheckOptions o;
            const auto spec = robot_from(robot);
            o.radius = spec.radius;
            o.touch_radius = spec.touch_radius;
            o.turn_threshold_deg = turn_threshold_deg;
            mazes::MazeCheck c;
            {
              py::gil_scoped_release free;
              c = mazes::check_maze(z, o);
            }
            return from_json_value(nlohmann::json::parse(mazes::check_json(z.name, c).dump()));
          },
          py::arg("robot") = py::none(), py::arg("turn_threshold_deg") = 20.0,
          "Reachability and difficulty for the robot disc: the fields of `evonav maze check --json`")
      .def("to_text", &mazes::maze_text, "The maze file's text, as `evonav maze generate` writes it")
      .def_property_readonly("generator",
                             [](const mazes::Maze& z) { return optional_json(z.generator.has_value(), mazes::to_json(z)["generator"]); })
      .def_property_readonly("measures",
                             [](const mazes::Maze& z) { return optional_json(z.measures.has_value(), mazes::to_json(z)["measures"]); });
}

void bind_maze_tools(py::module_& m) {
  m.def(
      "generate_maze",
      [](const std::string& family, std::uint64_t seed, const py::object& robot, const py::kwargs& params) {
        const auto p = params_of(params);
        const double radius = robot_from(robot).radius;
        py::gil_scoped_release free;
        return mazes::generate_maze(family, seed, p, radius).maze;
      },
      py::arg("family"), py::arg("seed"), py::arg("robot") = py::none(),
      "A seeded maze of a family (grid, rooms, pillars, corridors) with params as keywords, e.g. "
      "generate_maze('grid', 7, cell=15); the same bytes as `evonav maze generate`");
  m.def("maze_families", [] {
    py::list out;
    for (const auto& f : mazes::maze_families()) {
      py::dict params;
      for (const auto& p : f.params) {
        params[py::str(p.name)] = py::dict(py::arg("default") = p.fallback, py::arg("low") = p.lo,
                                           py::arg("high") = p.hi, py::arg("integer") = p.integer,
                                           py::arg("doc") = p.doc);
      }
      out.append(py::dict(py::arg("name") = f.name, py::arg("version") = f.version, py::arg("doc") = f.doc,
                          py::arg("params") = params));
    }
    return out;
  });
  py::class_<mazes::MazeSet>(m, "MazeSet", "A maze set file: named splits of generated mazes or maze files")
      .def_static("load", &mazes::load_maze_set, py::arg("path"))
      .def_readonly("name", &mazes::MazeSet::name)
      .def_readonly("splits", &mazes::MazeSet::split_names)
      .def(
          "labels",
          [](const mazes::MazeSet& s, const std::string& split) {
            std::vector<std::string> out;
            for (const auto& e : s.entries(split)) out.push_back(e.label());
            return out;
          },
          py::arg("split"))
      .def(
          "check_overlap",
          [](const mazes::MazeSet& s, const py::object& robot) {
            const double radius = robot_from(robot).radius;
            py::gil_scoped_release free;
            mazes::check_overlap(s, parallel, radius);
          },
          py::arg("robot") = py::none(), "Raises ValueError when a maze occurs in two splits")
      .def(
          "mazes",
          [](const mazes::MazeSet& s, const std::string& split, const py::object& robot) {
            const double radius = robot_from(robot).radius;
            const auto entries = s.entries(split);
            std::vector<mazes::Maze> out(entries.size());
            py::gil_scoped_release free;
            mazes::check_overlap(s, parallel, radius);
            parallel(entries.size(), [&](std::size_t i) { out[i] = mazes::make_entry(entries[i], radius); });
            return out;
          },
          py::arg("split"), py::arg("robot") = py::none(),
          "The mazes of a split (after the overlap check), as `evonav maze set --split` writes them");
}

}  // namespace evonav::python
