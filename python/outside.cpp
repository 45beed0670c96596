// The module's API for optimisers outside evonav (DEAP, pagmo, CMA-ES scripts): the gene layout of a kind under a
// config, genomes made from genes, and batch evaluation of genomes or of a 2-D array of genes, with per-genome or
// shared starts and, for learning kinds, the genes after learning (a Lamarckian CPNC evolved from outside).
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/random.hpp"
#include "mazes/maze.hpp"
#include "python/convert.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <limits>
#include <optional>

namespace evonav::python {

namespace {

// A run config's controller parameters and the environment its genomes would record. `config`: None (the paper's
// defaults), a dict of config fields (as `evonav config defaults` prints) or the path of a config file. Without a
// maze in it, the environment records no training maze and no config hash (there is no run to name).
struct KindSetting {
  controllers::ControllerParams params;
  evolution::Environment environment;
};

}  // namespace

nlohmann::json config_fields(const py::object& config, std::string& source) {
  source = "config";
  if (py::isinstance<py::str>(config)) {
    source = config.cast<std::string>();
    return io::read_json_file(source);
  }
  return config.is_none() ? nlohmann::json::object() : to_json_value(config);
}

evolution::EvolutionConfig kind_config(const std::string& kind, const py::object& config, bool* has_maze_out) {
  std::string source;
  nlohmann::json j = config_fields(config, source);
  if (!j.is_object()) throw io::InputError(fmt::format("{}: expected a JSON object of config fields", source));
  if (j.contains("controller") && j["controller"] != kind) {
    throw io::InputError(fmt::format("{}: controller '{}' but kind '{}'", source, j["controller"].dump(), kind));
  }
  j["controller"] = kind;
  const bool has_maze = j.contains("maze") || j.contains("maze_file") || j.contains("training_mazes");
  if (!has_maze) {
    // The config's reader checks a maze too: a plain arena stands in, and is not recorded.
    mazes::Maze m;
    m.name = "none";
    m.width = 100;
    m.height = 60;
    m.targets = {{80, 30}};
    m.starts = {{{20, 30}, 0.0}};
    j["maze"] = mazes::to_json(m);
  }
  if (has_maze_out) *has_maze_out = has_maze;
  return evolution::config_from_json(j, source);
}

namespace {

KindSetting kind_setting(const std::string& kind, const py::object& config) {
  bool has_maze = false;
  const auto c = kind_config(kind, config, &has_maze);
  KindSetting s{c.params, evolution::environment_of(c)};
  if (!has_maze) s.environment.training_maze.clear(), s.environment.config_hash.clear();
  return s;
}

evolution::Genome genome_of(const std::string& kind, const KindSetting& s, const double* genes, std::size_t n) {
  evolution::Genome g;
  g.kind = kind;
  g.params = s.params;
  g.genes.assign(genes, genes + n);
  g.environment = s.environment;
  return g;
}

// The genomes of `evaluate`: a list of Genome objects, or an (n, genes) array of `kind` under `config`.
std::vector<evolution::Genome> genomes_arg(const py::object& genomes, const py::object& kind,
                                           const py::object& config) {
  std::vector<evolution::Genome> out;
  if (py::isinstance<py::array>(genomes)) {
    if (kind.is_none())
      throw std::invalid_argument("genomes as an array: give kind= (and config= unless the defaults)");
    const auto k = kind.cast<std::string>();
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(genomes);
    if (!a || a.ndim() != 2) throw std::invalid_argument("genomes: an array must be 2-D, one genome per row");
    const auto s = kind_setting(k, config);
    for (py::ssize_t i = 0; i < a.shape(0); ++i) {
      out.push_back(genome_of(k, s, a.data(i, 0), static_cast<std::size_t>(a.shape(1))));
      evolution::validate(out.back(), fmt::format("genomes[{}]", i));
    }
    return out;
  }
  if (!kind.is_none() || !config.is_none()) {
    throw std::invalid_argument("kind= and config= go with genomes as an array; Genome objects carry their own");
  }
  for (const auto& g : genomes) out.push_back(g.cast<Genome>().g);
  return out;
}

// starts: one list for every genome, or one list per genome.
std::vector<std::vector<int>> starts_arg(const py::object& starts, std::size_t n) {
  const auto list = starts.cast<py::list>();
  if (list.size() == 0) throw std::invalid_argument("starts: give at least one start index");
  if (!py::isinstance<py::list>(list[0]) && !py::isinstance<py::tuple>(list[0])) {
    return std::vector<std::vector<int>>(n, starts.cast<std::vector<int>>());
  }
  if (list.size() != n) {
    throw std::invalid_argument(
        fmt::format("starts: {} lists for {} genomes (give one per genome, or one list)", list.size(), n));
  }
  auto per = starts.cast<std::vector<std::vector<int>>>();
  for (std::size_t i = 0; i < per.size(); ++i) {
    if (per[i].empty()) throw std::invalid_argument(fmt::format("starts[{}]: give at least one start index", i));
  }
  return per;
}

std::vector<mazes::Maze> mazes_arg(const py::object& maze_obj, const engine::RobotSpec& robot) {
  std::vector<mazes::Maze> list;
  if (py::isinstance<py::list>(maze_obj) || py::isinstance<py::tuple>(maze_obj)) {
    for (const auto& m : maze_obj) list.push_back(maze_arg(py::reinterpret_borrow<py::object>(m), robot));
    if (list.empty()) throw std::invalid_argument("maze: give a maze, or a non-empty list of mazes");
  } else {
    list.push_back(maze_arg(maze_obj, robot));
  }
  return list;
}

}  // namespace

void bind_outside(py::module_& m) {
  m.def(
      "gene_count",
      [](const std::string& kind, const py::object& config) {
        const auto s = kind_setting(kind, config);
        return controllers::KindRegistry::instance().get(kind).gene_count(s.params);
      },
      py::arg("kind"), py::arg("config") = py::none(),
      "How many genes a genome of `kind` has under `config` (None, a dict of config fields, or a config file)");
  m.def(
      "gene_bounds",
      [](const std::string& kind, const py::object& config) {
        const auto s = kind_setting(kind, config);
        std::vector<std::vector<double>> rows;
        for (const auto& b : controllers::KindRegistry::instance().get(kind).bounds(s.params))
          rows.push_back({b.lo, b.hi});
        return matrix(rows, 2);
      },
      py::arg("kind"), py::arg("config") = py::none(),
      "The genes' bounds as an (n, 2) array of [low, high], in the kind's gene layout (docs/controllers.md)");
  m.def(
      "baseline_genes",
      [](const std::string& kind) {
        const auto genes = controllers::KindRegistry::instance().get(kind).default_genes({});
        if (genes.empty()) throw std::invalid_argument(kind + " is not a baseline (it has no built-in genes)");
        return vector_array(genes.data(), genes.size());
      },
      py::arg("kind"),
      "A baseline's built-in genes (wall_follow, bug), as `evonav test --baseline` uses them; "
      "Genome.from_genes(kind, baseline_genes(kind)) is the baseline as a genome");
  py::type::of<Genome>().attr("from_genes") = py::staticmethod(py::cpp_function(
      [](const std::string& kind, const py::array_t<double, py::array::c_style | py::array::forcecast>& genes,
         const py::object& config, const py::object& environment, const py::object& objectives,
         const py::object& origin) {
        if (genes.ndim() != 1) throw std::invalid_argument("genes: a 1-D array");
        auto s = kind_setting(kind, config);
        if (!environment.is_none()) {
          const auto j = to_json_value(environment);
          s.environment = evolution::environment_from_json(io::JsonFields(j, "environment"), "environment");
        }
        Genome g{genome_of(kind, s, genes.data(), static_cast<std::size_t>(genes.size()))};
        evolution::validate(g.g, "genes");
        g.g.objectives = objectives_arg(objectives);
        if (!origin.is_none()) {
          const auto j = to_json_value(origin);
          const io::JsonFields f(j, "origin");
          f.only({"run", "case", "generation", "seed", "start"});
          evolution::Origin o;
          o.run = f.string_or("run", "");
          o.case_name = f.string_or("case", "");
          o.generation = static_cast<int>(f.integer_or("generation", -1, -1, 1'000'000'000));
          o.seed = static_cast<std::uint64_t>(f.integer_or("seed", 0, 0, std::numeric_limits<long long>::max()));
          o.start = static_cast<int>(f.integer_or("start", -1, -1, 1'000'000));
          g.g.origin = o;
        }
        return g;
      },
      py::arg("kind"), py::arg("genes"), py::arg("config") = py::none(), py::arg("environment") = py::none(),
      py::arg("objectives") = py::none(), py::arg("origin") = py::none(),
      "A genome of `kind` from its genes (checked against the gene layout and bounds), under `config` (None, a dict "
      "of config fields, or a config file): its parameters, and the robot and episode readings it records. "
      "environment= (a genome file's \"environment\" object) replaces those; objectives=(F1, F2) and origin= (run, "
      "case, generation, seed, start) are recorded by save()."));
  bind_evaluate(m);
}

void bind_evaluate(py::module_& m) {
  m.def(
      "evaluate",
      [](const py::object& genomes_obj, const py::object& maze_obj, const py::object& starts_obj,
         const py::object& steps, bool learn, int threads, const py::object& robot, const std::string& aggregate,
         std::uint64_t seed, const py::object& kind, const py::object& config, bool return_learnt) -> py::object {
        std::vector<Genome> genomes;
        for (auto& g : genomes_arg(genomes_obj, kind, config)) genomes.push_back(Genome{std::move(g)});
        const Setting set = setting_of(genomes.empty() ? nullptr : &genomes.front().g, robot);
        check_same_setting(genomes, set, robot);
        const auto maze_list = mazes_arg(maze_obj, set.robot);
        const auto starts = starts_arg(starts_obj, genomes.size());
        for (const auto& maze : maze_list) {
          for (const auto& list : starts) {
            for (int s : list) start_of(maze, s, py::none());
          }
        }
        if (threads < 0 || threads > 1024)
          throw std::invalid_argument(fmt::format("threads = {}: allowed 0..1024", threads));
        const auto how = io::value_of(evolution::kAggregateNames, aggregate, "aggregate");
        const auto o = options_from(set.options, steps, py::none());
        std::vector<double> f(genomes.size() * 2);
        std::vector<std::vector<double>> learnt(return_learnt ? genomes.size() : 0);
        {
          py::gil_scoped_release release;
          const evolution::Evaluator ev(maze_list, set.robot, o, how);
          tbb::task_arena arena(threads == 0 ? tbb::task_arena::automatic : threads);
          arena.execute([&] {
            // learn=True: Interact #a then #b from each start, as in evolution; learn=False: the frozen episodes only.
            tbb::parallel_for(std::size_t{0}, genomes.size(), [&](std::size_t i) {
              const auto& g = genomes[i].g;
              evolution::EvalRequest req{g.genes, starts[i], starts[i].front()};
              req.learn = learn;
              req.learning_steps = g.learning_steps;
              if (maze_list.size() > 1) {
                for (std::size_t mz = 0; mz < maze_list.size(); ++mz) {
                  for (int s : starts[i]) {
                    req.episodes.push_back({static_cast<int>(mz), s, evolution::start_pose(maze_list[mz], s)});
                  }
                }
              }
              if (set.robot.noisy()) req.noise_seed = io::stream_seed(seed, "noise", 0, i);
              auto e = ev.evaluate(g.kind_ref(), g.params, req);
              f[2 * i] = e.f1;
              f[2 * i + 1] = e.f2;
              if (return_learnt) learnt[i] = std::move(e.genes);
            });
          });
        }
        py::array_t<double> out({genomes.size(), std::size_t{2}});
        std::copy(f.begin(), f.end(), out.mutable_data());
        if (!return_learnt) return out;
        const std::size_t n = learnt.empty() ? 0 : learnt.front().size();
        for (const auto& row : learnt) {
          if (row.size() != n) throw std::invalid_argument("return_learnt: the genomes have different gene counts");
        }
        return py::make_tuple(out, matrix(learnt, n));
      },
      py::arg("genomes"), py::arg("maze"), py::arg("starts") = std::vector<int>{0}, py::arg("steps") = py::none(),
      py::arg("learn") = true, py::arg("threads") = 0, py::arg("robot") = py::none(), py::arg("aggregate") = "mean",
      py::arg("seed") = 0, py::arg("kind") = py::none(), py::arg("config") = py::none(),
      py::arg("return_learnt") = false,
      "F1, F2 of each genome as an (n, 2) array: the mean over its starts; learn=True runs Interact #a then #b for "
      "learning kinds, as evolution does. `genomes`: a list of Genome objects, or an (n, genes) array of genes of "
      "`kind` under `config` (None, a dict of config fields, or a config file). `starts`: one list for all, or one "
      "list per genome (the first is the genome's own start, whose learnt weights a Lamarckian kind keeps). "
      "return_learnt=True returns (F, G): G the (n, genes) genes after evaluation (after learning, for a Lamarckian "
      "kind). `maze` may be a list of mazes: each maze's value is the mean over its starts, then `aggregate` ('mean' "
      "or 'min') over the mazes, as a run's training_mazes. With a noisy robot, genome i draws from stream_seed(seed, "
      "'noise', 0, i). The genomes' recorded robot and readings apply (they must agree) unless robot= is given; "
      "steps=None: their recorded max_steps. The same bytes at any thread count.");
}

}  // namespace evonav::python
