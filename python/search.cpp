// evonav's search algorithms from Python: evonav.Search drives one (openai_es, cmaes, xnes, novelty, map_elites) by
// ask and tell over a kind's genes, with the caller's own evaluation (evonav.evaluate, or any other), and
// evonav.evolve runs a whole run into a folder as `evonav evolve` does (any algorithm, its checkpoints, resume).
#include "evolution/config_file.hpp"
#include "evolution/run.hpp"
#include "evolution/search/search.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "python/convert.hpp"

#include <fmt/format.h>

#include <atomic>

namespace evonav::python {

namespace {

class Search {
 public:
  Search(const std::string& algorithm, const std::string& kind, const py::object& config) {
    config_ = kind_config(kind, config);
    config_.algorithm = algorithm;
    if (config_.mode == evolution::Mode::moop) config_.mode = evolution::Mode::soop_f2;  // one fitness, told
    const auto& factory = evolution::SearchRegistry::instance().get(algorithm);
    factory.check(config_.search, config_.population, config_.mode == evolution::Mode::moop, "config");
    const auto& k = controllers::KindRegistry::instance().get(kind);
    bounds_ = k.bounds(config_.params);
    initial_ = k.initial_bounds(config_.params);
    genes_ = bounds_.size();
    search_ = made();
  }

  py::array_t<double> ask() {
    asked_ = search_->ask(generation_ + 1);
    return matrix(asked_, genes_);
  }

  void tell(const py::array_t<double, py::array::c_style | py::array::forcecast>& fitness,
            const py::object& behaviour) {
    if (asked_.empty()) throw std::invalid_argument("tell: call ask() first");
    if (fitness.ndim() != 1 || static_cast<std::size_t>(fitness.shape(0)) != asked_.size()) {
      throw std::invalid_argument(fmt::format("fitness: expected {} values, one per asked row", asked_.size()));
    }
    std::vector<double> f;
    for (py::ssize_t i = 0; i < fitness.shape(0); ++i) f.push_back(finite(py::float_(fitness.at(i)), "fitness"));
    std::vector<std::vector<double>> b(asked_.size());
    if (!behaviour.is_none()) {
      const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(behaviour);
      if (!a || a.ndim() != 2 || static_cast<std::size_t>(a.shape(0)) != asked_.size()) {
        throw std::invalid_argument(
            fmt::format("behaviour: expected a 2-D array with {} rows, one per asked row", asked_.size()));
      }
      for (py::ssize_t i = 0; i < a.shape(0); ++i) {
        for (py::ssize_t d = 0; d < a.shape(1); ++d) b[static_cast<std::size_t>(i)].push_back(finite(py::float_(a.at(i, d)), "behaviour"));
      }
    } else if (config_.algorithm == "novelty" || config_.algorithm == "map_elites") {
      throw std::invalid_argument(fmt::format("behaviour: {} needs a descriptor per asked row", config_.algorithm));
    }
    search_->tell(f, b);
    asked_.clear();
    ++generation_;
  }

  std::string state() const { return search_->state().dump(); }
  // Into a new instance, which replaces the search only when the whole state was read: a refused state leaves the
  // search as it was.
  void restore(const std::string& text) {
    auto fresh = made();
    fresh->restore(io::parse_json(text, "state"));
    search_ = std::move(fresh);
    asked_.clear();
  }
  int generation() const { return generation_; }
  void set_generation(int g) {
    if (g < 0) throw std::invalid_argument("generation: expected 0 or more");
    generation_ = g;
  }

 private:
  evolution::EvolutionConfig config_;
  std::unique_ptr<evolution::SearchAlgorithm> search_;
  std::vector<std::vector<double>> asked_;
  std::vector<controllers::GeneBounds> bounds_, initial_;
  // A new instance of the algorithm, as the constructor first made it.
  std::unique_ptr<evolution::SearchAlgorithm> made() const {
    return evolution::SearchRegistry::instance()
        .get(config_.algorithm)
        .make(evolution::search_setup(config_, bounds_, initial_));
  }
  std::size_t genes_ = 0;
  int generation_ = 0;
};

}  // namespace

void bind_search(py::module_& m) {
  py::class_<Search>(m, "Search",
                     "One of evonav's search algorithms by ask and tell over a kind's genes (larger fitness better)")
      .def(py::init<const std::string&, const std::string&, const py::object&>(), py::arg("algorithm"),
           py::arg("kind") = "ffnc", py::arg("config") = py::none())
      .def("ask", &Search::ask, "The next generation's genes, one row per member, within the kind's bounds")
      .def("tell", &Search::tell, py::arg("fitness"), py::arg("behaviour") = py::none(),
           "The fitness of each asked row (and, for novelty and map_elites, its behaviour descriptor)")
      .def("state", &Search::state, "The algorithm's state as JSON text (what a run's checkpoint keeps)")
      .def("restore", &Search::restore, py::arg("state"))
      .def_property("generation", &Search::generation, &Search::set_generation,
                    "Generations told so far (the next ask draws generation + 1's streams)");
  m.def(
      "evolve",
      [](const std::string& out, const py::object& config, bool resume) {
        evolution::EvolutionConfig c;
        if (!resume || !config.is_none()) {
          std::string source;
          const auto j = config_fields(config, source);
          c = evolution::config_from_json(j, source);
        }
        if (resume && !config.is_none() && evolution::has_run(out)) {
          // As the command line: a resume continues the run's own config, and another one is refused, not ignored.
          const auto given = evolution::to_json(c), stored = evolution::to_json(evolution::load_run_config(out));
          if (given != stored) {
            throw io::InputError(fmt::format(
                "{}: holds a run of other settings than the config given ({}); resume it with resume=True and no "
                "config, or choose another out",
                out, io::differing_fields(given, stored)));
          }
        }
        std::atomic<bool> interrupted{false};
        evolution::RunHooks hooks;
        hooks.should_stop = [&] {  // Ctrl-C stops after a finished generation, which the folder keeps
          py::gil_scoped_acquire gil;
          if (PyErr_CheckSignals() != 0) interrupted = true;
          return interrupted.load();
        };
        bool complete = false;
        {
          py::gil_scoped_release release;
          complete = resume ? evolution::resume_run(out, hooks) : evolution::start_run(out, c, hooks);
        }
        if (interrupted) throw py::error_already_set();
        return complete;
      },
      py::arg("out"), py::arg("config") = py::none(), py::arg("resume") = false,
      "Runs `evonav evolve` into folder `out` from a config (a dict of config fields or a config file), or resumes "
      "it; True when the run is complete. Ctrl-C stops after a finished generation (resume=True continues).");
}

}  // namespace evonav::python
