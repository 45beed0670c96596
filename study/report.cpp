#include "study/report.hpp"

#include "controllers/kind.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include "engine/world.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>

namespace evonav::study {

using namespace evolution;

namespace {

std::string f3(double v) { return fmt::format("{:.3f}", v); }

std::string median_iqr(const std::vector<double>& v) {
  if (v.empty()) return "-";
  return fmt::format("{} [{}, {}]", f3(trials::median(v)), f3(trials::quantile(v, 0.25)),
                     f3(trials::quantile(v, 0.75)));
}

std::string pvalue(const trials::RankSum& t) {
  return fmt::format("{} ({}, U = {})", t.p < 0.001 ? fmt::format("{:.2e}", t.p) : fmt::format("{:.3f}", t.p),
                     t.exact ? "exact" : "normal approx.", t.w);
}

struct PaperRow {
  Mode mode;
  const char* what;
  const char* cpnc;
  const char* ffnc;
  const char* p;
};

// The controller kind of a case ("cpnc-moop" -> "cpnc"): the longest of the config's controllers that prefixes it.
std::string kind_of_case(const ExperimentConfig& c, const std::string& case_name) {
  std::string kind;
  for (const auto& k : c.controllers) {
    if (case_name.rfind(k + "-", 0) == 0 && k.size() > kind.size()) kind = k;
  }
  return kind;
}

std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

// The search and the fresh training distribution, when a run has them (so that the other presets' reports keep their
// rows).
template <class Row>
void training_rows(const evolution::EvolutionConfig& run, const Row& row) {
  const auto& objectives = run.episode.objectives;
  if (run.algorithm != "nsga2" || run.mode == Mode::soop) {
    row("search",
        fmt::format("{} on {}", run.algorithm,
                    objectives.empty() ? std::string("F1, F2") : fmt::format("{}", fmt::join(objectives, ", "))));
  }
  if (!run.fresh_mazes.empty()) {
    std::vector<std::string> sources;
    for (const auto& f : run.fresh_mazes) sources.push_back(fmt::format("{} {}-{}", f.family, f.lo, f.hi));
    row("training mazes", fmt::format("fresh every generation, {} an evaluation: {}", run.mazes_per_evaluation,
                                      fmt::join(sources, ", ")));
  }
  if (run.budget_episodes > 0) row("budget", fmt::format("{} training episodes a run", run.budget_episodes));
  if (!run.validation_mazes.empty() && !run.fresh_mazes.empty()) {
    row("champion", fmt::format("{}, on the validation mazes {} every {} generations",
                                io::name_of(evolution::kChampionNames, run.champion), run.validation_mazes.set,
                                run.validation_every));
  }
}

// `generations_run`: the generations each run made, for an experiment of its own (empty: the paper's).
std::string setup_section(const ExperimentConfig& c, const std::vector<int>& generations_run) {
  std::string md;
  const auto& run = c.run;
  md += "## Setup\n\n| parameter | value |\n|---|---|\n";
  const auto row = [&](const std::string& k, const std::string& v) { md += fmt::format("| {} | {} |\n", k, v); };
  row("cases", fmt::format("{} x {}", fmt::join(c.controllers, ", "), [&] {
        std::vector<std::string> m;
        for (auto mode : c.modes) m.push_back(to_string(mode));
        return fmt::format("{}", fmt::join(m, ", "));
      }()));
  row("runs per case", std::to_string(c.runs));
  row("base seed", fmt::format("{} (run i of case C: stream_seed(base, C, i), SPEC 8)", c.seed));
  row("population, groups", fmt::format("{}, {} (phase 1)", run.population, run.groups));
  if (generations_run.empty()) {
    row("generations", fmt::format("{} + {} = {}", run.generations_phase1, run.generations_phase2, run.generations()));
  } else {  // an experiment of its own: the generations its runs made, which its budget may have ended early
    const auto [lo, hi] = std::minmax_element(generations_run.begin(), generations_run.end());
    row("generations run",
        fmt::format("{} (at most {} + {}{})", *lo == *hi ? std::to_string(*lo) : fmt::format("{} to {}", *lo, *hi),
                    run.generations_phase1, run.generations_phase2,
                    run.budgeted() ? ", or until the budget is spent" : ""));
  }
  row("crossover probability", fmt::format("phase 1: {}, phase 2: {}", run.crossover_phase1, run.crossover_phase2));
  row("SBX / PM distribution index", fmt::format("eta_c = {}, eta_m = {}", run.eta_c, run.eta_m));
  row("mutation probability (A13)",
      run.mutation_probability > 0 ? fmt::format("{}", run.mutation_probability) : "1 / number of mutable genes");
  row("episode", fmt::format("{} steps, H = {}", run.episode.max_steps, run.episode.target_score));
  row("Kohonen / hidden neurons", std::to_string(run.params.neurons));
  row("A1 axle", fmt::format("{} cm", run.robot.axle));
  row("A3 rays per IR sensor", std::to_string(run.robot.ir_rays));
  row("A4 walls occlude targets", run.robot.target_occlusion ? "yes" : "no");
  row("A7 test-maze budget", fmt::format("{} steps, stop at the target", c.test_steps));
  row("A26 learning before the test", to_string(c.test_learn));
  row("A20 Kohonen initialisation", run.params.kohonen_init == controllers::KohonenInit::small
                                        ? fmt::format("small (uniform in [0, {}])", run.params.kohonen_init_eps)
                                        : controllers::to_string(run.params.kohonen_init));
  row("A21 normalisation", controllers::to_string(run.params.normalise));
  row("A23 learning-rate schedule", controllers::to_string(run.params.alpha_schedule));
  row("A24 Kohonen mutation", run.params.kohonen_mutation ? "on" : "off");
  row("A25 neighbourhood", controllers::to_string(run.params.neighbourhood));
  row("A27 touch radius", fmt::format("{} cm", run.robot.touch_radius));
  row("A28 target sensing", engine::to_string(run.robot.target_sensing));
  row("A29 on contact", engine::to_string(run.episode.on_contact));
  row("A10/A22 winner rule",
      run.params.winner == controllers::WinnerRule::conscience
          ? fmt::format("conscience (C = {}, beta = {})", run.params.conscience_c, run.params.conscience_beta)
          : controllers::to_string(run.params.winner));
  row("A11 learning rate", fmt::format("alpha0 = {}, tau = {}", run.params.alpha0, run.params.tau));
  row("A12 write-back", run.params.lamarckian ? "Lamarckian" : "Baldwinian");
  row("A15 start points",
      run.starts == StartAssignment::inherit ? "inherit (offspring from its parent's start)" : "all");
  row("A16 Kohonen crossover (phase 2)", controllers::to_string(run.params.kohonen_crossover));
  row("A19 re-evaluate survivors", run.reevaluate_survivors ? "yes" : "no");
  training_rows(run, row);
  row("mazes", fmt::format("training `{}` ({} targets, {} starts), testing `{}`", run.maze_file,
                           run.maze.targets.size(), run.maze.starts.size(), c.testing_maze_file));
  row("adaptation study", c.adaptation_runs > 0
                              ? fmt::format("{} runs per mode and initial population, {} in the testing maze",
                                            c.adaptation_runs, c.adaptation_controller)
                              : "skipped");
  row("versions",
      fmt::format("evonav {}, Box2D {}, compiler {}", EVONAV_VERSION, engine::box2d_version(), __VERSION__));

  return md;
}

std::string table1_section(const ExperimentResults& r, bool paper_cases) {
  std::string md;
  const auto paper_mode = [&](Mode m) { return r.table1.count(m) > 0; };
  if (!paper_cases || (!paper_mode(Mode::soop_f1) && !paper_mode(Mode::soop_f2) && !paper_mode(Mode::moop))) return md;
  md += "\n## Table 1: final generation, over runs (median [25%, 75%])\n\n";
  md +=
      "| quantity | CPNC (ours) | CPNC (paper) | FFNC (ours) | FFNC (paper) | Wilcoxon CPNC vs FFNC (ours) | p (paper) "
      "|\n";
  md += "|---|---|---|---|---|---|---|\n";
  const PaperRow paper[] = {{Mode::soop_f1, "best F1, SOOP-F1", "0.7 [0.5, 0.7]", "0.7 [0.4, 0.7]", "not significant"},
                            {Mode::soop_f2, "best F2, SOOP-F2", "2.1 [1.6, 2.6]", "1.8 [1.55, 1.85]", "0.013"},
                            {Mode::moop, "S-measure, MOOP", "1.55 [0.95, 1.7]", "1.3 [0.85, 1.4]", "-"}};
  for (const auto& p : paper) {
    const auto it = r.table1.find(p.mode);
    if (it == r.table1.end()) continue;
    const auto& t = it->second;
    const auto get = [&](const char* k) { return t.values.count(k) ? median_iqr(t.values.at(k)) : std::string("-"); };
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} |\n", p.what, get("cpnc"), p.cpnc, get("ffnc"), p.ffnc,
                      t.values.size() == 2 ? pvalue(t.test) : "-", p.p);
  }
  md += "\nEvery value per run is in `tables/table1.csv`; the tests in `tables/wilcoxon.csv`.\n";

  return md;
}

std::string generalisation_section(const ExperimentConfig& c, const ExperimentResults& r, bool paper) {
  std::string md;
  md += "\n## Generalisation test (testing maze, start (5, 55) facing right, target (80, 10))\n\n";
  md += paper ? "| case | tested | reached the target | median steps to the target | paper |\n|---|---|---|---|---|\n"
              : "| case | tested | reached the target | median steps to the target |\n|---|---|---|---|\n";
  for (const auto& [name, tr] : r.reached) {
    std::vector<double> steps;
    for (const auto& t : r.tested) {
      if (t.case_name == name && t.reached) steps.push_back(t.steps);
    }
    const bool moop = name.find("moop") != std::string::npos;
    const bool f2 = name.find("soop-f2") != std::string::npos;
    // The paper's claims are about its two kinds; other kinds have none.
    const std::string kind = kind_of_case(c, name);
    const char* claim = kind == "cpnc"   ? (moop || f2 ? "reached (Figures 14, 15)" : "not reached (not shown)")
                        : kind == "ffnc" ? (moop || f2 ? "none reached" : "not reached (not shown)")
                                         : "-";
    md += fmt::format("| {} | {} ({}) | {} | {} |{}\n", name, tr.first, moop ? "combined front" : "best of each run",
                      tr.second, steps.empty() ? "-" : f3(trials::median(steps)),
                      paper ? fmt::format(" {} |", claim) : "");
  }
  md += "\nThe controllers that reached the target:\n\n";
  int listed = 0;
  for (const auto& t : r.tested) {
    if (!t.reached) continue;
    md += fmt::format("- {} run {} ({}): {} steps, path {:.1f} cm, training F1 {}, F2 {} - `{}`\n", t.case_name, t.run,
                      t.source, t.steps, t.path_length, f3(t.f1), f3(t.f2), t.genome_file);
    ++listed;
  }
  if (listed == 0) md += "- none\n";
  md += "\nEvery tested controller: `tables/generalisation.csv`.\n";
  if (r.maze_reach.size() > r.reached.size()) {
    md +=
        "\n### The generalisation suite\n\nThe same controllers, frozen in the same way, from every start of each maze "
        "of the suite (mazes/suite), beside the testing maze; 95% Wilson intervals.\n\n";
    md += trials::reach_markdown(r.maze_reach);
    md += "\nAs a table: `tables/suite.csv`.\n";
  }
  return md;
}

// A set split as the report names it: the set file's name and the split (the whole path, as the experiment was
// given it, is in experiment.json).
std::string split_name(const std::string& spec) {
  const auto colon = spec.rfind(':');
  if (colon == std::string::npos) return spec;
  return std::filesystem::path(spec.substr(0, colon)).filename().string() + spec.substr(colon);
}

std::string set_tests_section(const ExperimentConfig& c, const ExperimentResults& r) {
  std::string md;
  for (const auto& t : r.set_tests) {
    md += fmt::format(
        "\n## The test on {}\n\nThe same controllers{}, frozen as in the generalisation test, for {} steps from each "
        "maze's own start; 95% Wilson intervals. Every trial: `{}/trials.csv`.\n\n",
        split_name(t.spec),
        c.baselines.empty() ? "" : fmt::format(" and the baselines {}", fmt::join(c.baselines, ", ")), c.test_steps,
        t.folder);
    md += t.markdown;
  }
  return md;
}

std::string clustering_section(const ExperimentResults& r) {
  std::string md;
  if (!r.clustering.empty()) {
    md += "\n## Clustering (the Kohonen layer of the tested controllers, in their scored training episodes)\n\n";
    md +=
        "| case | controllers | classes used | classes used (>= 5% of the steps) | dead prototypes | top-class share | "
        "quantisation error | classes used in the test (>= 5%) |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& [name, k] : r.clustering) {
      md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", name, k.controllers, f3(k.used), f3(k.used_5pct),
                        f3(k.dead), f3(k.top_share), f3(k.quantisation_error), f3(k.test_used_5pct));
    }
    md +=
        "\nMedians over the controllers (combined front for moop, best of each run for soop). A class is a Kohonen "
        "neuron; it is used when it wins a step, dead when it wins none; the quantisation error is the mean distance "
        "from an input to its winner's prototype. Per controller: `tables/clustering.csv`; the distribution of "
        "classes used: `series/class_usage_CASE.csv`.\n";
  }

  return md;
}

std::string adaptation_section(const ExperimentResults& r) {
  std::string md;
  if (!r.adaptation_final_reach.empty()) {
    md += "\n## Adaptation study (CPNC evolved in the testing maze)\n\n";
    md +=
        "| mode | initial population | reached fraction, generation 1 | reached fraction, last generation "
        "|\n|---|---|---|---|\n";
    for (const auto& [name, final_reach] : r.adaptation_final_reach) {
      const auto dash = name.rfind('-');
      md += fmt::format("| {} | {} | {} | {} |\n", name.substr(0, dash), name.substr(dash + 1),
                        f3(r.adaptation_start_reach.at(name)), f3(final_reach));
    }
    md +=
        "\nMedians over runs of the share of the population that touched the target in its scored episode. "
        "Paper (4.4): the pre-trained populations reach the target almost from the start; the random ones far less.\n";
  }

  return md;
}

std::string figures_section(const ReportExtras& x) {
  std::string md;
  md += "\n## Figures\n\n";
  if (x.gnuplot_missing) {
    md +=
        "gnuplot was not found, so the charts were not drawn. Their scripts and data are in `figures/` and `series/`: "
        "install gnuplot (`apt-get install gnuplot-nox`) and run `cd figures && for f in *.gp; do gnuplot \"$f\"; "
        "done`.\n\n";
  }
  for (const auto& f : x.figures) {
    if (f.drawn) {
      md += fmt::format("**{}**\n\n![{}]({})\n\n", f.caption, f.caption, f.file);
    } else {
      md += fmt::format("**{}**: not drawn (script `{}`)\n\n", f.caption, f.file.substr(0, f.file.size() - 4) + ".gp");
    }
  }

  return md;
}

std::string differences_section(const ExperimentConfig& c, const ExperimentResults& r) {
  std::string md;
  md += "## Where our numbers differ from the paper\n\n";
  md +=
      "The mazes are reconstructions (A18) and SPEC.md fixes what the paper leaves open, so exact agreement is not "
      "expected; the comparisons above show the differences as they are. ";
  // The compared pair is the config's first two controllers (the paper's CPNC and FFNC by default).
  const auto t1 = r.table1.find(Mode::moop);
  if (c.controllers.size() >= 2 && t1 != r.table1.end() && t1->second.values.count(c.controllers[0]) &&
      t1->second.values.count(c.controllers[1])) {
    md += fmt::format("Median S-measure: {} {} vs {} {} here, 1.55 vs 1.3 in the paper. ", upper(c.controllers[0]),
                      f3(trials::median(t1->second.values.at(c.controllers[0]))), upper(c.controllers[1]),
                      f3(trials::median(t1->second.values.at(c.controllers[1]))));
  }
  std::map<std::string, int> reached;  // per kind
  for (const auto& t : r.tested) reached[kind_of_case(c, t.case_name)] += t.reached ? 1 : 0;
  std::string counts;
  for (std::size_t i = 0; i < c.controllers.size(); ++i) {
    counts += i == 0 ? "" : i + 1 == c.controllers.size() ? " and " : ", ";
    counts += fmt::format("{} {}", reached[c.controllers[i]], upper(c.controllers[i]));
  }
  md += fmt::format(
      "In the testing maze {} controllers reached the target (paper: CPNCs from MOOP and SOOP-F2 did, no "
      "FFNC did).\n",
      counts);
  return md;
}

// "ffnc, elman by cmaes on progress, fresh mazes every generation, 100000 episodes a run".
std::string own_title(const ExperimentConfig& c) {
  const auto& run = c.run;
  std::string t = fmt::format("{} by {}", fmt::join(c.controllers, ", "), run.algorithm);
  if (run.mode == Mode::soop && !run.episode.objectives.empty()) t += " on " + run.episode.objectives.front();
  if (!run.fresh_mazes.empty()) t += ", fresh mazes every generation";
  if (run.budget_episodes > 0) t += fmt::format(", {} episodes a run", run.budget_episodes);
  return t;
}

std::string share(int k, int n, double lo, double hi) {
  return fmt::format("{:.1f}% [{:.1f}, {:.1f}]", n ? 100.0 * k / n : 0.0, 100.0 * lo, 100.0 * hi);
}

// The best run of a case in a split's per-run reach, or nullptr.
const trials::RunReachRow* best_run(const SetTest& t, const std::string& case_name) {
  const trials::RunReachRow* best = nullptr;
  for (const auto& run : t.runs) {
    if (run.case_name == case_name && (!best || run.reached * best->trials > best->reached * run.trials)) best = &run;
  }
  return best;
}

// Per split tested: each evolved case's pooled reach and its best run against each baseline, with 95% Wilson
// intervals; "above" and "below" only where the intervals do not overlap.
std::string against_baselines(const ExperimentConfig& c, const ExperimentResults& r) {
  std::string md;
  const auto is_baseline = [&](const std::string& kind) {
    return std::find(c.baselines.begin(), c.baselines.end(), kind) != c.baselines.end();
  };
  for (const auto& t : r.set_tests) {
    std::vector<const trials::GroupRow*> baselines, evolved;
    for (const auto& g : t.cases) (is_baseline(g.kind) ? baselines : evolved).push_back(&g);
    md += fmt::format("On `{}` ({} mazes):", split_name(t.spec), t.mazes);
    for (const auto* b : baselines)
      md += fmt::format(" the baseline {} reached {};", b->case_name, share(b->reached, b->trials, b->low, b->high));
    for (const auto* e : evolved) {
      md += fmt::format(" {}'s tested controllers reached {} of their {} trials", e->case_name,
                        share(e->reached, e->trials, e->low, e->high), e->trials);
      if (const auto* best = best_run(t, e->case_name)) {
        md +=
            fmt::format(", its best run ({}) {}", best->run, share(best->reached, best->trials, best->low, best->high));
        for (const auto* b : baselines) {
          const char* where = best->low > b->high   ? "above"
                              : best->high < b->low ? "below"
                                                    : "not distinguishable from";
          md += fmt::format(", {} {}", where, b->case_name);
        }
      }
      md += ";";
    }
    md.back() = '.';
    md += " Intervals are 95% Wilson intervals; above or below means the intervals do not overlap.\n\n";
  }
  return md;
}

// The paper's procedure on the paper's maze: the reports whose title, Table 1 and comparisons are the paper's.
bool paper_experiment(const ExperimentConfig& c) {
  const auto& run = c.run;
  return run.algorithm == "nsga2" && run.mode != Mode::soop && run.fresh_mazes.empty() && run.training_mazes.empty() &&
         !run.budgeted();
}

}  // namespace

std::string report_markdown(const ExperimentConfig& c, const ExperimentResults& r, const ReportExtras& x) {
  const bool paper = paper_experiment(c);
  std::string md;
  if (paper) {
    md += "# evonav experiment report\n\n";
    md += fmt::format(
        "Reproduction of Moshaiov & Zadok, *On the Generalization Capability of Evolved Counter-propagation "
        "Neuro-controllers for Robot Navigation*, with evonav {}. Preset `{}`; wall time {:.1f} s on {} "
        "threads.\n\n",
        EVONAV_VERSION, c.preset, x.wall_seconds, x.threads);
  } else {
    md += fmt::format("# evonav experiment report: {}\n\n", own_title(c));
    md += fmt::format(
        "An experiment of evonav {} beyond the paper's procedure (its setup below). Preset `{}`; wall time {:.1f} s "
        "on {} threads.\n\n",
        EVONAV_VERSION, c.preset, x.wall_seconds, x.threads);
    md += against_baselines(c, r);
  }
  if (!x.command.empty()) md += fmt::format("Command: `{}`\n\n", x.command);

  md += setup_section(c, paper ? std::vector<int>{} : r.generations_run);
  md += table1_section(r, paper);
  md += generalisation_section(c, r, paper);
  md += set_tests_section(c, r);
  md += clustering_section(r);
  md += adaptation_section(r);
  md += figures_section(x);
  if (paper) md += differences_section(c, r);
  return md;
}

}  // namespace evonav::study
