// evonav.imitate: `evonav imitate` from Python (study/imitate.hpp), with the same arguments; it returns the rows of
// imitate.csv, the teacher's reach and the student genome, and writes no files.
#include "study/imitate.hpp"
#include "evolution/params_file.hpp"
#include "mazes/maze_list.hpp"
#include "python/convert.hpp"

#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

namespace evonav::python {

void bind_imitate(py::module_& m) {
  m.def(
      "imitate",
      [](const std::string& teacher, const std::string& kind, const std::string& maze_set, const py::object& params,
         int iterations, int steps, const std::string& fitter, int generations, int epochs, double learning_rate,
         std::uint64_t seed) {
        study::ImitateOptions o;
        study::set_teacher(o, teacher);
        o.kind = kind;
        o.params = evolution::params_from_json(params.is_none() ? nlohmann::json::object() : to_json_value(params),
                                               "imitate", "params");
        o.iterations = iterations;
        o.steps = steps;
        o.fit.fitter = fitter;
        o.fit.generations = generations;
        o.fit.epochs = epochs;
        o.fit.learning_rate = learning_rate;
        o.fit.seed = seed;
        study::check_options(o);
        const auto radius = o.teacher.environment ? o.teacher.environment->robot.radius : engine::RobotSpec{}.radius;
        study::ImitateResult r;
        {
          py::gil_scoped_release release;
          o.mazes = mazes::load_set_split(maze_set, radius, "maze_set").mazes;
          r = study::imitate(o);
        }
        py::list rows;
        for (const auto& row : r.rows) {
          py::dict d;
          d["iteration"] = row.iteration;
          d["data"] = row.data;
          d["train_loss"] = row.train_loss;
          d["held_out_loss"] = row.held_out_loss;
          d["reach"] = row.reach;
          rows.append(d);
        }
        py::dict out;
        out["rows"] = rows;
        out["teacher_reach"] = r.teacher_reach;
        out["student"] = Genome{r.student};
        return out;
      },
      py::arg("teacher"), py::arg("kind"), py::arg("maze_set"), py::arg("params") = py::none(),
      py::arg("iterations") = 4, py::arg("steps") = 500, py::arg("fitter") = "es", py::arg("generations") = 200,
      py::arg("epochs") = 100, py::arg("learning_rate") = 0.01, py::arg("seed") = 1,
      "Fit a student of `kind` to `teacher` (a genome file, FILE#K or baseline:NAME) by DAgger on the mazes of "
      "maze_set (SETFILE:SPLIT): {'rows': imitate.csv's rows, 'teacher_reach', 'student': the Genome}");
}

}  // namespace evonav::python
