#include "study/study.hpp"

#include "evolution/config_file.hpp"
#include "evolution/run.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/number.hpp"
#include "study/compare.hpp"
#include "study/episode_views.hpp"
#include "study/report.hpp"
#include "trials/statistics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <set>
#include <tuple>

namespace evonav::study {

namespace fs = std::filesystem;
using evolution::Mode;
using io::InputError;
using io::JsonFields;
using io::number;

namespace {

// Seconds of CPU per estimated control step of a whole run (evaluation, NSGA-II, files); only --dry-run and the
// first summary line use it. A lone paper-preset run measures 0.43e-6 here, but round 1 of the reproduction study
// (1,200 runs of 30 readings, two at a time on 2 cores) took 0.85e-6 per estimated step: longer episodes (touch
// radius, on_contact stop) and two runs sharing the memory bus.
constexpr double kSecondsPerStep = 0.85e-6;

std::string variant_dir(const std::string& dir, const std::string& label) {
  return (fs::path(dir) / "variants" / label).string();
}

std::string run_store(const std::string& dir, const evolution::EvolutionConfig& c) {
  return (fs::path(dir) / "runs" / evolution::config_hash(c)).string();
}

bool label_ok(const std::string& s) {
  return !s.empty() && s.size() <= 64 && s.front() != '.' && std::all_of(s.begin(), s.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.';
  });
}

}  // namespace

StudyPlan load_plan(const nlohmann::json& j, const std::string& file,
                    const std::function<ExperimentConfig(const std::string& preset)>& base) {
  const JsonFields f(j, file);
  f.only({"name", "preset", "runs", "seed", "adaptation", "figures", "log", "alpha", "reach_share", "base", "variants",
          "comment"});
  StudyPlan p;
  p.name = f.string_or("name", p.name);
  const std::string preset = f.string_or("preset", "paper");
  p.runs = static_cast<int>(f.integer_or("runs", p.runs, 1, 10000));
  p.seed = f.unsigned_or("seed", p.seed);
  p.adaptation = f.boolean_or("adaptation", p.adaptation);
  p.figures = f.boolean_or("figures", p.figures);
  p.log = f.string_or("log", p.log);
  if (p.log != "summary" && p.log != "full")
    f.fail("log", fmt::format("'{}' is unknown (allowed: summary, full)", p.log));
  p.rules.alpha = f.number_or("alpha", p.rules.alpha, 1e-9, 0.5);
  p.rules.reach_share = f.number_or("reach_share", p.rules.reach_share, 0.0, 1.0);
  nlohmann::json common = nlohmann::json::object();
  if (f.has("base")) common = f.object("base").json();
  const auto& vs = f.require("variants");
  if (!vs.is_array() || vs.empty())
    f.fail("variants", "expected a non-empty array of {\"label\", \"override\"} objects");
  const ExperimentConfig preset_config = base(preset);
  std::set<std::string> labels;
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const JsonFields v(vs[i], file, fmt::format("variants[{}]", i));
    v.only({"label", "override", "training_maze", "testing_maze", "comment"});
    StudyVariant sv;
    sv.label = v.string("label");
    if (!label_ok(sv.label)) {
      v.fail("label",
             fmt::format("'{}' is not a folder name (allowed: letters, digits, '-', '_', '.'; at most 64)", sv.label));
    }
    if (!labels.insert(sv.label).second) v.fail("label", fmt::format("'{}' names two variants", sv.label));
    nlohmann::json patch = common;
    if (v.has("override")) {
      const auto& o = v.object("override").json();
      for (const char* key : {"runs", "seed", "adaptation_runs"}) {
        if (o.contains(key))
          v.fail("override", fmt::format("'{}' is the plan's to set (plan fields runs, seed, adaptation)", key));
      }
      patch.merge_patch(o);
    }
    if (v.has("training_maze")) {
      if (patch.contains("run") && !patch["run"].is_object()) {
        v.fail("override", fmt::format("run: expected an object, got {}", io::preview(patch["run"])));
      }
      patch["run"]["maze_file"] = v.path("training_maze");
      patch["run"].erase("maze");
    }
    if (v.has("testing_maze")) {
      patch["testing_maze_file"] = v.path("testing_maze");
      patch.erase("testing_maze");
    }
    sv.override = patch;
    sv.config = experiment_from_json(patch, fmt::format("{}: variants[{}] ({})", file, i, sv.label), preset_config);
    sv.config.runs = p.runs;
    sv.config.seed = p.seed;
    if (!p.adaptation) sv.config.adaptation_runs = 0;
    validate(sv.config, fmt::format("{}: variants[{}] ({})", file, i, sv.label));
    for (const auto& r : training_runs(sv.config, "")) {  // each case's run, with its own kind and mode
      if (r.index == 1) evolution::validate(r.config, fmt::format("{}: variants[{}] ({}): run", file, i, sv.label));
    }
    p.variants.push_back(std::move(sv));
  }
  return p;
}

nlohmann::json to_json(const StudyPlan& p) {
  nlohmann::json j;
  j["name"] = p.name;
  j["runs"] = p.runs;
  j["seed"] = p.seed;
  j["adaptation"] = p.adaptation;
  j["figures"] = p.figures;
  j["log"] = p.log;
  j["alpha"] = p.rules.alpha;
  j["reach_share"] = p.rules.reach_share;
  j["variants"] = nlohmann::json::array();
  for (const auto& v : p.variants) j["variants"].push_back({{"label", v.label}, {"override", v.override}});
  return j;
}

std::vector<RunRef> study_runs(const StudyPlan& p, const std::string& dir) {
  std::vector<RunRef> refs;
  std::set<std::string> seen;
  for (const auto& v : p.variants) {
    for (auto r : training_runs(v.config, variant_dir(dir, v.label))) {
      r.dir = run_store(dir, r.config);
      if (seen.insert(r.dir).second) refs.push_back(std::move(r));
    }
  }
  return refs;
}

StudyEstimate estimate_study(const StudyPlan& p, const std::string& dir) {
  StudyEstimate e;
  for (const auto& v : p.variants)
    e.runs += static_cast<int>(v.config.controllers.size() * v.config.modes.size()) * v.config.runs;
  const auto refs = study_runs(p, dir);
  e.distinct = static_cast<int>(refs.size());
  for (const auto& r : refs) {
    if (evolution::run_complete(r.dir)) {
      ++e.done;
      continue;
    }
    e.cpu_seconds += evolution::estimated_steps(r.config) * kSecondsPerStep;
    const auto* kind = controllers::KindRegistry::instance().find(r.config.controller);
    const double genes = kind ? kind->gene_count(r.config.params) : 200;
    // population.json, front.json and checkpoint.json hold the population (about 20 bytes a gene), summary.csv a
    // line per generation; generations.csv a line per evaluation with log = full.
    e.bytes += 3.0 * r.config.population * (genes * 20.0 + 600.0) + 250.0 * r.config.generations() +
               (p.log == "full" ? 60.0 * r.config.population * r.config.generations() : 0.0);
  }
  return e;
}

namespace {

// The link a variant's training run folder is (into the study's runs/), relative to the folder it is in.
fs::path run_link_target(const std::string& dir, const RunRef& r) {
  return fs::relative(run_store(dir, r.config), fs::path(r.dir).parent_path());
}

// Throws InputError when the folder of variant `v` holds what another plan made: a run link to another run, a
// file or folder where the link goes, or an experiment of other settings.
void check_variant_folder(const StudyVariant& v, const std::string& dir) {
  const auto vdir = variant_dir(dir, v.label);
  for (const auto& r : training_runs(v.config, vdir)) {
    const fs::path link(r.dir);
    const fs::path target = run_link_target(dir, r);
    std::error_code ec;
    if (fs::is_symlink(fs::symlink_status(link, ec))) {
      if (fs::read_symlink(link, ec) == target) continue;
      throw InputError(
          fmt::format("{}: links to {}, but the plan's variant '{}' needs {}; the variant's settings "
                      "changed: choose another label or remove {}",
                      r.dir, fs::read_symlink(link, ec).string(), v.label, target.string(), vdir));
    }
    if (fs::exists(fs::symlink_status(link, ec))) {
      throw InputError(fmt::format("{}: exists and is not a link into {}/runs", r.dir, dir));
    }
  }
  check_experiment_folder(v.config, vdir);
}

}  // namespace

bool run_study(const StudyPlan& p, const std::string& dir, const ExperimentHooks& hooks) {
  ExperimentHooks h = hooks;
  h.log_evaluations = p.log == "full";
  // Everything the plan finds in an existing study folder is checked before anything is written.
  const auto runs = study_runs(p, dir);
  for (const auto& r : runs) check_run_folder(r, "", dir);
  for (const auto& v : p.variants) check_variant_folder(v, dir);
  io::make_folder(dir);
  io::make_folder((fs::path(dir) / "runs").string());
  io::write_file_atomic((fs::path(dir) / "plan.json").string(), to_json(p).dump(2) + "\n");
  if (!run_runs(runs, "training", h)) return false;
  for (const auto& v : p.variants) {
    const auto vdir = variant_dir(dir, v.label);
    for (const auto& r : training_runs(v.config, vdir)) {
      const fs::path link(r.dir);
      std::error_code ec;
      if (fs::is_symlink(fs::symlink_status(link, ec))) continue;  // checked above
      fs::create_directories(link.parent_path());
      fs::create_directory_symlink(run_link_target(dir, r), link);
    }
    // The variant's own experiment: its training runs are complete (linked), so this writes experiment.json and
    // runs.csv and runs its adaptation study, if any.
    ExperimentHooks vh = h;
    vh.linked_runs = (fs::path(dir) / "runs").string();
    if (!run_experiment(v.config, vdir, vh)) return false;
  }
  return true;
}

namespace {

MetricRow metric_row(const CaseTable& t) {
  MetricRow r;
  const auto get = [&](const char* k) { return t.values.count(k) ? t.values.at(k) : std::vector<double>{}; };
  const auto c = get("cpnc"), f = get("ffnc");
  if (!c.empty())
    r.cpnc_median = trials::median(c), r.cpnc_q1 = trials::quantile(c, 0.25), r.cpnc_q3 = trials::quantile(c, 0.75);
  if (!f.empty())
    r.ffnc_median = trials::median(f), r.ffnc_q1 = trials::quantile(f, 0.25), r.ffnc_q3 = trials::quantile(f, 0.75);
  r.p = t.test.p;
  r.rank_biserial = trials::rank_biserial(t.test, c.size(), f.size());
  return r;
}

}  // namespace

std::pair<int, int> pooled_reach(const std::map<std::string, std::pair<int, int>>& m, const std::string& kind) {
  std::pair<int, int> out{0, 0};
  for (const char* mode : {"moop", "soop-f2"}) {
    const auto it = m.find(kind + "-" + mode);
    if (it == m.end()) continue;
    out.first += it->second.first;
    out.second += it->second.second;
  }
  return out;
}

double reach_share(std::pair<int, int> nr) { return nr.first > 0 ? static_cast<double>(nr.second) / nr.first : 0.0; }

std::vector<VariantResult> analyse_study(const StudyPlan& p, const std::string& dir, const AnalysisProgress& progress,
                                         const std::function<bool()>& should_stop, const VariantHook& on_variant) {
  std::vector<VariantResult> rows;
  for (std::size_t i = 0; i < p.variants.size(); ++i) {
    const auto& v = p.variants[i];
    const auto vdir = variant_dir(dir, v.label);
    const auto step = [&](const std::string& what) {
      if (progress) progress(fmt::format("variant {}/{} {}: {}", i + 1, p.variants.size(), v.label, what));
    };
    const auto res = analyse_experiment(v.config, vdir, step, should_stop);
    ReportExtras extras;
    extras.command = fmt::format("evonav study (variant {})", v.label);
    if (on_variant) on_variant(v, vdir, res, extras);
    const auto md = report_markdown(v.config, res, extras);
    io::write_file_atomic((fs::path(vdir) / "report.md").string(), md);
    write_report_html(vdir, md, "evonav study variant " + v.label, experiment_viewer(v.config, vdir, res));
    VariantResult r;
    r.label = v.label;
    if (res.table1.count(Mode::moop)) r.s = metric_row(res.table1.at(Mode::moop));
    if (res.table1.count(Mode::soop_f1)) r.f1 = metric_row(res.table1.at(Mode::soop_f1));
    if (res.table1.count(Mode::soop_f2)) r.f2 = metric_row(res.table1.at(Mode::soop_f2));
    if (res.clustering.count("cpnc-moop")) {
      r.classes_5pct = res.clustering.at("cpnc-moop").used_5pct;
      r.dead = res.clustering.at("cpnc-moop").dead;
    }
    r.reach = res.reached;
    for (const auto& row : res.maze_reach) {
      if (row.maze == v.config.testing_maze_file) continue;
      auto& [n, k] = r.suite[row.case_name];
      n += row.trials;
      k += row.reached;
    }
    for (const auto& run : training_runs(v.config, vdir)) {
      if (!fs::exists(fs::path(run.dir) / "validation.csv")) continue;
      const io::CsvTable gap(generalisation_gap_csv(run.dir), run.dir + ": gap");
      if (gap.rows() == 0) continue;
      auto& g = r.gaps[run.case_name];
      g.gap_f2.push_back(gap.number(gap.rows() - 1, gap.column("gap_f2")));
      g.validation_f2.push_back(gap.number(gap.rows() - 1, gap.column("validation_f2")));
      g.validation_reached.push_back(gap.number(gap.rows() - 1, gap.column("validation_reached")));
    }
    rows.push_back(std::move(r));
  }
  // Holm across the variants, one family per finding.
  for (auto member : {&VariantResult::s, &VariantResult::f1, &VariantResult::f2}) {
    std::vector<double> ps;
    for (const auto& r : rows) ps.push_back((r.*member).p);
    const auto adj = trials::holm(ps);
    for (std::size_t i = 0; i < rows.size(); ++i) (rows[i].*member).p_holm = adj[i];
  }
  for (auto& r : rows) {
    auto& v = r.verdicts;
    v.f1_equal = r.f1.p >= p.rules.alpha;
    v.f2 = r.f2.cpnc_median > r.f2.ffnc_median && r.f2.p_holm < p.rules.alpha;
    v.s = r.s.cpnc_median > r.s.ffnc_median;
    const auto c = pooled_reach(r.reach, "cpnc"), f = pooled_reach(r.reach, "ffnc");
    v.reach = c.first > 0 && reach_share(c) >= p.rules.reach_share && reach_share(c) > reach_share(f);
    v.ffnc = r.reach.count("ffnc-moop") && r.reach.at("ffnc-moop").second == 0;
  }
  if (should_stop && should_stop()) throw trials::Interrupted("study analysis");
  io::write_file_atomic((fs::path(dir) / "study.csv").string(), study_csv(rows));
  const auto md = study_markdown(p, rows);
  io::write_file_atomic((fs::path(dir) / "study.md").string(), md);
  write_report_html(dir, md, "evonav study", {});
  return rows;
}

}  // namespace evonav::study
