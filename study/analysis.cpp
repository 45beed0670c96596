#include "study/analysis.hpp"

#include "evolution/run_files.hpp"
#include "study/set_tests.hpp"

#include "evolution/config_file.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/search/nsga2.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/number.hpp"
#include "study/figure_plan.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <filesystem>
#include <numeric>

namespace evonav::study {

using namespace evolution;
namespace fs = std::filesystem;
using io::number;

namespace {

const char* metric_of(Mode m) {
  return m == Mode::soop_f1 ? "best_f1" : (m == Mode::soop_f2 ? "best_f2" : "s_measure");
}

void write(const std::string& path, const std::string& text) {
  io::make_own_folder(fs::path(path).parent_path().string());
  io::write_file_atomic(path, text);
}

void write_series(const std::string& out, const std::string& name, const std::string& text) {
  write((fs::path(out) / "series" / name).string(), text);
}

std::string save(const std::string& out, const std::string& rel, const Genome& g) {
  io::make_own_folder((fs::path(out) / rel).parent_path().string());
  save_genome((fs::path(out) / rel).string(), g);
  return rel;
}

using Summary = std::map<std::string, std::vector<double>>;

// Box plots every 10 generations (and the last) of `metric` over the runs' summaries.
std::string box_series(const std::vector<Summary>& summaries, const std::string& metric, std::string* outliers) {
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
    const auto b = trials::box_stats(v);
    csv += fmt::format("{},{},{},{},{},{},{},{}\n", g, b.n, number(b.whisker_lo), number(b.q1), number(b.median),
                       number(b.q3), number(b.whisker_hi), number(b.mean));
    for (double o : b.outliers) *outliers += fmt::format("{},{}\n", g, number(o));
  }
  return csv;
}

// The tested controller of a case with the best F1 (or F2) in training; nullptr if the case has none.
const Candidate* best_of(const std::vector<Candidate>& candidates, const std::string& name, bool f2) {
  const Candidate* best = nullptr;
  for (const auto& c : candidates) {
    if (c.case_name != name) continue;
    const auto& o = *c.genome.objectives;
    if (!best || (f2 ? o.f2 > best->genome.objectives->f2 : o.f1 > best->genome.objectives->f1)) best = &c;
  }
  return best;
}

}  // namespace

std::map<Mode, CaseTable> analyse_table1(const ExperimentConfig& c, const std::string& out) {
  std::map<Mode, CaseTable> table1;
  std::map<std::string, std::vector<Summary>> summaries;
  for (const auto& r : training_runs(c, out)) summaries[r.case_name].push_back(read_summary(r.dir));
  for (Mode m : c.modes) {
    CaseTable t;
    // SOOP on one named objective: its best value (summary.csv's best_OBJECTIVE).
    t.metric = m == Mode::soop && !c.run.episode.objectives.empty() ? "best_" + c.run.episode.objectives.front()
                                                                    : metric_of(m);
    for (const auto& k : c.controllers) {
      const std::string name = case_name(k, m);
      const auto& s = summaries[name];
      for (const auto& run : s) t.values[k].push_back(run.at(t.metric).back());
      std::string outliers;
      write_series(out, SeriesNames::box(name, t.metric), box_series(s, t.metric, &outliers));
      write_series(out, SeriesNames::box_outliers(name, t.metric), outliers);
    }
    if (t.values.count("cpnc") && t.values.count("ffnc"))
      t.test = trials::wilcoxon_rank_sum(t.values["cpnc"], t.values["ffnc"]);
    table1[m] = t;
  }
  std::string t1 = "mode,metric,controller,runs,median,q1,q3,min,max\n";
  std::string wx = "mode,metric,cpnc_vs_ffnc_w,p,exact\n";
  for (const auto& [m, t] : table1) {
    for (const auto& [k, v] : t.values) {
      t1 += fmt::format("{},{},{},{},{},{},{},{},{}\n", to_string(m), t.metric, k, v.size(), number(trials::median(v)),
                        number(trials::quantile(v, 0.25)), number(trials::quantile(v, 0.75)),
                        number(*std::min_element(v.begin(), v.end())), number(*std::max_element(v.begin(), v.end())));
    }
    if (t.values.size() == 2) {
      wx += fmt::format("{},{},{},{},{}\n", to_string(m), t.metric, number(t.test.w), number(t.test.p),
                        t.test.exact ? 1 : 0);
    }
  }
  write((fs::path(out) / "tables" / "table1.csv").string(), t1);
  write((fs::path(out) / "tables" / "wilcoxon.csv").string(), wx);
  return table1;
}

std::vector<Candidate> collect_candidates(const ExperimentConfig& c, const std::string& out) {
  const auto refs = training_runs(c, out);
  std::vector<Candidate> candidates;
  for (const auto& k : c.controllers) {
    for (Mode m : c.modes) {
      const std::string name = case_name(k, m);
      if (m != Mode::moop) {
        for (const auto& r : refs) {
          if (r.case_name != name) continue;
          // SOOP on the config's one objective names its champion after it (best_progress.json).
          const std::string best = m == Mode::soop      ? "/" + single_best_file(r.config)
                                   : m == Mode::soop_f1 ? "/best_f1.json"
                                                        : "/best_f2.json";
          auto g = load_genome(r.dir + best);
          if (!g.environment) g.environment = environment_of(r.config);  // run folders of earlier versions
          candidates.push_back(
              {g, name, r.index, "best", save(out, fmt::format("genomes/{}/best-run-{:02}.json", name, r.index), g)});
        }
        continue;
      }
      std::vector<std::pair<Genome, int>> pool;
      std::string fronts = "run,f1,f2\n";
      for (const auto& r : refs) {
        if (r.case_name != name) continue;
        for (auto& g : read_genomes(r.dir + "/front.json")) {
          g.environment = environment_of(r.config);
          fronts += fmt::format("{},{},{}\n", r.index, number(g.objectives->f1), number(g.objectives->f2));
          pool.push_back({std::move(g), r.index});
        }
      }
      write_series(out, SeriesNames::fronts(name), fronts);
      std::vector<Objs> objs;
      for (const auto& [g, run] : pool) objs.push_back({-g.objectives->f1, -g.objectives->f2});
      auto front = non_dominated_sort(objs)[0];
      std::sort(front.begin(), front.end(),
                [&](int a, int b) { return pool[a].first.objectives->f1 < pool[b].first.objectives->f1; });
      // Equal objectives in two runs' fronts both stay.
      std::string combined = "f1,f2,run\n";
      for (std::size_t i = 0; i < front.size(); ++i) {
        const auto& [g, run] = pool[front[i]];
        combined += fmt::format("{},{},{}\n", number(g.objectives->f1), number(g.objectives->f2), run);
        candidates.push_back(
            {g, name, run, "front", save(out, fmt::format("genomes/{}/combined-front-{:03}.json", name, i), g)});
      }
      write_series(out, SeriesNames::combined_front(name), combined);
    }
  }
  return candidates;
}

engine::EpisodeResult path_figure_episode(const ExperimentConfig& c, const std::string& out, const PathFigure& pf) {
  const auto g = load_genome((fs::path(out) / pf.genome_file).string());
  const auto& maze = pf.testing ? c.testing_maze : c.run.maze;
  engine::EpisodeOptions o = c.run.episode_options();
  o.record = true;
  o.max_steps = pf.testing ? c.test_steps : c.run.episode.max_steps;
  o.stop_on_touch = pf.testing;
  const auto start = start_pose(maze, pf.start);
  return pf.testing ? test_genome(g, maze, start, o, c.run.maze, c.run.episode_options(), c.run.robot, c.test_learn)
                    : run_genome(g, maze, c.run.robot, start, o, scored_after_learning(g));
}

std::vector<TestedController> generalisation_test(const ExperimentConfig& c, const std::string& out,
                                                  const std::vector<Candidate>& candidates,
                                                  std::vector<trials::ReachRow>* maze_reach) {
  // SPEC 4: from the testing maze's start, test_steps, success = touch; learning before it as A26 says. The suite's
  // mazes are tested the same way, from each of their starts (tables/suite.csv).
  std::vector<trials::TrialGenome> genomes;
  for (const auto& cand : candidates) genomes.push_back({cand.genome_file, cand.genome});
  std::vector<trials::TrialMaze> mazes{{c.testing_maze_file, c.testing_maze, {0}, std::nullopt}};
  for (std::size_t i = 0; i < c.suite.size(); ++i) mazes.push_back({c.suite_files[i], c.suite[i], {}, std::nullopt});
  const auto trials = trials::run_trials(genomes, mazes, generalisation_options(c));
  const auto rows = trials::reach_summary(genomes, mazes, trials);
  write((fs::path(out) / "tables" / "suite.csv").string(), trials::reach_csv(rows));
  if (maze_reach) *maze_reach = rows;
  std::vector<TestedController> tested(candidates.size());
  tbb::parallel_for(std::size_t{0}, candidates.size(), [&](std::size_t i) {
    const auto& cand = candidates[i];
    const auto& g = cand.genome;
    const auto& e = trials[i * (trials.size() / candidates.size())].episode;  // the testing maze comes first
    // The scored training episode, replayed, for its clustering figures.
    const int own = g.origin && g.origin->start >= 0 ? g.origin->start : 0;
    const auto scored = run_genome(g, c.run.maze, c.run.robot, start_pose(c.run.maze, own), c.run.episode_options(),
                                   scored_after_learning(g));
    auto& t = tested[i];
    t.case_name = cand.case_name;
    t.run = cand.run;
    t.source = cand.source;
    t.genome_file = cand.genome_file;
    t.f1 = g.objectives->f1;
    t.f2 = g.objectives->f2;
    t.reached = e.end == engine::EndReason::reached;
    t.steps = e.steps;
    t.path_length = e.path_length;
    t.end = engine::to_string(e.end);
    t.training_clusters = engine::cluster_stats(scored);
    t.test_clusters = engine::cluster_stats(e);
  });
  std::string gen = "case,run,source,genome,f1_train,f2_train,reached,steps,path_length,end\n";
  std::map<std::string, std::pair<int, int>> reached;
  std::map<std::string, std::vector<double>> steps_to_target;
  for (const auto& t : tested) {
    gen += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", io::csv_cell(t.case_name), t.run, io::csv_cell(t.source),
                       io::csv_cell(t.genome_file), number(t.f1), number(t.f2), t.reached ? 1 : 0, t.steps,
                       number(t.path_length), t.end);
    auto& [n, r] = reached[t.case_name];
    ++n;
    if (t.reached) {
      ++r;
      steps_to_target[t.case_name].push_back(t.steps);
    }
  }
  write((fs::path(out) / "tables" / "generalisation.csv").string(), gen);
  std::string gsum = "case,tested,reached,median_steps_to_target\n";
  for (const auto& [name, tr] : reached) {
    const auto& st = steps_to_target[name];
    gsum += fmt::format("{},{},{},{}\n", io::csv_cell(name), tr.first, tr.second,
                        st.empty() ? "" : number(trials::median(st)));
  }
  write((fs::path(out) / "tables" / "generalisation_summary.csv").string(), gsum);
  return tested;
}

std::map<std::string, CaseClustering> analyse_clustering(const std::vector<TestedController>& tested,
                                                         const std::string& out) {
  std::string cl =
      "case,run,source,genome,classes,classes_used,classes_used_5pct,dead_prototypes,top_class_share,"
      "quantisation_error,test_classes_used_5pct\n";
  std::map<std::string, std::vector<const TestedController*>> by_case;
  for (const auto& t : tested) {
    if (!t.training_clusters.valid) continue;
    const auto& k = t.training_clusters;
    cl += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", io::csv_cell(t.case_name), t.run, io::csv_cell(t.source),
                      io::csv_cell(t.genome_file), k.classes, k.used, k.used_5pct, k.dead, number(k.top_share),
                      number(k.quantisation_error), t.test_clusters.used_5pct);
    by_case[t.case_name].push_back(&t);
  }
  write((fs::path(out) / "tables" / "clustering.csv").string(), cl);
  std::map<std::string, CaseClustering> result;
  std::string csum =
      "case,controllers,classes_used,classes_used_5pct,dead_prototypes,top_class_share,"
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
    cc.used = trials::median(used);
    cc.used_5pct = trials::median(used5);
    cc.dead = trials::median(dead);
    cc.top_share = trials::median(top);
    cc.quantisation_error = trials::median(qerr);
    cc.test_used_5pct = trials::median(test5);
    cc.used_5pct_histogram.assign(static_cast<std::size_t>(classes) + 1, 0);
    for (const auto* t : ts) ++cc.used_5pct_histogram[static_cast<std::size_t>(t->training_clusters.used_5pct)];
    csum += fmt::format("{},{},{},{},{},{},{},{}\n", io::csv_cell(name), cc.controllers, number(cc.used),
                        number(cc.used_5pct), number(cc.dead), number(cc.top_share), number(cc.quantisation_error),
                        number(cc.test_used_5pct));
    std::string hist = "classes_used_5pct,controllers\n";
    for (std::size_t n = 0; n < cc.used_5pct_histogram.size(); ++n)
      hist += fmt::format("{},{}\n", n, cc.used_5pct_histogram[n]);
    write_series(out, SeriesNames::class_usage(name), hist);
    result[name] = cc;
  }
  write((fs::path(out) / "tables" / "clustering_summary.csv").string(), csum);
  return result;
}

std::vector<PathFigure> plan_path_figures(const ExperimentConfig& c, const std::string& out,
                                          const std::vector<Candidate>& candidates,
                                          const std::vector<TestedController>& tested) {
  // Best of the soop cases in the training maze (Figures 9, 10), the moop best-F1 / best-F2 of the combined front
  // and the soop-f2 best in the testing maze (Figures 14, 15), for every controller kind.
  std::vector<PathFigure> figures;
  for (const auto& k : c.controllers) {
    const auto add = [&](const std::string& number, const std::string& what, const std::string& title, Mode m, bool f2,
                         bool testing) {
      const Candidate* best = best_of(candidates, case_name(k, m), f2);
      if (!best) return;
      const std::string file = path_figure_name(number, k, what);
      const std::string rel = save(out, "genomes/figures/" + file + ".json", best->genome);
      figures.push_back({file + ".png", title, rel, testing, testing ? 0 : best->genome.origin->start});
    };
    add("09", "soop-f1-best-f1", fmt::format("{} SOOP-F1, best F1 (training maze)", k), Mode::soop_f1, false, false);
    add("10", "soop-f2-best-f2", fmt::format("{} SOOP-F2, best F2 (training maze)", k), Mode::soop_f2, true, false);
    add("141", "moop-best-f1-testing", fmt::format("{} MOOP, best F1 of the combined front (testing maze)", k),
        Mode::moop, false, true);
    add("142", "moop-best-f2-testing", fmt::format("{} MOOP, best F2 of the combined front (testing maze)", k),
        Mode::moop, true, true);
    add("15", "soop-f2-testing", fmt::format("{} SOOP-F2, best F2 (testing maze)", k), Mode::soop_f2, true, true);
  }
  // The fastest controller of each case that reached the target, if any.
  std::map<std::string, const TestedController*> fastest;
  for (const auto& t : tested) {
    if (t.reached && (!fastest[t.case_name] || t.steps < fastest[t.case_name]->steps)) fastest[t.case_name] = &t;
  }
  for (const auto& [name, t] : fastest) {
    if (!t) continue;
    figures.push_back({"reached-" + name + ".png", fmt::format("{}: fastest to the target ({} steps)", name, t->steps),
                       t->genome_file, true, 0});
  }
  return figures;
}

void analyse_adaptation(const ExperimentConfig& c, const std::string& out, ExperimentResults& res) {
  if (c.adaptation_runs == 0) return;
  const std::string adaptation = (fs::path(out) / "adaptation").string();
  for (Mode m : c.adaptation_modes) {
    std::map<std::string, std::vector<Summary>> s;
    for (const char* which : {"pretrained", "random"}) {
      const std::string name = fmt::format("{}-{}", to_string(m), which);
      for (int i = 1; i <= c.adaptation_runs; ++i) s[which].push_back(read_summary(run_dir(adaptation, name, i)));
      std::string outliers;
      write_series(out, SeriesNames::adapt_best_f1(name), box_series(s[which], "best_f1", &outliers));
      write_series(out, SeriesNames::adapt_best_f1_outliers(name), outliers);
      std::vector<double> last, first;
      for (const auto& run : s[which]) {
        last.push_back(run.at("reached_fraction").back());
        first.push_back(run.at("reached_fraction").front());
      }
      res.adaptation_final_reach[name] = trials::median(last);
      res.adaptation_start_reach[name] = trials::median(first);
    }
    std::string reach = "generation,pretrained_median,random_median,pretrained_mean,random_mean\n";
    const std::size_t gens = s["pretrained"].front().at("reached_fraction").size();
    const auto mean = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); };
    for (std::size_t g = 0; g < gens; ++g) {
      std::vector<double> p, r;
      for (const auto& run : s["pretrained"]) p.push_back(run.at("reached_fraction")[g]);
      for (const auto& run : s["random"]) r.push_back(run.at("reached_fraction")[g]);
      reach += fmt::format("{},{},{},{},{}\n", g + 1, number(trials::median(p)), number(trials::median(r)),
                           number(mean(p)), number(mean(r)));
    }
    write_series(out, SeriesNames::adapt_reach(m), reach);
  }
}

ExperimentResults analyse_experiment(const ExperimentConfig& c, const std::string& out,
                                     const AnalysisProgress& progress, const std::function<bool()>& should_stop) {
  const auto step = [&](const char* name) {
    if (should_stop && should_stop()) throw trials::Interrupted("analysis interrupted");
    if (progress) progress(name);
  };
  ExperimentResults res;
  step("table 1");
  res.table1 = analyse_table1(c, out);
  for (const auto& run : training_runs(c, out))
    res.generations_run.push_back(static_cast<int>(io::read_csv((fs::path(run.dir) / "summary.csv").string()).rows()));
  step("combined fronts");
  const auto candidates = collect_candidates(c, out);
  step("generalisation test");
  res.tested = generalisation_test(c, out, candidates, &res.maze_reach);
  for (const auto& t : res.tested) {
    auto& [n, reached] = res.reached[t.case_name];
    ++n;
    reached += t.reached ? 1 : 0;
  }
  if (!c.test_sets.empty()) {
    step("tests on maze sets");
    res.set_tests = run_set_tests(c, out, candidates, should_stop);
  }
  step("clustering");
  res.clustering = analyse_clustering(res.tested, out);
  res.path_figures = plan_path_figures(c, out, candidates, res.tested);
  step("adaptation");
  analyse_adaptation(c, out, res);
  return res;
}

}  // namespace evonav::study
