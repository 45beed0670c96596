#include "trials/trials.hpp"

#include "evolution/config_file.hpp"
#include "evolution/epochs.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/training.hpp"
#include "io/csv.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"
#include "io/number.hpp"
#include "io/random.hpp"
#include "trials/statistics.hpp"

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

namespace evonav::trials {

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

// The OOD reference of genome `tg`: the episodes of its run's sample epoch (a genome of a run folder), else every
// start of its training maze (--training-maze, or the one its environment names).
OodReference training_reference(std::size_t gi, const std::vector<TrialGenome>& genomes, const TrialOptions& options,
                                const TrainingMazes& training) {
  const auto& tg = genomes[gi];
  const auto env = trial_environment(tg.genome, options);
  if (!tg.run || options.training_maze) return ood_reference(tg.genome, env, training.of(gi, options));
  const auto& c = *tg.run;
  const int generation =
      tg.genome.origin && tg.genome.origin->generation >= 1 ? tg.genome.origin->generation : c.generations();
  const auto schedule = evolution::prepare_fresh(evolution::training_schedule(c));
  const auto mazes = evolution::episode_mazes(schedule, generation);  // a fresh run's are made again here
  std::vector<ReferenceEpisode> episodes;
  for (const auto& e : evolution::scored_episodes(schedule, generation, -1))
    episodes.push_back({&mazes[static_cast<std::size_t>(e.maze)], e.pose});
  return ood_reference(tg.genome, env, episodes);
}

}  // namespace

TrainingMazes load_training_mazes(const std::vector<TrialGenome>& genomes, const TrialOptions& options) {
  TrainingMazes out;
  out.refs.resize(genomes.size());
  if (options.training_maze) return out;
  for (std::size_t gi = 0; gi < genomes.size(); ++gi) {
    const auto& tg = genomes[gi];
    const bool ood_from_run = options.ood && tg.run;
    if (!(options.learn == evolution::TestLearn::training || (options.ood && !ood_from_run))) continue;
    const auto e = trial_environment(tg.genome, options);
    if (e.training_maze.empty()) {
      throw InputError(fmt::format("{}: names no training maze for {} (give --training-maze)", tg.file,
                                   options.ood ? "the OOD measure" : "--learn training"));
    }
    // A genome's training maze is found as its file names it, else beside the genome file or in a folder above it.
    out.refs[gi] = mazes::resolve_maze_ref(e.training_maze, tg.file.substr(0, tg.file.rfind('#')));
    if (!out.mazes.count(out.refs[gi])) {
      try {
        out.mazes.emplace(out.refs[gi], mazes::load_maze_ref(out.refs[gi], e.robot.radius));
      } catch (const InputError& err) {
        throw InputError(fmt::format("{}: its training maze: {}", tg.file, err.what()));
      }
    }
  }
  return out;
}

const mazes::Maze& TrainingMazes::of(std::size_t genome, const TrialOptions& options) const {
  return options.training_maze ? *options.training_maze : mazes.at(refs.at(genome));
}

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
  const auto training = load_training_mazes(genomes, options);
  std::vector<OodReference> references(options.ood ? genomes.size() : 0);
  tbb::parallel_for(std::size_t{0}, references.size(),
                    [&](std::size_t gi) { references[gi] = training_reference(gi, genomes, options, training); });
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
    const mazes::Maze& train = options.training_maze || options.learn == evolution::TestLearn::training
                                   ? training.of(job.genome, options)
                                   : m.maze;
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

}  // namespace evonav::trials
