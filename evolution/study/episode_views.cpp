#include "evolution/study/episode_views.hpp"

#include "evolution/config_file.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome_file.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace evonav::study {

namespace {

namespace fs = std::filesystem;

std::string case_of(const evolution::Genome& g) {
  return g.origin && !g.origin->case_name.empty() ? g.origin->case_name : g.kind;
}

std::string stem(const std::string& file) { return fs::path(file).stem().string(); }

ViewerEpisode trial_episode(const TrialGenome& g, const TrialMaze& m, const Trial& t, const TrialOptions& options) {
  ViewerEpisode e;
  e.group = case_of(g.genome);
  e.label = fmt::format("{} | {} from start {} | {} after {} steps", g.file, stem(m.file), t.start,
                        engine::to_string(t.episode.end), t.episode.steps);
  e.maze = m.file;
  e.robot = trial_environment(g.genome, options).robot;
  e.max_steps = options.steps;
  e.episode = t.episode;
  return e;
}

}  // namespace

ViewerData trial_viewer(const std::vector<TrialGenome>& genomes, const std::vector<TrialMaze>& mazes,
                        const TrialOptions& options) {
  ViewerData data;
  if (genomes.empty()) return data;
  const std::size_t per = trial_count(genomes, mazes) / genomes.size();  // each genome's trials are contiguous
  const std::size_t quota = std::max<std::size_t>(1, kViewerMaxTrials / genomes.size());
  TrialOptions recorded = options;
  recorded.record = true;
  recorded.ood = false;  // the page shows no OOD measure
  recorded.on_progress = nullptr;
  recorded.run_units = nullptr;
  // Every trial in one run when they all fit (the training mazes read once), else each genome's first `quota`.
  const bool all = per <= quota;
  for (std::size_t g = 0; g < (all ? 1 : genomes.size()) && data.episodes.size() < kViewerMaxTrials; ++g) {
    recorded.first = all ? 0 : g * per;
    recorded.count = all ? per * genomes.size() : quota;
    for (const auto& t : run_trials(genomes, mazes, recorded)) {
      data.mazes.emplace(mazes[t.maze].file, mazes[t.maze].maze);
      add_episode(data, trial_episode(genomes[t.genome], mazes[t.maze], t, options));
    }
  }
  return data;
}

ViewerData experiment_viewer(const ExperimentConfig& c, const std::string& out, const ExperimentResults& results) {
  ViewerData data;
  data.mazes.emplace(c.run.maze_file, c.run.maze);
  data.mazes.emplace(c.testing_maze_file, c.testing_maze);
  for (const auto& pf : results.path_figures) {
    ViewerEpisode e;
    e.group = "figures";
    e.label = pf.title;
    e.maze = pf.testing ? c.testing_maze_file : c.run.maze_file;
    e.figure = "figures/" + pf.file;
    e.robot = c.run.robot;
    e.max_steps = pf.testing ? c.test_steps : c.run.episode.max_steps;
    e.episode = path_figure_episode(c, out, pf);
    add_episode(data, std::move(e));
  }
  std::vector<TrialGenome> genomes;
  for (const auto& t : results.tested) {
    genomes.push_back({t.genome_file, evolution::load_genome((fs::path(out) / t.genome_file).string())});
  }
  const std::vector<TrialMaze> mazes{{c.testing_maze_file, c.testing_maze, {0}, std::nullopt}};
  auto options = generalisation_options(c);
  options.record = true;
  const auto trials = run_trials(genomes, mazes, options);
  for (const auto& t : trials) {
    auto e = trial_episode(genomes[t.genome], mazes[0], t, options);
    const auto& tc = results.tested[t.genome];
    e.group = tc.case_name;
    e.label = fmt::format("{} run {} ({}) | training F1 {:.3f} F2 {:.3f} | {} after {} steps", tc.case_name, tc.run,
                          tc.source, tc.f1, tc.f2, tc.end, t.episode.steps);
    add_episode(data, std::move(e));
  }
  return data;
}

RunView run_viewer(const std::string& run_dir) {
  const auto config_file = (fs::path(run_dir) / "config.json").string();
  if (!fs::is_regular_file(config_file) || !fs::is_regular_file(fs::path(run_dir) / "front.json")) {
    throw io::InputError(fmt::format("{}: not a run folder (it needs config.json and front.json)", run_dir));
  }
  const auto c = evolution::config_from_json(io::read_json_file(config_file), config_file);
  const auto genomes = collect_trial_genomes(run_dir);
  RunView v;
  v.data.mazes.emplace(c.maze_file, c.maze);
  v.markdown = fmt::format(
      "# evonav run {}\n\n{} controllers, mode {}, seed {}, training maze `{}`. Each is replayed "
      "in the viewer from its own start, as it was scored.\n\n",
      fs::path(run_dir).filename().string(), c.controller, evolution::to_string(c.mode), c.seed, c.maze_file);
  v.markdown += "| controller | F1 | F2 | start | episode F1 | episode F2 | end |\n|---|---|---|---|---|---|---|\n";
  for (const auto& g : genomes) {
    const int start = g.genome.origin && g.genome.origin->start >= 0 ? g.genome.origin->start : 0;
    auto options = c.episode_options();
    options.record = true;
    ViewerEpisode e;
    e.group = fs::path(run_dir).filename().string();
    e.maze = c.maze_file;
    e.robot = c.robot;
    e.max_steps = options.max_steps;
    e.episode = evolution::run_genome(g.genome, c.maze, c.robot, evolution::start_pose(c.maze, start), options,
                                      evolution::scored_after_learning(g.genome));
    const auto name = fs::path(g.file).filename().string();
    e.label = fmt::format("{} | start {} | F1 {:.3f} F2 {:.3f}", name, start, e.episode.f1, e.episode.f2);
    const double f1 = g.genome.objectives ? g.genome.objectives->f1 : e.episode.f1;
    const double f2 = g.genome.objectives ? g.genome.objectives->f2 : e.episode.f2;
    v.markdown += fmt::format("| {} | {:.3f} | {:.3f} | {} | {:.3f} | {:.3f} | {} |\n", name, f1, f2, start,
                              e.episode.f1, e.episode.f2, engine::to_string(e.episode.end));
    add_episode(v.data, std::move(e));
  }
  return v;
}

}  // namespace evonav::study
