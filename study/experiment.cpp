#include "study/experiment.hpp"

#include "evolution/config_file.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/run.hpp"
#include "evolution/search/nsga2.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/number.hpp"
#include "mazes/maze_list.hpp"
#include "mazes/maze_set.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <tbb/parallel_for.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <set>

namespace evonav::study {

using namespace evolution;

namespace fs = std::filesystem;
using io::InputError;

std::string run_dir(const std::string& out, const std::string& group, int i) {
  return (fs::path(out) / group / fmt::format("run-{:02}", i)).string();
}

nlohmann::json to_json(const ExperimentConfig& c) {
  nlohmann::json j;
  j["preset"] = c.preset;
  j["runs"] = c.runs;
  j["controllers"] = c.controllers;
  std::vector<std::string> modes, amodes;
  for (Mode m : c.modes) modes.push_back(to_string(m));
  for (Mode m : c.adaptation_modes) amodes.push_back(to_string(m));
  j["modes"] = modes;
  j["seed"] = c.seed;
  j["run"] = evolution::to_json(c.run);
  j["testing_maze_file"] = c.testing_maze_file;
  if (!c.testing_maze.name.empty()) j["testing_maze"] = mazes::to_json(c.testing_maze);
  if (!c.suite_set.empty()) j["suite_set"] = c.suite_set;
  if (!c.suite_files.empty()) {
    j["suite_files"] = c.suite_files;
    j["suite"] = nlohmann::json::array();
    for (const auto& m : c.suite) j["suite"].push_back(mazes::to_json(m));
  }
  if (!c.test_sets.empty()) j["test_sets"] = c.test_sets;  // only then: other experiments keep their bytes
  if (!c.baselines.empty()) j["baselines"] = c.baselines;
  if (!c.initial_genomes.empty()) j["initial_genomes"] = c.initial_genomes;  // only then, as test_sets
  j["test_steps"] = c.test_steps;
  j["test_learn"] = to_string(c.test_learn);
  j["adaptation_runs"] = c.adaptation_runs;
  j["adaptation_controller"] = c.adaptation_controller;
  j["adaptation_modes"] = amodes;
  return j;
}

namespace {

// The suite: suite_files (their mazes embedded under "suite", or loaded) or a set split (suite_set).
void read_suite(const io::JsonFields& f, const std::string& file,
                const std::function<std::vector<std::string>(const char*)>& strings, ExperimentConfig& c) {
  if (f.has("suite_set") && f.has("suite_files") && !f.has("suite"))
    f.fail("suite_set", "give suite_set or suite_files, not both");
  if (f.has("suite_files")) {
    c.suite_files = strings("suite_files");
    for (std::size_t i = 0; i < c.suite_files.size(); ++i) {
      if (c.suite_files[i].empty())
        f.fail("suite_files", fmt::format("entry {} is an empty path (expected a maze file)", i));
    }
    c.suite.clear();
    if (f.has("suite")) {
      const auto& arr = f.require("suite");
      if (!arr.is_array() || arr.size() != c.suite_files.size()) {
        f.fail("suite", fmt::format("expected an array of {} mazes, one per suite_files entry", c.suite_files.size()));
      }
      for (std::size_t i = 0; i < arr.size(); ++i) {
        c.suite.push_back(mazes::parse_maze(arr[i], fmt::format("{}: suite[{}]", file, i), c.run.robot.radius));
      }
    } else {
      for (const auto& m : c.suite_files) c.suite.push_back(mazes::load_maze(m, c.run.robot.radius));
    }
  }
  if (f.has("suite_set") && !f.has("suite")) {
    c.suite_set = f.string("suite_set");
    auto set = load_set_split(c.suite_set, c.run.robot.radius, f.field("suite_set"));
    c.suite_files = std::move(set.labels);
    c.suite = std::move(set.mazes);
  } else if (f.has("suite_set")) {
    c.suite_set = f.string("suite_set");  // its mazes are embedded
  }
}

// "initial_genomes": {"KIND": "FILE" or "FILE#K"}, each file found beside the experiment file as its maze files are,
// and kept absolute, so that experiment.json's record resolves from any folder the experiment is continued in. Each
// kind must be one the experiment trains (c.controllers is read first).
void read_initial_genomes(const io::JsonFields& f, const std::string& file, ExperimentConfig& c) {
  const auto o = f.object("initial_genomes");
  c.initial_genomes.clear();
  for (const auto& item : o.json().items()) {
    const auto& kind = item.key();
    if (std::find(c.controllers.begin(), c.controllers.end(), kind) == c.controllers.end())
      f.fail("initial_genomes",
             fmt::format("'{}' is not among the controllers ({})", kind, fmt::join(c.controllers, ", ")));
    const auto spec = o.path(kind);
    const auto hash = spec.rfind('#');
    const auto member = hash == std::string::npos ? std::string() : spec.substr(hash);
    c.initial_genomes[kind] = fs::absolute(mazes::resolve_path(spec.substr(0, hash), file)).string() + member;
  }
}

}  // namespace

ExperimentConfig experiment_from_json(const nlohmann::json& j, const std::string& file, ExperimentConfig c) {
  const io::JsonFields f(j, file);
  f.only({"preset", "runs", "controllers", "modes", "seed", "run", "testing_maze_file", "testing_maze", "suite_files",
          "suite", "suite_set", "test_steps", "test_learn", "adaptation_runs", "adaptation_controller",
          "adaptation_modes", "test_sets", "baselines", "initial_genomes", "comment"});
  c.preset = f.string_or("preset", c.preset);
  c.runs = static_cast<int>(f.integer_or("runs", c.runs, 1, 10000));
  const auto strings = [&](const char* key) {
    std::vector<std::string> out;
    const auto& v = f.require(key);
    if (!v.is_array()) f.fail(key, "expected an array of strings");
    for (const auto& e : v) {
      if (!e.is_string()) f.fail(key, "expected an array of strings");
      out.push_back(e.get<std::string>());
    }
    return out;
  };
  const auto modes = [&](const char* key) {
    std::vector<Mode> out;
    for (const auto& s : strings(key)) {
      const auto m = io::find_value(kModeNames, s);
      if (!m) f.fail(key, io::unknown_name(kModeNames, s));
      out.push_back(*m);
    }
    return out;
  };
  if (f.has("controllers")) c.controllers = strings("controllers");
  if (f.has("modes")) c.modes = modes("modes");
  if (f.has("adaptation_modes")) c.adaptation_modes = modes("adaptation_modes");
  c.seed = f.unsigned_or("seed", c.seed);
  if (f.has("run")) {
    nlohmann::json merged = evolution::to_json(c.run);
    merged.erase("maze");
    // A fresh run's maze_file names a generated maze (its first source's first seed), made again, not read.
    if (!c.run.fresh_mazes.empty()) merged.erase("maze_file");
    merged.update(f.object("run").json());
    // Each case sets its own mode, so the run block is read as the first case's (an algorithm of one objective
    // refuses moop), and keeps the mode it was written with, so that experiment.json keeps its bytes.
    const auto written = merged.value("mode", std::string());
    if (!c.modes.empty()) merged["mode"] = to_string(c.modes.front());
    c.run = evolution::config_from_json(merged, file + ": run");
    if (!written.empty()) c.run.mode = evolution::mode_from_string(written);
  }
  c.testing_maze_file = f.has("testing_maze") ? f.string_or("testing_maze_file", c.testing_maze_file)
                                              : f.path_or("testing_maze_file", c.testing_maze_file);
  if (f.has("testing_maze")) {
    c.testing_maze = mazes::parse_maze(f.require("testing_maze"), file + ": testing_maze", c.run.robot.radius);
  } else if (c.testing_maze.name.empty() || f.has("testing_maze_file")) {
    c.testing_maze = mazes::load_maze(c.testing_maze_file, c.run.robot.radius);
  }
  read_suite(f, file, strings, c);
  if (f.has("test_sets")) c.test_sets = strings("test_sets");
  if (f.has("baselines")) c.baselines = strings("baselines");
  c.test_steps = static_cast<int>(f.integer_or("test_steps", c.test_steps, 1, 1000000));
  c.test_learn = f.choice("test_learn", kTestLearnNames, c.test_learn);
  c.adaptation_runs = static_cast<int>(f.integer_or("adaptation_runs", c.adaptation_runs, 0, 10000));
  c.adaptation_controller = f.string_or("adaptation_controller", c.adaptation_controller);
  for (const auto& k : c.controllers) {
    if (!controllers::KindRegistry::instance().find(k))
      f.fail("controllers", fmt::format("unknown controller kind '{}'", k));
  }
  if (f.has("initial_genomes")) read_initial_genomes(f, file, c);
  return c;
}

namespace {

template <class T, class Name>
void refuse_repeats(const std::vector<T>& values, Name name, const std::string& where, const char* field) {
  std::set<std::string> seen;
  for (const auto& v : values) {
    if (!seen.insert(name(v)).second) {
      throw InputError(fmt::format("{}: {}: '{}' is listed twice (each may appear once)", where, field, name(v)));
    }
  }
}

}  // namespace

void validate(const ExperimentConfig& c, const std::string& where) {
  const auto self = [](const std::string& s) { return s; };
  const auto mode = [](Mode m) { return to_string(m); };
  if (c.controllers.empty())
    throw InputError(fmt::format("{}: controllers: expected at least one controller kind", where));
  if (c.modes.empty()) throw InputError(fmt::format("{}: modes: expected at least one mode", where));
  refuse_repeats(c.controllers, self, where, "controllers");
  refuse_repeats(c.modes, mode, where, "modes");
  refuse_repeats(c.adaptation_modes, mode, where, "adaptation_modes");
  refuse_repeats(c.test_sets, self, where, "test_sets");
  refuse_repeats(c.baselines, self, where, "baselines");
  for (const auto& b : c.baselines) evolution::baseline_genome(b, fmt::format("{}: baselines: {}", where, b));
  for (const auto& spec : c.test_sets) mazes::load_split_hashes(spec, c.run.robot.radius, where + ": test_sets");
  if (c.adaptation_runs == 0) return;
  const auto listed = [&](const std::string& k) {
    return std::find(c.controllers.begin(), c.controllers.end(), k) != c.controllers.end();
  };
  if (!listed(c.adaptation_controller)) {
    throw InputError(
        fmt::format("{}: adaptation_controller: '{}' is not among the trained controllers ({}); the "
                    "adaptation study starts from its training populations (or set adaptation_runs 0)",
                    where, c.adaptation_controller, fmt::join(c.controllers, ", ")));
  }
  for (Mode m : c.adaptation_modes) {
    if (std::find(c.modes.begin(), c.modes.end(), m) == c.modes.end()) {
      throw InputError(
          fmt::format("{}: adaptation_modes: '{}' is not among the trained modes; the adaptation study "
                      "starts from the training populations of {} (or set adaptation_runs 0)",
                      where, to_string(m), case_name(c.adaptation_controller, m)));
    }
  }
}

std::vector<RunRef> training_runs(const ExperimentConfig& c, const std::string& out) {
  std::vector<RunRef> refs;
  for (const auto& k : c.controllers) {
    // The kind's template: its controller, the params it reads and its warm start (read once, for all its runs).
    EvolutionConfig kind_run = c.run;
    kind_run.controller = k;
    if (const auto* kind = controllers::KindRegistry::instance().find(k))
      kind_run.params = kind->used_params(c.run.params);
    if (const auto it = c.initial_genomes.find(k); it != c.initial_genomes.end())
      kind_run = evolution::config_from_json({{"initial_genome", it->second}}, "initial_genomes." + k, kind_run);
    for (Mode m : c.modes) {
      const std::string name = case_name(k, m);
      for (int i = 1; i <= c.runs; ++i) {
        RunRef r{name, i, run_dir((fs::path(out) / "runs").string(), name, i), kind_run};
        r.config.mode = m;
        r.config.seed = stream_seed(c.seed, name, static_cast<std::uint64_t>(i));
        r.config.name = fmt::format("{}/run-{:02}", name, i);
        refs.push_back(std::move(r));
      }
    }
  }
  return refs;
}

namespace {

// The pre-trained initial population of the adaptation study: the pooled final populations of a training case,
// cut down (or filled up) to one population by NSGA-II survival on that case's selection objectives (SPEC 7).
std::vector<std::vector<double>> pretrained(const ExperimentConfig& c, const std::string& out, Mode m) {
  std::vector<Genome> pool;
  for (int i = 1; i <= c.runs; ++i) {
    for (auto& g : read_genomes(run_dir((fs::path(out) / "runs").string(), case_name(c.adaptation_controller, m), i) +
                                "/population.json")) {
      pool.push_back(std::move(g));
    }
  }
  std::vector<Objs> objs;
  for (const auto& g : pool) {
    objs.push_back(selection_objectives(m, g.objectives->f1, g.objectives->f2));
  }
  const int n = std::min<int>(c.run.population, static_cast<int>(pool.size()));
  std::vector<std::vector<double>> genes;
  for (int i : survive(objs, n).index) genes.push_back(pool[i].genes);
  for (std::size_t i = 0; genes.size() < static_cast<std::size_t>(c.run.population); ++i) genes.push_back(genes[i]);
  return genes;
}

// The seed of adaptation run i of `name` (MODE-INIT); runs.csv lists it before the runs exist.
std::uint64_t adaptation_seed(const ExperimentConfig& c, const std::string& name, int i) {
  return stream_seed(c.seed, "adapt-" + name, static_cast<std::uint64_t>(i));
}

std::vector<RunRef> adaptation_runs(const ExperimentConfig& c, const std::string& out) {
  std::vector<RunRef> refs;
  if (c.adaptation_runs == 0) return refs;
  for (Mode m : c.adaptation_modes) {
    const auto init = pretrained(c, out, m);
    for (const char* which : {"pretrained", "random"}) {
      const std::string name = fmt::format("{}-{}", to_string(m), which);
      for (int i = 1; i <= c.adaptation_runs; ++i) {
        RunRef r{name, i, run_dir((fs::path(out) / "adaptation").string(), name, i), c.run};
        r.config.controller = c.adaptation_controller;
        r.config.mode = m;
        r.config.maze = c.testing_maze;
        r.config.maze_file = c.testing_maze_file;
        r.config.seed = adaptation_seed(c, name, i);
        r.config.name = fmt::format("adaptation/{}/run-{:02}", name, i);
        if (std::string(which) == "pretrained") r.config.initial = init;
        refs.push_back(std::move(r));
      }
    }
  }
  return refs;
}

}  // namespace

// OUT/runs.csv: every run of the experiment with its seed and folder, for joining the per-run files.
std::string runs_index(const ExperimentConfig& c, const std::string& out) {
  std::string csv = "stage,case,run,seed,dir\n";
  for (const auto& r : training_runs(c, out)) {
    csv += fmt::format("training,{},{},{},{}\n", r.case_name, r.index, r.config.seed,
                       fs::relative(r.dir, out).generic_string());
  }
  if (c.adaptation_runs > 0) {
    for (Mode m : c.adaptation_modes) {
      for (const char* which : {"pretrained", "random"}) {
        const std::string name = fmt::format("{}-{}", to_string(m), which);
        for (int i = 1; i <= c.adaptation_runs; ++i) {
          csv += fmt::format(
              "adaptation,{},{},{},{}\n", name, i, adaptation_seed(c, name, i),
              fs::relative(run_dir((fs::path(out) / "adaptation").string(), name, i), out).generic_string());
        }
      }
    }
  }
  return csv;
}

void check_experiment_folder(const ExperimentConfig& c, const std::string& out) {
  validate(c, out);
  const auto path = (fs::path(out) / "experiment.json").string();
  if (!fs::exists(path)) return;
  // Read through the parser, so a file of an earlier version (without the fields added since) compares equal
  // when it holds the same settings.
  const ExperimentConfig stored = experiment_from_json(io::read_json_file(path), path, ExperimentConfig{});
  if (to_json(stored) != to_json(c)) {
    throw InputError(
        fmt::format("{}: holds an experiment with other settings ({}); continue it with the same options, "
                    "or choose another --out",
                    out, io::differing_fields(to_json(c), to_json(stored))));
  }
}

bool run_experiment(const ExperimentConfig& c, const std::string& out, const ExperimentHooks& hooks) {
  check_experiment_folder(c, out);
  const auto refs = training_runs(c, out);
  for (const auto& r : refs) check_run_folder(r, hooks.linked_runs, out);
  io::make_folder(out);
  const auto path = (fs::path(out) / "experiment.json").string();
  if (!fs::exists(path)) io::write_file_atomic(path, to_json(c).dump(2) + "\n");
  io::write_file_atomic((fs::path(out) / "runs.csv").string(), runs_index(c, out));
  if (!run_runs(refs, "training", hooks)) return false;
  const auto adaptation = adaptation_runs(c, out);
  for (const auto& r : adaptation) check_run_folder(r, "", out);
  return run_runs(adaptation, "adaptation", hooks);
}

std::map<std::string, std::vector<double>> read_summary(const std::string& dir) {
  const auto table = io::read_csv((fs::path(dir) / "summary.csv").string());
  std::map<std::string, std::vector<double>> cols;
  for (std::size_t k = 0; k < table.header().size(); ++k) {
    auto& col = cols[table.header()[k]];
    for (std::size_t r = 0; r < table.rows(); ++r) col.push_back(table.number(r, k));  // empty: n/a (NaN)
  }
  return cols;
}

std::vector<Genome> read_genomes(const std::string& file) {
  const auto j = io::read_json_file(file);
  std::vector<Genome> out;
  for (const auto& g : j.at("individuals")) out.push_back(genome_from_json(g, file));
  return out;
}

trials::TrialOptions generalisation_options(const ExperimentConfig& c) {
  trials::TrialOptions options;
  options.steps = c.test_steps;
  options.learn = c.test_learn;
  options.training_maze = c.run.maze;
  return options;
}

}  // namespace evonav::study
