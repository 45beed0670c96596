#include "evolution/study/trials.hpp"

#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/study/statistics.hpp"
#include "evolution/training.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/number.hpp"
#include "io/random.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <numeric>
#include <sstream>
#include <tuple>

namespace evonav::study {

namespace fs = std::filesystem;
using evolution::Environment;
using io::InputError;
using io::number;

Environment trial_environment(const evolution::Genome& g, const TrialOptions& options) {
  Environment e = options.environment ? *options.environment : (g.environment ? *g.environment : Environment{});
  if (options.robot) e.robot = *options.robot;
  if (options.noise) engine::set_noise(e.robot, *options.noise);
  return e;
}

namespace {

struct Job {
  std::size_t genome, maze;
  int start = -1;  // index, or -1 for the maze's pose
};

std::string family_of(const mazes::Maze& m) { return m.generator ? m.generator->family : "file"; }

std::string case_of(const evolution::Genome& g) {
  return g.origin && !g.origin->case_name.empty() ? g.origin->case_name : g.kind;
}

// Every (genome, maze, start) of the test, genome-major, each start checked against its maze.
std::vector<Job> trial_jobs(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes) {
  std::vector<Job> jobs;
  for (std::size_t gi = 0; gi < genomes.size(); ++gi) {
    for (std::size_t mi = 0; mi < mazes.size(); ++mi) {
      const auto& m = mazes[mi];
      if (m.pose) {
        jobs.push_back({gi, mi, -1});
        continue;
      }
      std::vector<int> starts = m.starts;
      if (starts.empty()) {
        for (int s = 0; s < static_cast<int>(m.maze.starts.size()); ++s) starts.push_back(s);
      }
      for (int s : starts) {
        if (s < 0 || s >= static_cast<int>(m.maze.starts.size())) {
          throw InputError(
              fmt::format("{}: start {} does not exist (the maze has {} starts)", m.file, s, m.maze.starts.size()));
        }
        jobs.push_back({gi, mi, s});
      }
    }
  }
  return jobs;
}

}  // namespace

std::vector<Trial> run_trials(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes,
                              const TrialOptions& options) {
  std::vector<Job> jobs = trial_jobs(genomes, mazes);
  if (options.run_units) {
    TrialOptions here = options;
    here.run_units = nullptr;
    return options.run_units(genomes, mazes, here, jobs.size());
  }
  if (options.count != static_cast<std::size_t>(-1)) {
    if (options.first > jobs.size() || options.count > jobs.size() - options.first) {
      throw InputError(
          fmt::format("trials {}..{} asked of {}", options.first, options.first + options.count, jobs.size()));
    }
    jobs = std::vector<Job>(jobs.begin() + static_cast<std::ptrdiff_t>(options.first),
                            jobs.begin() + static_cast<std::ptrdiff_t>(options.first + options.count));
  }
  // The training mazes TestLearn::training and the OOD references need, read once per file.
  const bool own_training = (options.learn == evolution::TestLearn::training || options.ood) && !options.training_maze;
  // A genome's training maze is found as its file names it, else beside the genome file or in a folder above it.
  std::map<std::string, mazes::Maze> training;
  std::vector<std::string> training_ref(genomes.size());
  if (own_training) {
    for (std::size_t gi = 0; gi < genomes.size(); ++gi) {
      const auto& tg = genomes[gi];
      const auto e = trial_environment(tg.genome, options);
      if (e.training_maze.empty()) {
        throw InputError(fmt::format("{}: names no training maze for {} (give --training-maze)", tg.file,
                                     options.ood ? "the OOD measure" : "--learn training"));
      }
      training_ref[gi] = evolution::resolve_maze_ref(e.training_maze, tg.file.substr(0, tg.file.rfind('#')));
      if (!training.count(training_ref[gi]))
        training.emplace(training_ref[gi], evolution::load_maze_ref(training_ref[gi], e.robot.radius));
    }
  }
  const auto training_of = [&](std::size_t gi) -> const mazes::Maze& {
    return options.training_maze ? *options.training_maze : training.at(training_ref[gi]);
  };
  std::vector<OodReference> references(options.ood ? genomes.size() : 0);
  tbb::parallel_for(std::size_t{0}, references.size(), [&](std::size_t gi) {
    const auto env = trial_environment(genomes[gi].genome, options);
    references[gi] = ood_reference(genomes[gi].genome, env, training_of(gi));
  });
  std::vector<Trial> trials(jobs.size());
  std::atomic<int> done{0};
  std::atomic<bool> stopped{false};
  std::mutex mu;
  tbb::parallel_for(std::size_t{0}, jobs.size(), std::size_t{1}, [&](std::size_t i) {
    if (stopped || (options.should_stop && options.should_stop())) {
      stopped = true;
      return;
    }
    const Job& job = jobs[i];
    const auto& g = genomes[job.genome].genome;
    const auto& m = mazes[job.maze];
    const Environment env = trial_environment(g, options);
    engine::EpisodeOptions test(env.episode);
    engine::EpisodeOptions learn = test;  // an Interact #a of the training episode's length and rules
    if (env.robot.noisy()) {
      const auto trial = io::stream_seed(options.seed, "trial", job.genome, job.maze);
      const auto s = static_cast<std::uint64_t>(job.start + 1);
      test.noise_seed = io::stream_seed(trial, "scored", s);
      learn.noise_seed = io::stream_seed(trial, "learn", s);
    }
    test.max_steps = options.steps;
    test.stop_on_touch = true;
    test.record = options.record;
    std::vector<controllers::Inputs> inputs;
    if (options.ood) test.inputs = &inputs;
    const engine::Pose start = m.pose ? *m.pose : evolution::start_pose(m.maze, job.start);
    const mazes::Maze& train =
        options.training_maze || options.learn == evolution::TestLearn::training ? training_of(job.genome) : m.maze;
    Trial& t = trials[i];
    t.genome = job.genome;
    t.maze = job.maze;
    t.start = job.start >= 0 ? std::to_string(job.start)
                             : fmt::format("{},{},{}", number(start.x), number(start.y),
                                           number(start.heading * 180.0 / std::numbers::pi));
    t.episode = evolution::test_genome(g, m.maze, start, test, train, learn, env.robot, options.learn);
    if (options.ood) t.ood = ood_of(inputs, t.episode.quantisation_error, references[job.genome]);
    const int n = ++done;
    if (options.on_progress) {
      std::lock_guard lock(mu);
      options.on_progress(n, static_cast<int>(jobs.size()));
    }
  });
  if (stopped) throw Interrupted("test interrupted");
  return trials;
}

std::size_t trial_count(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes) {
  return trial_jobs(genomes, mazes).size();
}

namespace {

bool is_run_folder(const fs::path& p) {
  return fs::is_regular_file(p / "config.json") && fs::is_regular_file(p / "front.json");
}

// The members of a population.json or front.json, each under the environment of the run's config.json beside it.
std::vector<TrialGenome> members_of(const fs::path& file) {
  const auto config = file.parent_path() / "config.json";
  std::optional<Environment> env;
  if (fs::is_regular_file(config))
    env = evolution::environment_of(evolution::config_from_json(io::read_json_file(config.string()), config.string()));
  const auto j = io::read_json_file(file.string());
  if (!j.is_object() || !j.contains("individuals") || !j.at("individuals").is_array())
    throw InputError(fmt::format("{}: not a population file (no \"individuals\" array)", file.string()));
  std::vector<TrialGenome> out;
  const auto& all = j.at("individuals");
  for (std::size_t i = 0; i < all.size(); ++i) {
    auto g = evolution::genome_from_json(all[i], fmt::format("{}: individuals[{}]", file.string(), i));
    if (!g.environment) g.environment = env;
    out.push_back({fmt::format("{}#{}", file.string(), i), std::move(g)});
  }
  return out;
}

// A run folder's controllers: its final front for a MOOP run, its best_f1.json and best_f2.json for a SOOP run.
std::vector<TrialGenome> run_genomes(const fs::path& dir) {
  const auto config = io::read_json_file((dir / "config.json").string());
  const auto mode = config.is_object() && config.contains("mode") && config["mode"].is_string()
                        ? config["mode"].get<std::string>()
                        : std::string();
  if (mode == "moop") return members_of(dir / "front.json");
  std::vector<TrialGenome> out;
  for (const auto* f : {"best_f1.json", "best_f2.json"}) {
    const auto p = (dir / f).string();
    out.push_back({p, evolution::load_genome(p)});
  }
  return out;
}

}  // namespace

std::vector<TrialGenome> collect_trial_genomes(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(fmt::format("{}: no such file or folder", path));
  if (fs::is_directory(path) && is_run_folder(path)) return run_genomes(path);
  if (!fs::is_directory(path)) {
    const auto j = io::read_json_file(path);
    if (j.is_object() && j.contains("individuals")) return members_of(path);
    return {{path, evolution::load_genome(path)}};
  }
  std::vector<std::string> files;
  std::vector<fs::path> runs;
  if (fs::exists(fs::path(path) / "experiment.json")) {
    // An experiment folder: the controllers its report names (its generalisation table).
    const auto table = (fs::path(path) / "tables" / "generalisation.csv").string();
    const auto csv = io::read_csv(table);
    if (csv.header().size() < 4 || csv.header()[3] != "genome") {
      throw InputError(fmt::format("{}:1: not a generalisation table (its fourth column is not 'genome')", table));
    }
    for (std::size_t r = 0; r < csv.rows(); ++r) {
      if (csv.cell(r, 3).empty()) throw InputError(fmt::format("{}: no genome file in the row", csv.where(r, 3)));
      files.push_back((fs::path(path) / csv.cell(r, 3)).string());
    }
  } else {
    // A folder: its genome files, and the controllers of the run folders in it (not their other files).
    for (auto it = fs::recursive_directory_iterator(path); it != fs::recursive_directory_iterator(); ++it) {
      if (it->is_directory() && is_run_folder(it->path())) {
        runs.push_back(it->path());
        it.disable_recursion_pending();
      } else if (it->is_regular_file() && it->path().extension() == ".json") {
        files.push_back(it->path().string());
      }
    }
    std::sort(files.begin(), files.end());
    std::sort(runs.begin(), runs.end());
    if (files.empty() && runs.empty())
      throw InputError(fmt::format("{}: the folder holds no genome files (*.json) or run folders", path));
  }
  std::vector<TrialGenome> out;
  for (const auto& f : files) out.push_back({f, evolution::load_genome(f)});
  for (const auto& r : runs) {
    for (auto& g : run_genomes(r)) out.push_back(std::move(g));
  }
  return out;
}

std::pair<double, double> wilson_interval(int k, int n, double z) {
  if (n <= 0) return {0.0, 0.0};
  const double p = static_cast<double>(k) / n, z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::string trials_csv(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes,
                       const std::vector<Trial>& trials) {
  // Objectives besides F1 and F2 (of genomes evolved with them) add a column each, empty where a trial lacks it.
  std::vector<std::string> extra;
  for (const auto& t : trials) {
    for (const auto& [name, value] : t.episode.extra) {
      if (std::find(extra.begin(), extra.end(), name) == extra.end()) extra.push_back(name);
    }
  }
  // Mazes with measures (a test over a maze set) add their family and difficulty.
  const bool difficulty = std::any_of(mazes.begin(), mazes.end(), [](const TrialMaze& m) { return m.maze.measures; });
  std::string csv = "genome,kind,case,run,seed,maze,start,end,steps,first_touch_step,f1,f2,classes_used,path_length";
  for (const auto& name : extra) csv += "," + io::csv_cell(name);
  if (difficulty) csv += ",family,shortest_path_cm,min_clearance_cm,turns,line_of_sight,free_area_fraction";
  const bool ood = std::any_of(trials.begin(), trials.end(), [](const Trial& t) { return t.ood.has_value(); });
  if (ood) csv += ",ood_median,ood_p90,qe_ratio";
  csv += "\n";
  for (const auto& t : trials) {
    const auto& g = genomes[t.genome].genome;
    const auto c = engine::cluster_stats(t.episode);
    // The start is always quoted (a pose holds commas); names are quoted when they need it.
    csv +=
        fmt::format("{},{},{},{},{},{},\"{}\",{},{},{},{},{},{},{}", io::csv_cell(genomes[t.genome].file), g.kind,
                    io::csv_cell(case_of(g)), io::csv_cell(g.origin ? g.origin->run : ""),
                    g.origin ? std::to_string(g.origin->seed) : "", io::csv_cell(mazes[t.maze].file), t.start,
                    engine::to_string(t.episode.end), t.episode.steps, t.episode.first_touch_step, number(t.episode.f1),
                    number(t.episode.f2), c.valid ? std::to_string(c.used) : "", number(t.episode.path_length));
    for (const auto& name : extra) {
      const auto it =
          std::find_if(t.episode.extra.begin(), t.episode.extra.end(), [&](const auto& e) { return e.first == name; });
      csv += "," + (it == t.episode.extra.end() ? std::string() : number(it->second));
    }
    if (difficulty) {
      const auto& m = mazes[t.maze].maze;
      csv += "," + io::csv_cell(family_of(m));
      if (m.measures) {
        const auto& x = *m.measures;
        csv += fmt::format(",{},{},{},{},{}", number(x.shortest_path_cm), number(x.min_clearance_cm), x.turns,
                           x.line_of_sight ? 1 : 0, number(x.free_area_fraction));
      } else {
        csv += ",,,,,";
      }
    }
    if (ood) {
      csv += t.ood ? fmt::format(",{},{},{}", number(t.ood->median), number(t.ood->p90),
                                 t.ood->qe_ratio < 0 ? std::string() : number(t.ood->qe_ratio))
                   : ",,,";
    }
    csv += "\n";
  }
  return csv;
}

std::vector<ReachRow> reach_summary(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes,
                                    const std::vector<Trial>& trials) {
  std::map<std::pair<std::string, std::size_t>, std::pair<int, int>> counts;
  for (const auto& t : trials) {
    auto& [n, r] = counts[{case_of(genomes[t.genome].genome), t.maze}];
    ++n;
    r += t.reached() ? 1 : 0;
  }
  std::vector<ReachRow> rows;
  for (const auto& [key, nr] : counts) {
    ReachRow row{key.first, mazes[key.second].file, nr.first, nr.second};
    std::tie(row.low, row.high) = wilson_interval(nr.second, nr.first);
    rows.push_back(row);
  }
  return rows;
}

namespace {

// A reach table's header and rows: the case, a second column (maze or run), trials, reached, share and the Wilson
// interval, as CSV and as markdown.
std::string reach_csv_header(const std::string& second) {
  return "case," + second + ",trials,reached,share,wilson_low,wilson_high\n";
}
std::string reach_csv_line(const std::string& case_name, const std::string& second, int trials, int reached, double low,
                           double high) {
  return fmt::format("{},{},{},{},{},{},{}\n", io::csv_cell(case_name), io::csv_cell(second), trials, reached,
                     number(trials ? static_cast<double>(reached) / trials : 0.0), number(low), number(high));
}
std::string reach_md_header(const std::string& second) {
  return "| case | " + second + " | trials | reached | share | 95% Wilson interval |\n|---|---|---:|---:|---:|---|\n";
}
std::string reach_md_line(const std::string& case_name, const std::string& second, int trials, int reached, double low,
                          double high) {
  return fmt::format("| {} | {} | {} | {} | {:.1f}% | [{:.1f}%, {:.1f}%] |\n", case_name, second, trials, reached,
                     trials ? 100.0 * reached / trials : 0.0, 100.0 * low, 100.0 * high);
}

}  // namespace

std::string reach_csv(const std::vector<ReachRow>& rows) {
  std::string csv = reach_csv_header("maze");
  for (const auto& r : rows) csv += reach_csv_line(r.case_name, r.maze, r.trials, r.reached, r.low, r.high);
  return csv;
}

std::string reach_markdown(const std::vector<ReachRow>& rows) {
  std::string md = reach_md_header("maze");
  for (const auto& r : rows) md += reach_md_line(r.case_name, r.maze, r.trials, r.reached, r.low, r.high);
  return md;
}

std::vector<RunReachRow> reach_by_run(const std::vector<TrialGenome>& genomes, const std::vector<Trial>& trials) {
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> counts;
  for (const auto& t : trials) {
    const auto& g = genomes[t.genome];
    const std::string run =
        g.genome.origin ? fmt::format("{} (seed {})", g.genome.origin->run, g.genome.origin->seed) : "genome " + g.file;
    auto& [n, r] = counts[{case_of(g.genome), run}];
    ++n;
    r += t.reached() ? 1 : 0;
  }
  std::vector<RunReachRow> rows;
  for (const auto& [key, nr] : counts) {
    RunReachRow row{key.first, key.second, nr.first, nr.second};
    std::tie(row.low, row.high) = wilson_interval(nr.second, nr.first);
    rows.push_back(row);
  }
  return rows;
}

bool cases_span_runs(const std::vector<RunReachRow>& rows) {
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].case_name == rows[i - 1].case_name) return true;  // sorted by case, then run
  }
  return false;
}

std::string run_reach_csv(const std::vector<RunReachRow>& rows) {
  std::string csv = reach_csv_header("run");
  for (const auto& r : rows) csv += reach_csv_line(r.case_name, r.run, r.trials, r.reached, r.low, r.high);
  return csv;
}

std::string run_reach_markdown(const std::vector<RunReachRow>& rows) {
  std::string md = reach_md_header("run");
  for (const auto& r : rows) md += reach_md_line(r.case_name, r.run, r.trials, r.reached, r.low, r.high);
  return md;
}

namespace {

// Each maze's quartile (1..4) of a measure over the mazes, and the labels "Q1 [lo, hi]".
std::pair<std::vector<int>, std::vector<std::string>> quartiles(const std::vector<double>& values) {
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const double q1 = quantile(values, 0.25), q2 = quantile(values, 0.5), q3 = quantile(values, 0.75);
  std::vector<int> bin;
  for (double v : values) bin.push_back(v <= q1 ? 1 : v <= q2 ? 2 : v <= q3 ? 3 : 4);
  const double edges[5] = {sorted.empty() ? 0 : sorted.front(), q1, q2, q3, sorted.empty() ? 0 : sorted.back()};
  std::vector<std::string> labels;
  for (int k = 0; k < 4; ++k) labels.push_back(fmt::format("Q{} [{:.3g}, {:.3g}]", k + 1, edges[k], edges[k + 1]));
  return {bin, labels};
}

}  // namespace

std::vector<GroupRow> grouped_reach(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes,
                                    const std::vector<Trial>& trials) {
  std::vector<double> path, gap;
  for (const auto& m : mazes) {
    path.push_back(m.maze.measures ? m.maze.measures->shortest_path_cm : 0.0);
    gap.push_back(m.maze.measures ? m.maze.measures->min_clearance_cm : 0.0);
  }
  const auto [path_bin, path_label] = quartiles(path);
  const auto [gap_bin, gap_label] = quartiles(gap);
  const bool ood = std::any_of(trials.begin(), trials.end(), [](const Trial& t) { return t.ood.has_value(); });
  std::vector<double> far;
  for (const auto& t : trials) far.push_back(t.ood ? t.ood->median : 0.0);
  const auto [far_bin, far_label] = quartiles(far);
  // (grouping order, group, case) -> kind, trials, reached
  std::map<std::tuple<int, std::string, std::string>, std::tuple<std::string, int, int>> counts;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const auto& t = trials[i];
    const auto& g = genomes[t.genome].genome;
    const auto c = case_of(g);
    std::vector<std::pair<int, std::string>> keys = {{0, "all"},
                                                     {1, family_of(mazes[t.maze].maze)},
                                                     {2, path_label[path_bin[t.maze] - 1]},
                                                     {3, gap_label[gap_bin[t.maze] - 1]}};
    if (ood) keys.push_back({4, far_label[far_bin[i] - 1]});
    for (const auto& [order, group] : keys) {
      auto& [kind, n, r] = counts[{order, group, c}];
      kind = g.kind;
      ++n;
      r += t.reached() ? 1 : 0;
    }
  }
  static const char* names[] = {"case", "family", "shortest_path_quartile", "clearance_quartile", "ood_quartile"};
  std::vector<GroupRow> rows;
  for (const auto& [key, v] : counts) {
    GroupRow row{names[std::get<0>(key)], std::get<1>(key), std::get<0>(v),
                 std::get<2>(key),        std::get<1>(v),   std::get<2>(v)};
    std::tie(row.low, row.high) = wilson_interval(row.reached, row.trials);
    rows.push_back(row);
  }
  return rows;
}

std::string grouped_csv(const std::vector<GroupRow>& rows) {
  std::string csv = "grouping,group,kind,case,trials,reached,share,wilson_low,wilson_high\n";
  for (const auto& r : rows) {
    csv += fmt::format(
        "{},{},{},{},{},{},{},{},{}\n", r.grouping, io::csv_cell(r.group), r.kind, io::csv_cell(r.case_name), r.trials,
        r.reached, number(r.trials ? static_cast<double>(r.reached) / r.trials : 0.0), number(r.low), number(r.high));
  }
  return csv;
}

std::string grouped_markdown(const std::vector<GroupRow>& rows) {
  static const std::pair<const char*, const char*> titles[] = {
      {"case", "By case"},
      {"family", "By maze family"},
      {"shortest_path_quartile", "By shortest path (quartiles over the mazes, cm)"},
      {"clearance_quartile", "By narrowest gap (quartiles over the mazes, cm)"},
      {"ood_quartile",
       "By distance of the inputs from the training ones (quartiles over the trials of the OOD median)"}};
  std::string md;
  for (const auto& [grouping, title] : titles) {
    if (std::none_of(rows.begin(), rows.end(), [&](const GroupRow& r) { return r.grouping == grouping; })) continue;
    md += fmt::format(
        "## {}\n\n| group | case | kind | trials | reached | share | 95% Wilson interval |\n"
        "|---|---|---|---:|---:|---:|---|\n",
        title);
    for (const auto& r : rows) {
      if (r.grouping != grouping) continue;
      md += fmt::format("| {} | {} | {} | {} | {} | {:.1f}% | [{:.1f}%, {:.1f}%] |\n", r.group, r.case_name, r.kind,
                        r.trials, r.reached, r.trials ? 100.0 * r.reached / r.trials : 0.0, 100.0 * r.low,
                        100.0 * r.high);
    }
    md += "\n";
  }
  return md;
}

std::vector<std::pair<std::string, std::string>> reach_by_value(const std::vector<TrialGenome>& genomes,
                                                                const std::vector<Trial>& trials,
                                                                const std::vector<double>& values,
                                                                const std::string& column, int bins) {
  std::map<std::string, std::vector<std::size_t>> by_kind;  // kind -> its trials
  for (std::size_t i = 0; i < trials.size(); ++i) by_kind[genomes[trials[i].genome].genome.kind].push_back(i);
  std::vector<std::pair<std::string, std::string>> out;
  for (auto& [kind, idx] : by_kind) {
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    const int n = std::max(1, std::min(bins, static_cast<int>(idx.size())));
    std::string csv = column + ",share,wilson_low,wilson_high\n";
    for (int b = 0; b < n; ++b) {
      const std::size_t lo = idx.size() * b / n, hi = idx.size() * (b + 1) / n;
      std::vector<double> v;
      int reached = 0;
      for (std::size_t k = lo; k < hi; ++k) {
        v.push_back(values[idx[k]]);
        reached += trials[idx[k]].reached() ? 1 : 0;
      }
      const int count = static_cast<int>(hi - lo);
      const auto [wl, wh] = wilson_interval(reached, count);
      csv += fmt::format("{},{},{},{}\n", number(quantile(v, 0.5)), number(static_cast<double>(reached) / count),
                         number(wl), number(wh));
    }
    out.emplace_back(kind, csv);
  }
  return out;
}

std::map<std::string, std::pair<int, int>> reach_by_kind(const std::vector<TrialGenome>& genomes,
                                                         const std::vector<Trial>& trials) {
  std::map<std::string, std::pair<int, int>> out;
  for (const auto& t : trials) {
    auto& [n, k] = out[genomes[t.genome].genome.kind];
    ++n;
    k += t.reached() ? 1 : 0;
  }
  return out;
}

}  // namespace evonav::study
