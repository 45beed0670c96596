#include "study/episode_views.hpp"

#include "evolution/config_file.hpp"
#include "evolution/epochs.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/genome_file.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <numbers>

namespace evonav::study {

namespace {

namespace fs = std::filesystem;

std::string case_of(const evolution::Genome& g) {
  return g.origin && !g.origin->case_name.empty() ? g.origin->case_name : g.kind;
}

std::string stem(const std::string& file) { return fs::path(file).stem().string(); }

ViewerEpisode trial_episode(const trials::TrialGenome& g, const trials::TrialMaze& m, const trials::Trial& t,
                            const trials::TrialOptions& options) {
  ViewerEpisode e;
  e.group = case_of(g.genome);
  e.label = fmt::format("{} | {} from start {} | {} after {} steps", g.file, stem(m.file), t.start,
                        engine::to_string(t.episode.end), t.episode.steps);
  e.maze = m.file;
  e.robot = trials::trial_environment(g.genome, options).robot;
  e.max_steps = options.steps;
  e.episode = t.episode;
  return e;
}

}  // namespace

ViewerData trial_viewer(const std::vector<trials::TrialGenome>& genomes, const std::vector<trials::TrialMaze>& mazes,
                        const trials::TrialOptions& options, std::size_t max_steps) {
  ViewerData data;
  data.max_steps = max_steps > 0 ? max_steps : kTestViewerSteps;
  if (genomes.empty()) return data;
  const std::size_t per = trials::trial_count(genomes, mazes) / genomes.size();  // each genome's trials are contiguous
  // As many whole trials as the page's steps hold, shared out over the genomes.
  const std::size_t fit =
      std::min(kViewerMaxTrials,
               data.max_steps / (static_cast<std::size_t>(std::max(1, options.steps)) + 1));  // + the start pose
  const std::size_t quota = std::max<std::size_t>(1, fit / genomes.size());
  trials::TrialOptions recorded = options;
  recorded.record = true;
  recorded.ood = false;  // the page shows no OOD measure
  recorded.on_progress = nullptr;
  recorded.run_units = nullptr;
  // Every trial in one run when they all fit (the training mazes read once), else each genome's first `quota`.
  const bool all = per <= quota;
  for (std::size_t g = 0; g < (all ? 1 : genomes.size()) && data.episodes.size() < kViewerMaxTrials; ++g) {
    recorded.first = all ? 0 : g * per;
    recorded.count = all ? per * genomes.size() : quota;
    for (const auto& t : trials::run_trials(genomes, mazes, recorded)) {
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
  std::vector<trials::TrialGenome> genomes;
  for (const auto& t : results.tested) {
    genomes.push_back({t.genome_file, evolution::load_genome((fs::path(out) / t.genome_file).string())});
  }
  const std::vector<trials::TrialMaze> mazes{{c.testing_maze_file, c.testing_maze, {0}, std::nullopt}};
  auto options = generalisation_options(c);
  options.record = true;
  const auto trials = trials::run_trials(genomes, mazes, options);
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

namespace {

// The name the page gives maze m of an episode list: its label in the training list, a fresh maze's own name, or
// the one maze's file.
std::string training_name(const evolution::EvolutionConfig& c, const std::vector<mazes::Maze>& mazes, int m) {
  if (!c.training_mazes.empty()) return c.training_mazes.sources[static_cast<std::size_t>(m)];
  return c.fresh_mazes.empty() ? c.maze_file : mazes[static_cast<std::size_t>(m)].name;
}

// One controller's scored episodes replayed into `v`; returns the replayed F1 and F2, taken over the mazes as the
// run takes them (mean over a maze's episodes, then the run's aggregate over the mazes).
std::pair<double, double> replay_scored(const evolution::EvolutionConfig& c, const trials::TrialGenome& g, RunView& v) {
  const int generation =
      g.genome.origin && g.genome.origin->generation >= 1 ? g.genome.origin->generation : c.generations();
  const int slot = g.genome.origin ? std::max(0, g.genome.origin->start) : 0;
  const auto schedule = evolution::prepare_fresh(evolution::training_schedule(c));
  const bool varied = !schedule.plain() && schedule.starts.varied();
  auto options = c.episode_options();
  options.record = true;
  std::map<int, std::vector<std::pair<double, double>>> by_maze;
  const auto mazes = evolution::episode_mazes(schedule, generation);
  for (const auto& ep : evolution::scored_episodes(schedule, generation, slot)) {
    const auto& maze = mazes[static_cast<std::size_t>(ep.maze)];
    ViewerEpisode e;
    e.group = fs::path(g.file).filename().string();
    e.maze = training_name(c, mazes, ep.maze);
    e.robot = c.robot;
    e.max_steps = options.max_steps;
    e.episode =
        evolution::run_genome(g.genome, maze, c.robot, ep.pose, options, evolution::scored_after_learning(g.genome));
    e.label = fmt::format("{} | generation {} | {} from start slot {}{} | F1 {:.3f} F2 {:.3f}", e.group, generation,
                          e.maze, ep.slot,
                          varied ? fmt::format(" (drawn pose {:.1f}, {:.1f}, {:.0f} deg)", ep.pose.x, ep.pose.y,
                                               ep.pose.heading * 180.0 / std::numbers::pi)
                                 : "",
                          e.episode.f1, e.episode.f2);
    by_maze[ep.maze].push_back({e.episode.f1, e.episode.f2});
    v.data.mazes.emplace(e.maze, maze);
    add_episode(v.data, std::move(e));
  }
  std::vector<std::pair<double, double>> means;
  for (const auto& [m, eps] : by_maze) {
    double f1 = 0.0, f2 = 0.0;
    for (const auto& [a, b] : eps) f1 += a / eps.size(), f2 += b / eps.size();
    means.push_back({f1, f2});
  }
  double f1 = c.aggregate == evolution::Aggregate::min ? means.front().first : 0.0;
  double f2 = c.aggregate == evolution::Aggregate::min ? means.front().second : 0.0;
  for (const auto& [a, b] : means) {
    if (c.aggregate == evolution::Aggregate::min) {
      f1 = std::min(f1, a), f2 = std::min(f2, b);
    } else {
      f1 += a / means.size(), f2 += b / means.size();
    }
  }
  return {f1, f2};
}

// Over several mazes a learning kind's replays (each from the stored genome, in one episode) are the scored episodes
// only without write-back under `reset`: a Lamarckian genome holds what one maze (or the mean of them) taught, and
// `carry` and `learn_first` scored with weights learnt in the other episodes.
std::string learning_note(const evolution::EvolutionConfig& c) {
  const auto* kind = controllers::KindRegistry::instance().find(c.controller);
  if (!kind || !kind->learns() || c.mazes_per_evaluation_or_all() < 2) return "";
  using evolution::MazeLearning;
  if (c.maze_learning == MazeLearning::reset && !c.params.lamarckian) return "";
  const bool reset = c.maze_learning == MazeLearning::reset || c.maze_learning == MazeLearning::reset_mean;
  return fmt::format(
      "The kind learns in its lifetime, and each replay runs the stored genome in one episode alone. The run scored "
      "each maze {}, so the replayed objectives of a maze differ from the recorded ones{}.\n\n",
      reset ? "after an Interact #a there from the genome before the write-back"
            : "with the weights learnt in the evaluation's episodes before it",
      c.maze_learning == MazeLearning::reset ? " (all but the first maze's, whose learnt weights the genome holds)"
                                             : "");
}

}  // namespace

RunView run_viewer(const std::string& run_dir) {
  const auto config_file = (fs::path(run_dir) / "config.json").string();
  if (!fs::is_regular_file(config_file) || !fs::is_regular_file(fs::path(run_dir) / "front.json")) {
    throw io::InputError(fmt::format("{}: not a run folder (it needs config.json and front.json)", run_dir));
  }
  const auto c = evolution::config_from_file(config_file);
  const auto genomes = trials::collect_trial_genomes(run_dir);
  RunView v;
  v.markdown = fmt::format(
      "# evonav run {}\n\n{} controllers, mode {}, seed {}. Each is replayed in the episodes its recorded training "
      "objectives came from: the mazes that the sample epoch of its generation drew, from its start slot{}{}. The "
      "replayed F1 and F2 are taken over those episodes as the run takes them ({} over the mazes).{}\n\n",
      fs::path(run_dir).filename().string(), c.controller, evolution::to_string(c.mode), c.seed,
      c.starts == evolution::StartAssignment::all ? " (every slot, starts: all)" : "",
      c.start_sampling().varied() ? ", at the poses drawn for that epoch" : "",
      io::name_of(evolution::kAggregateNames, c.aggregate),
      c.robot.noisy() ? " The robot is noisy: the replays draw their own noise, not the streams the run scored with, "
                        "so their objectives differ from the recorded ones."
                      : "");
  v.markdown += learning_note(c);
  v.markdown +=
      "| controller | generation | training F1 | training F2 | validation F2 | replayed F1 | replayed F2 |\n"
      "|---|---|---|---|---|---|---|\n";
  for (const auto& g : genomes) {
    const auto [f1, f2] = replay_scored(c, g, v);
    const auto& o = g.genome.objectives;
    v.markdown += fmt::format("| {} | {} | {} | {} | {} | {:.3f} | {:.3f} |\n", fs::path(g.file).filename().string(),
                              g.genome.origin ? std::to_string(g.genome.origin->generation) : "",
                              o ? fmt::format("{:.3f}", o->f1) : "", o ? fmt::format("{:.3f}", o->f2) : "",
                              g.genome.validation ? fmt::format("{:.3f}", g.genome.validation->f2) : "", f1, f2);
  }
  return v;
}

}  // namespace evonav::study
