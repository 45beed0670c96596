#include "evolution/experiment.hpp"

#include "evolution/evaluate.hpp"
#include "evolution/nsga2.hpp"
#include "evolution/run.hpp"
#include "mazes/io.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <numeric>
#include <set>
#include <sstream>

namespace evonav::evolution {

namespace fs = std::filesystem;
using mazes::InputError;

namespace {

std::string num(double v) { return fmt::format("{}", v); }

std::string run_dir(const std::string& out, const std::string& group, int i) {
  return (fs::path(out) / group / fmt::format("run-{:02}", i)).string();
}

std::string case_of(const std::string& controller, Mode m) { return controller + "-" + to_string(m); }

const char* metric_of(Mode m) { return m == Mode::soop_f1 ? "best_f1" : (m == Mode::soop_f2 ? "best_f2" : "s_measure"); }

void write(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  mazes::write_file_atomic(path, text);
}

// Box plots every 10 generations (and the last) of `metric` over the runs' summaries.
std::string box_series(const std::vector<std::map<std::string, std::vector<double>>>& summaries, const std::string& metric,
                       std::string* outliers) {
  std::string csv = "generation,n,whisker_lo,q1,median,q3,whisker_hi,mean\n";
  *outliers = "generation,value\n";
  if (summaries.empty()) return csv;
  const std::size_t gens = summaries.front().at(metric).size();
  std::vector<std::size_t> at;
  for (std::size_t g = 10; g <= gens; g += 10) at.push_back(g);
  if (gens % 10 != 0) at.push_back(gens);  // always show the final generation
  for (const std::size_t g : at) {
    std::vector<double> v;
    for (const auto& s : summaries) v.push_back(s.at(metric)[g - 1]);
    const auto b = box_stats(v);
    csv += fmt::format("{},{},{},{},{},{},{},{}\n", g, b.n, num(b.whisker_lo), num(b.q1), num(b.median), num(b.q3),
                       num(b.whisker_hi), num(b.mean));
    for (double o : b.outliers) *outliers += fmt::format("{},{}\n", g, num(o));
  }
  return csv;
}

}  // namespace

ExperimentConfig experiment_preset(const std::string& name) {
  ExperimentConfig c;
  c.preset = name;
  if (name == "paper") return c;
  if (name == "quick") {
    c.runs = 4;
    c.run.generations_phase1 = 10;
    c.run.generations_phase2 = 40;
    c.adaptation_runs = 2;
    return c;
  }
  if (name == "tiny") {
    c.runs = 2;
    c.run.population = 8;
    c.run.groups = 2;
    c.run.generations_phase1 = 2;
    c.run.generations_phase2 = 3;
    c.run.max_steps = 40;
    c.test_steps = 100;
    c.adaptation_runs = 1;
    return c;
  }
  throw InputError(fmt::format("--preset {}: unknown (allowed: paper, quick, tiny)", name));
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
  j["run"] = to_json(c.run);
  j["testing_maze_file"] = c.testing_maze_file;
  if (!c.testing_maze.name.empty()) j["testing_maze"] = mazes::to_json(c.testing_maze);
  j["test_steps"] = c.test_steps;
  j["test_learn"] = to_string(c.test_learn);
  j["adaptation_runs"] = c.adaptation_runs;
  j["adaptation_controller"] = c.adaptation_controller;
  j["adaptation_modes"] = amodes;
  return j;
}

ExperimentConfig experiment_from_json(const nlohmann::json& j, const std::string& file, ExperimentConfig c) {
  const mazes::JsonFields f(j, file);
  f.only({"preset", "runs", "controllers", "modes", "seed", "run", "testing_maze_file", "testing_maze", "test_steps", "test_learn",
          "adaptation_runs", "adaptation_controller", "adaptation_modes", "comment"});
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
      try {
        out.push_back(mode_from_string(s));
      } catch (const std::invalid_argument& e) {
        f.fail(key, e.what());
      }
    }
    return out;
  };
  if (f.has("controllers")) c.controllers = strings("controllers");
  if (f.has("modes")) c.modes = modes("modes");
  if (f.has("adaptation_modes")) c.adaptation_modes = modes("adaptation_modes");
  c.seed = f.unsigned_or("seed", c.seed);
  if (f.has("run")) {
    nlohmann::json merged = to_json(c.run);
    merged.erase("maze");
    merged.update(f.require("run"));
    c.run = config_from_json(merged, file + ": run");
  }
  c.testing_maze_file = f.string_or("testing_maze_file", c.testing_maze_file);
  if (f.has("testing_maze")) {
    c.testing_maze = mazes::parse_maze(f.require("testing_maze"), file + ": testing_maze", c.run.robot.radius);
  } else if (c.testing_maze.name.empty() || f.has("testing_maze_file")) {
    c.testing_maze = mazes::load_maze(c.testing_maze_file, c.run.robot.radius);
  }
  c.test_steps = static_cast<int>(f.integer_or("test_steps", c.test_steps, 1, 1000000));
  try {
    c.test_learn = test_learn_from_string(f.string_or("test_learn", to_string(c.test_learn)));
  } catch (const std::invalid_argument& e) {
    f.fail("test_learn", e.what());
  }
  c.adaptation_runs = static_cast<int>(f.integer_or("adaptation_runs", c.adaptation_runs, 0, 10000));
  c.adaptation_controller = f.string_or("adaptation_controller", c.adaptation_controller);
  for (const auto& k : c.controllers) {
    if (!controllers::KindRegistry::instance().find(k)) f.fail("controllers", fmt::format("unknown controller kind '{}'", k));
  }
  return c;
}

std::vector<RunRef> training_runs(const ExperimentConfig& c, const std::string& out) {
  std::vector<RunRef> refs;
  for (const auto& k : c.controllers) {
    for (Mode m : c.modes) {
      const std::string name = case_of(k, m);
      for (int i = 1; i <= c.runs; ++i) {
        RunRef r{name, i, run_dir((fs::path(out) / "runs").string(), name, i), c.run};
        r.config.controller = k;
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
    for (auto& g : read_genomes(run_dir((fs::path(out) / "runs").string(), case_of(c.adaptation_controller, m), i) +
                                "/population.json")) {
      pool.push_back(std::move(g));
    }
  }
  std::vector<Objs> objs;
  for (const auto& g : pool) {
    const double f1 = g.objectives->f1, f2 = g.objectives->f2;
    objs.push_back(m == Mode::moop ? Objs{-f1, -f2} : (m == Mode::soop_f1 ? Objs{-f1, 0.0} : Objs{0.0, -f2}));
  }
  const int n = std::min<int>(c.run.population, static_cast<int>(pool.size()));
  std::vector<std::vector<double>> genes;
  for (int i : survive(objs, n).index) genes.push_back(pool[i].genes);
  for (std::size_t i = 0; genes.size() < static_cast<std::size_t>(c.run.population); ++i) genes.push_back(genes[i]);
  return genes;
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
        r.config.seed = stream_seed(c.seed, "adapt-" + name, static_cast<std::uint64_t>(i));
        r.config.name = fmt::format("adaptation/{}/run-{:02}", name, i);
        if (std::string(which) == "pretrained") r.config.initial = init;
        refs.push_back(std::move(r));
      }
    }
  }
  return refs;
}

bool run_all(const std::vector<RunRef>& refs, const std::string& stage, const ExperimentHooks& hooks) {
  std::atomic<int> done{0};
  std::atomic<bool> stopped{false};
  std::mutex mu;
  std::set<std::string> running;
  const auto report = [&] {
    if (!hooks.on_progress) return;
    ExperimentProgress p;
    p.done = done.load();
    p.total = static_cast<int>(refs.size());
    p.stage = stage;
    p.running.assign(running.begin(), running.end());
    hooks.on_progress(p);
  };
  tbb::parallel_for(std::size_t{0}, refs.size(), std::size_t{1}, [&](std::size_t i) {
    const auto& r = refs[i];
    if (stopped || (hooks.should_stop && hooks.should_stop())) {
      stopped = true;
      return;
    }
    const std::string label = fmt::format("{} #{}", r.case_name, r.index);
    {
      std::lock_guard lock(mu);
      running.insert(label);
    }
    RunHooks rh;
    rh.should_stop = hooks.should_stop;
    rh.on_generation = [&](const Evolution&, const Summary&) {
      std::lock_guard lock(mu);
      report();
    };
    bool complete = true;
    if (!run_complete(r.dir)) complete = has_run(r.dir) ? resume_run(r.dir, rh) : start_run(r.dir, r.config, rh);
    std::lock_guard lock(mu);
    running.erase(label);
    if (complete) {
      ++done;
    } else {
      stopped = true;
    }
    report();
  });
  return !stopped;
}

}  // namespace

bool run_experiment(const ExperimentConfig& c, const std::string& out, const ExperimentHooks& hooks) {
  if (fs::exists(out) && !fs::is_directory(out)) throw InputError(fmt::format("{}: exists and is not a folder", out));
  fs::create_directories(out);
  const auto path = (fs::path(out) / "experiment.json").string();
  const std::string text = to_json(c).dump(2) + "\n";
  if (fs::exists(path)) {
    // Read through the parser, so a file of an earlier version (without the fields added since) compares equal
    // when it holds the same settings.
    const ExperimentConfig stored = experiment_from_json(mazes::read_json_file(path), path, ExperimentConfig{});
    if (to_json(stored) != nlohmann::json::parse(text)) {
      throw InputError(fmt::format("{}: holds an experiment with other settings; continue it with the same options, "
                                   "or choose another --out",
                                   out));
    }
  } else {
    mazes::write_file_atomic(path, text);
  }
  if (!run_all(training_runs(c, out), "training", hooks)) return false;
  return run_all(adaptation_runs(c, out), "adaptation", hooks);
}

std::map<std::string, std::vector<double>> read_summary(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "summary.csv");
  if (!in) throw InputError(fmt::format("{}/summary.csv: cannot open", dir));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) names.push_back(h);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::size_t k = 0;
    for (std::string v; std::getline(ls, v, ',') && k < names.size(); ++k) {
      cols[names[k]].push_back(v.empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(v));  // empty: n/a
    }
  }
  return cols;
}

std::vector<Genome> read_genomes(const std::string& file) {
  const auto j = mazes::read_json_file(file);
  std::vector<Genome> out;
  for (const auto& g : j.at("individuals")) out.push_back(genome_from_json(g, file));
  return out;
}

ExperimentResults analyse_experiment(const ExperimentConfig& c, const std::string& out) {
  ExperimentResults res;
  const fs::path root(out);
  const auto series = [&](const std::string& name, const std::string& text) {
    write((root / "series" / name).string(), text);
  };
  const auto save = [&](const std::string& rel, const Genome& g) {
    fs::create_directories((root / rel).parent_path());
    save_genome((root / rel).string(), g);
    return rel;
  };
  const auto refs = training_runs(c, out);

  // Table 1 and the box-plot series of every case.
  std::map<std::string, std::vector<std::map<std::string, std::vector<double>>>> summaries;
  for (const auto& r : refs) summaries[r.case_name].push_back(read_summary(r.dir));
  for (Mode m : c.modes) {
    CaseTable t;
    t.metric = metric_of(m);
    for (const auto& k : c.controllers) {
      const auto& s = summaries[case_of(k, m)];
      for (const auto& run : s) t.values[k].push_back(run.at(t.metric).back());
      std::string outliers;
      series(fmt::format("box_{}_{}.csv", case_of(k, m), t.metric), box_series(s, t.metric, &outliers));
      series(fmt::format("box_{}_{}_outliers.csv", case_of(k, m), t.metric), outliers);
    }
    if (t.values.count("cpnc") && t.values.count("ffnc")) t.test = wilcoxon_rank_sum(t.values["cpnc"], t.values["ffnc"]);
    res.table1[m] = t;
  }
  std::string t1 = "mode,metric,controller,runs,median,q1,q3,min,max\n";
  std::string wx = "mode,metric,cpnc_vs_ffnc_w,p,exact\n";
  for (const auto& [m, t] : res.table1) {
    for (const auto& [k, v] : t.values) {
      t1 += fmt::format("{},{},{},{},{},{},{},{},{}\n", to_string(m), t.metric, k, v.size(), num(median(v)),
                        num(quantile(v, 0.25)), num(quantile(v, 0.75)), num(*std::min_element(v.begin(), v.end())),
                        num(*std::max_element(v.begin(), v.end())));
    }
    if (t.values.size() == 2) wx += fmt::format("{},{},{},{},{}\n", to_string(m), t.metric, num(t.test.w), num(t.test.p), t.test.exact);
  }
  write((root / "tables" / "table1.csv").string(), t1);
  write((root / "tables" / "wilcoxon.csv").string(), wx);

  // Combined fronts (moop) and the controllers that go to the testing maze.
  std::vector<std::pair<Genome, std::pair<std::string, int>>> to_test;  // genome, (case, run)
  std::vector<std::string> sources;
  for (const auto& k : c.controllers) {
    for (Mode m : c.modes) {
      const std::string name = case_of(k, m);
      if (m == Mode::moop) {
        std::vector<std::pair<Genome, int>> pool;
        std::string fronts = "run,f1,f2\n";
        for (const auto& r : refs) {
          if (r.case_name != name) continue;
          for (auto& g : read_genomes(r.dir + "/front.json")) {
            fronts += fmt::format("{},{},{}\n", r.index, num(g.objectives->f1), num(g.objectives->f2));
            pool.push_back({std::move(g), r.index});
          }
        }
        series(fmt::format("fronts_{}.csv", name), fronts);
        std::vector<Objs> objs;
        for (const auto& [g, run] : pool) objs.push_back({-g.objectives->f1, -g.objectives->f2});
        auto front = non_dominated_sort(objs)[0];
        std::sort(front.begin(), front.end(), [&](int a, int b) { return pool[a].first.objectives->f1 < pool[b].first.objectives->f1; });
        // Duplicated points (the same controller in two runs' fronts cannot happen; equal objectives can) stay.
        std::string combined = "f1,f2,run\n";
        for (std::size_t i = 0; i < front.size(); ++i) {
          const auto& [g, run] = pool[front[i]];
          combined += fmt::format("{},{},{}\n", num(g.objectives->f1), num(g.objectives->f2), run);
          to_test.push_back({g, {name, run}});
          sources.push_back(save(fmt::format("genomes/{}/combined-front-{:03}.json", name, i), g));
        }
        series(fmt::format("combined_front_{}.csv", name), combined);
      } else {
        for (const auto& r : refs) {
          if (r.case_name != name) continue;
          const auto g = load_genome(r.dir + (m == Mode::soop_f1 ? "/best_f1.json" : "/best_f2.json"));
          to_test.push_back({g, {name, r.index}});
          sources.push_back(save(fmt::format("genomes/{}/best-run-{:02}.json", name, r.index), g));
        }
      }
    }
  }

  // The generalisation test (SPEC 4): frozen, from the testing maze's start, test_steps, success = touch.
  engine::EpisodeOptions test = c.run.episode_options();
  test.max_steps = c.test_steps;
  test.stop_on_touch = true;
  res.tested.resize(to_test.size());
  tbb::parallel_for(std::size_t{0}, to_test.size(), [&](std::size_t i) {
    const auto& [g, where] = to_test[i];
    const auto e = test_genome(g, c.testing_maze, start_pose(c.testing_maze, 0), test, c.run.maze,
                               c.run.episode_options(), c.run.robot, c.test_learn);
    // The scored training episode, replayed, for its clustering figures.
    const int own = g.origin && g.origin->start >= 0 ? g.origin->start : 0;
    const auto scored = run_genome(g, c.run.maze, c.run.robot, start_pose(c.run.maze, own), c.run.episode_options(),
                                   scored_after_learning(g));
    auto& t = res.tested[i];
    t.training_clusters = engine::cluster_stats(scored);
    t.test_clusters = engine::cluster_stats(e);
    t.case_name = where.first;
    t.run = where.second;
    t.source = sources[i].find("combined-front") != std::string::npos ? "front" : "best";
    t.genome_file = sources[i];
    t.f1 = g.objectives->f1;
    t.f2 = g.objectives->f2;
    t.reached = e.end == engine::EndReason::reached;
    t.steps = e.steps;
    t.path_length = e.path_length;
    t.end = engine::to_string(e.end);
  });
  std::string gen = "case,run,source,genome,f1_train,f2_train,reached,steps,path_length,end\n";
  std::map<std::string, std::vector<double>> steps_to_target;
  for (const auto& t : res.tested) {
    gen += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", t.case_name, t.run, t.source, t.genome_file, num(t.f1), num(t.f2),
                       t.reached ? 1 : 0, t.steps, num(t.path_length), t.end);
    auto& [n, reached] = res.reached[t.case_name];
    ++n;
    if (t.reached) {
      ++reached;
      steps_to_target[t.case_name].push_back(t.steps);
    }
  }
  write((root / "tables" / "generalisation.csv").string(), gen);
  std::string gsum = "case,tested,reached,median_steps_to_target\n";
  for (const auto& [name, tr] : res.reached) {
    const auto& st = steps_to_target[name];
    gsum += fmt::format("{},{},{},{}\n", name, tr.first, tr.second, st.empty() ? "" : num(median(st)));
  }
  write((root / "tables" / "generalisation_summary.csv").string(), gsum);

  // Clustering of the tested controllers (kinds with classes), in their scored training episodes.
  std::string cl = "case,run,source,genome,classes,classes_used,classes_used_5pct,dead_prototypes,top_class_share,"
                   "quantisation_error,test_classes_used_5pct\n";
  std::map<std::string, std::vector<const TestedController*>> by_case;
  for (const auto& t : res.tested) {
    if (!t.training_clusters.valid) continue;
    const auto& k = t.training_clusters;
    cl += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", t.case_name, t.run, t.source, t.genome_file, k.classes,
                      k.used, k.used_5pct, k.dead, num(k.top_share), num(k.quantisation_error), t.test_clusters.used_5pct);
    by_case[t.case_name].push_back(&t);
  }
  write((root / "tables" / "clustering.csv").string(), cl);
  std::string csum = "case,controllers,classes_used,classes_used_5pct,dead_prototypes,top_class_share,"
                     "quantisation_error,test_classes_used_5pct\n";
  for (const auto& [name, ts] : by_case) {
    CaseClustering cc;
    cc.controllers = static_cast<int>(ts.size());
    std::vector<double> used, used5, dead, top, qerr, test5;
    int classes = 0;
    for (const auto* t : ts) {
      const auto& k = t->training_clusters;
      used.push_back(k.used);
      used5.push_back(k.used_5pct);
      dead.push_back(k.dead);
      top.push_back(k.top_share);
      qerr.push_back(k.quantisation_error);
      test5.push_back(t->test_clusters.used_5pct);
      classes = std::max(classes, k.classes);
    }
    cc.used = median(used);
    cc.used_5pct = median(used5);
    cc.dead = median(dead);
    cc.top_share = median(top);
    cc.quantisation_error = median(qerr);
    cc.test_used_5pct = median(test5);
    cc.used_5pct_histogram.assign(static_cast<std::size_t>(classes) + 1, 0);
    for (const auto* t : ts) ++cc.used_5pct_histogram[static_cast<std::size_t>(t->training_clusters.used_5pct)];
    csum += fmt::format("{},{},{},{},{},{},{},{}\n", name, cc.controllers, num(cc.used), num(cc.used_5pct), num(cc.dead),
                        num(cc.top_share), num(cc.quantisation_error), num(cc.test_used_5pct));
    std::string hist = "classes_used_5pct,controllers\n";
    for (std::size_t n = 0; n < cc.used_5pct_histogram.size(); ++n) hist += fmt::format("{},{}\n", n, cc.used_5pct_histogram[n]);
    series(fmt::format("class_usage_{}.csv", name), hist);
    res.clustering[name] = cc;
  }
  write((root / "tables" / "clustering_summary.csv").string(), csum);

  // Path figures: best of the soop cases in the training maze (Figures 9, 10), the moop best-F1 / best-F2 of the
  // combined front and the soop-f2 best in the testing maze (Figures 14, 15), for both controller kinds.
  const auto best_over_runs = [&](const std::string& name, bool f2) {
    const Genome* best = nullptr;
    for (const auto& [g, where] : to_test) {
      if (where.first != name) continue;
      if (!best || (f2 ? g.objectives->f2 > best->objectives->f2 : g.objectives->f1 > best->objectives->f1)) best = &g;
    }
    return best;
  };
  const std::map<std::string, std::string> letter = {{"cpnc", "a"}, {"ffnc", "b"}};
  for (const auto& k : c.controllers) {
    const std::string l = letter.count(k) ? letter.at(k) : k;
    const auto add = [&](const std::string& file, const std::string& title, const Genome* g, bool testing) {
      if (!g) return;
      const std::string rel = save("genomes/figures/" + file + ".json", *g);
      res.path_figures.push_back({file + ".png", title, rel, testing, testing ? 0 : g->origin->start});
    };
    add(fmt::format("fig09{}-{}-soop-f1-best-f1", l, k), fmt::format("{} SOOP-F1, best F1 (training maze)", k),
        best_over_runs(case_of(k, Mode::soop_f1), false), false);
    add(fmt::format("fig10{}-{}-soop-f2-best-f2", l, k), fmt::format("{} SOOP-F2, best F2 (training maze)", k),
        best_over_runs(case_of(k, Mode::soop_f2), true), false);
    add(fmt::format("fig14{}1-{}-moop-best-f1-testing", l, k), fmt::format("{} MOOP, best F1 of the combined front (testing maze)", k),
        best_over_runs(case_of(k, Mode::moop), false), true);
    add(fmt::format("fig14{}2-{}-moop-best-f2-testing", l, k), fmt::format("{} MOOP, best F2 of the combined front (testing maze)", k),
        best_over_runs(case_of(k, Mode::moop), true), true);
    add(fmt::format("fig15{}-{}-soop-f2-testing", l, k), fmt::format("{} SOOP-F2, best F2 (testing maze)", k),
        best_over_runs(case_of(k, Mode::soop_f2), true), true);
  }
  // The fastest controller of each case that reached the target, if any.
  std::map<std::string, const TestedController*> fastest;
  for (const auto& t : res.tested) {
    if (t.reached && (!fastest[t.case_name] || t.steps < fastest[t.case_name]->steps)) fastest[t.case_name] = &t;
  }
  for (const auto& [name, t] : fastest) {
    if (!t) continue;
    res.path_figures.push_back({"reached-" + name + ".png", fmt::format("{}: fastest to the target ({} steps)", name, t->steps),
                                t->genome_file, true, 0});
  }

  // The adaptation study.
  if (c.adaptation_runs > 0) {
    for (Mode m : c.adaptation_modes) {
      std::map<std::string, std::vector<std::map<std::string, std::vector<double>>>> s;
      for (const char* which : {"pretrained", "random"}) {
        const std::string name = fmt::format("{}-{}", to_string(m), which);
        for (int i = 1; i <= c.adaptation_runs; ++i) s[which].push_back(read_summary(run_dir((root / "adaptation").string(), name, i)));
        std::string outliers;
        series(fmt::format("adapt_{}_best_f1.csv", name), box_series(s[which], "best_f1", &outliers));
        series(fmt::format("adapt_{}_best_f1_outliers.csv", name), outliers);
        std::vector<double> last, first;
        for (const auto& run : s[which]) {
          last.push_back(run.at("reached_fraction").back());
          first.push_back(run.at("reached_fraction").front());
        }
        res.adaptation_final_reach[name] = median(last);
        res.adaptation_start_reach[name] = median(first);
      }
      std::string reach = "generation,pretrained_median,random_median,pretrained_mean,random_mean\n";
      const std::size_t gens = s["pretrained"].front().at("reached_fraction").size();
      for (std::size_t g = 0; g < gens; ++g) {
        std::vector<double> p, r;
        for (const auto& run : s["pretrained"]) p.push_back(run.at("reached_fraction")[g]);
        for (const auto& run : s["random"]) r.push_back(run.at("reached_fraction")[g]);
        reach += fmt::format("{},{},{},{},{}\n", g + 1, num(median(p)), num(median(r)),
                             num(std::accumulate(p.begin(), p.end(), 0.0) / p.size()),
                             num(std::accumulate(r.begin(), r.end(), 0.0) / r.size()));
      }
      series(fmt::format("adapt_{}_reach.csv", to_string(m)), reach);
    }
  }
  return res;
}

}  // namespace evonav::evolution
