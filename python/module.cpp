// The Python module `evonav`: mazes, robot sensing, genome files, controllers, episodes, batch evaluation and a
// Gymnasium-style environment (maze_env.cpp), over the library layers (a front end beside tools/, no model logic
// here). Numbers cross as numpy arrays, checked in convert.cpp; every call that runs episodes releases the GIL. Bad
// input raises ValueError (io::InputError and std::invalid_argument) with the library's message, which names the
// file, field or value.
#include "python/convert.hpp"

#include "engine/sensors.hpp"
#include "engine/world.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/random.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <map>
#include <memory>
#include <numbers>
#include <optional>

namespace evonav::python {

void bind_maze(py::module_& m) {
  py::class_<mazes::Maze> maze(m, "Maze", "A maze: arena, walls, obstacles, targets and start poses (cm, degrees)");
  maze.def_static(
          "load", [](const std::string& path) { return mazes::load_maze(path); }, py::arg("path"))
      .def_static(
          "from_json",
          [](const std::string& text) { return mazes::parse_maze(io::parse_json(text, "maze JSON"), "maze JSON"); },
          py::arg("text"))
      .def_readonly("name", &mazes::Maze::name)
      .def_readonly("width", &mazes::Maze::width)
      .def_readonly("height", &mazes::Maze::height)
      .def_property_readonly("segments",
                             [](const mazes::Maze& z) {
                               std::vector<std::vector<double>> r;
                               for (const auto& s : z.segments) r.push_back({s.a.x, s.a.y, s.b.x, s.b.y});
                               return matrix(r, 4);
                             })
      .def_property_readonly("boxes",
                             [](const mazes::Maze& z) {
                               std::vector<std::vector<double>> r;
                               for (const auto& b : z.boxes) r.push_back({b.lo.x, b.lo.y, b.hi.x, b.hi.y});
                               return matrix(r, 4);
                             })
      .def_property_readonly("circles",
                             [](const mazes::Maze& z) {
                               std::vector<std::vector<double>> r;
                               for (const auto& c : z.circles) r.push_back({c.centre.x, c.centre.y, c.radius});
                               return matrix(r, 3);
                             })
      .def_property_readonly("targets",
                             [](const mazes::Maze& z) {
                               std::vector<std::vector<double>> r;
                               for (const auto& t : z.targets) r.push_back({t.x, t.y});
                               return matrix(r, 2);
                             })
      .def_property_readonly("starts",
                             [](const mazes::Maze& z) {
                               std::vector<std::vector<double>> r;
                               for (const auto& s : z.starts)
                                 r.push_back({s.position.x, s.position.y, s.heading * 180.0 / std::numbers::pi});
                               return matrix(r, 3);
                             })
      .def("to_json", [](const mazes::Maze& z) { return mazes::to_json(z).dump(); });
  add_maze_methods(maze);
}

void bind_robot(py::module_& m) {
  py::class_<Robot>(m, "Robot", "A robot spec (SPEC 2-3); default: the Khepera of the paper")
      .def(py::init([](const py::object& spec) { return Robot{robot_from(spec)}; }), py::arg("spec") = py::none())
      .def_property_readonly("spec", [](const Robot& r) { return from_json_value(engine::to_json(r.spec)); })
      .def(
          "sense",
          [](const Robot& r, const mazes::Maze& maze, const py::sequence& pose, const std::vector<int>& consumed) {
            const controllers::Inputs x = engine::sense_at(maze, r.spec, pose_from(pose), consumed);
            py::dict d;
            d["ir"] = vector_array(x.data(), engine::kSensorPlaces);
            d["target"] = vector_array(x.data() + engine::kSensorPlaces, engine::kSensorPlaces);
            return d;
          },
          py::arg("maze"), py::arg("pose"), py::arg("consumed") = std::vector<int>{});
}

void bind_controller(py::module_& m) {
  py::class_<Controller>(m, "Controller", "A controller built from a genome")
      .def(
          "act",
          [](Controller& c, const py::array_t<double, py::array::c_style | py::array::forcecast>& inputs) {
            const auto w = c.c->act(inputs_from(inputs));
            py::dict d;
            const double wheels[2] = {w.left, w.right};
            d["wheels"] = vector_array(wheels, 2);
            d["winner"] = c.c->last_class() >= 0 ? py::object(py::int_(c.c->last_class())) : py::object(py::none());
            return d;
          },
          py::arg("inputs"))
      .def(
          "learn",
          [](Controller& c, const py::array_t<double, py::array::c_style | py::array::forcecast>& inputs,
             long long step) {
            if (step < 0 || step > 1'000'000'000)
              throw std::invalid_argument(fmt::format("step = {}: allowed 0..1000000000", step));
            c.c->learn(inputs_from(inputs), static_cast<int>(step));
          },
          py::arg("inputs"), py::arg("step"));
}

void bind_genome(py::module_& m) {
  py::class_<Genome>(m, "Genome", "A genome file: controller kind, parameters, genes, objectives, origin")
      .def_static(
          "load", [](const std::string& path) { return Genome{evolution::load_genome(path)}; }, py::arg("path"))
      .def_static(
          "random",
          [](const std::string& kind, std::uint64_t seed, int neurons) {
            controllers::ControllerParams p;
            p.neurons = neurons;
            auto rng = evolution::stream(seed, "genome-random");  // the stream of `evonav genome random`
            return Genome{evolution::random_genome(kind, p, rng)};
          },
          py::arg("kind"), py::arg("seed"), py::arg("neurons") = 9)
      .def(
          "save", [](const Genome& g, const std::string& path) { evolution::save_genome(path, g.g); }, py::arg("path"))
      // A read-only copy: `g.genes[0] = x` raises; set genes whole with `g.genes = array`.
      .def_property(
          "genes",
          [](const Genome& g) {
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
      .def_property_readonly("params",
                             [](const Genome& g) { return from_json_value(evolution::params_to_json(g.g.params)); })
      .def_property(
          "objectives",
          [](const Genome& g) -> py::object {
            if (!g.g.objectives) return py::none();
            return py::make_tuple(g.g.objectives->f1, g.g.objectives->f2);
          },
          [](Genome& g, const py::object& v) { g.g.objectives = objectives_arg(v); },
          "(F1, F2) as evaluated, or None; set it (e.g. from evaluate) so that save() records it")
      .def_property_readonly("origin",
                             [](const Genome& g) -> py::object {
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
}

void bind_episode_result(py::module_& m) {
  py::class_<EpisodeResult>(m, "EpisodeResult", "One episode: F1, F2, end reason, touched targets, trajectory")
      .def_property_readonly("f1", [](const EpisodeResult& e) { return e.r.f1; })
      .def_property_readonly("f2", [](const EpisodeResult& e) { return e.r.f2; })
      .def_property_readonly("steps", [](const EpisodeResult& e) { return e.r.steps; })
      .def_property_readonly("end", [](const EpisodeResult& e) { return engine::to_string(e.r.end); })
      .def_property_readonly("touched", [](const EpisodeResult& e) { return e.r.touched; })
      .def_property_readonly("first_touch_step", [](const EpisodeResult& e) { return e.r.first_touch_step; })
      .def_property_readonly("path_length", [](const EpisodeResult& e) { return e.r.path_length; })
      .def_property_readonly("class_steps", [](const EpisodeResult& e) { return e.r.class_steps; })
      .def_property_readonly("trajectory", [](const EpisodeResult& e) { return trajectory_array(e.r.trajectory); })
      .def_property_readonly(
          "objectives",
          [](const EpisodeResult& e) {
            std::map<std::string, double> out{{"f1", e.r.f1}, {"f2", e.r.f2}};
            for (const auto& [name, v] : e.r.extra) out[name] = v;
            return out;
          },
          "F1, F2 and the objectives besides them that the genome's run named, by name");
}

// One world for a batch: every genome must record the robot and readings of the first, unless `robot` is given.
void check_same_setting(const std::vector<Genome>& genomes, const Setting& set, const py::object& robot) {
  for (std::size_t i = 1; i < genomes.size(); ++i) {
    const Setting other = setting_of(&genomes[i].g, robot);
    const engine::EpisodeReadings& a = set.options;
    const engine::EpisodeReadings& b = other.options;
    if (engine::to_json(other.robot) != engine::to_json(set.robot) || a != b) {
      throw std::invalid_argument(
          fmt::format("genomes[{}] records another robot or other episode readings than "
                      "genomes[0]; evaluate them in separate calls",
                      i));
    }
  }
}

void bind_episodes(py::module_& m) {
  bind_episode_result(m);
  m.def(
      "run_episode",
      [](const py::object& maze_obj, const Genome& genome, int start, const py::object& pose, const py::object& steps,
         bool learn, const py::object& robot, const py::object& options) {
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
      },
      py::arg("maze"), py::arg("genome"), py::arg("start") = 0, py::arg("pose") = py::none(),
      py::arg("steps") = py::none(), py::arg("learn") = false, py::arg("robot") = py::none(),
      py::arg("options") = py::none(),
      "One episode of the genome's controller, as `evonav drive --genome` (learn=True runs it as Interact #a), under "
      "the robot and episode readings the genome records unless robot/options say otherwise; steps=None: the "
      "genome's recorded max_steps (SPEC's 200 without a record)");
}

}  // namespace evonav::python

PYBIND11_MODULE(evonav, m) {
  using namespace evonav;
  using namespace evonav::python;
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

  bind_maze(m);
  bind_robot(m);
  bind_controller(m);
  bind_genome(m);
  bind_episodes(m);
  bind_outside(m);
  bind_search(m);
  bind_imitate(m);
  bind_maze_env(m);
  bind_maze_tools(m);
}
