#include "evolution/epochs.hpp"

#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <tbb/parallel_for.h>

#include <exception>
#include <functional>

namespace evonav::evolution {

bool plain_run(const EvolutionConfig& c) {
  return c.training_mazes.empty() && c.fresh_mazes.empty() && !c.start_sampling().varied();
}

EpochSample epoch_sample(const EvolutionConfig& c, int epoch, const std::set<std::string>* excluded, const Band* band) {
  EpochSample s;
  if (!c.fresh_mazes.empty()) {
    const auto own = excluded
                         ? std::set<std::string>{}
                         : fresh_exclusions(c.fresh_mazes, c.validation_mazes.mazes, c.robot.radius, "fresh_mazes");
    const auto& kept = excluded ? *excluded : own;
    std::function<bool(const mazes::Maze&)> keep;
    Band recorded;
    if (c.curriculum.enabled()) {
      if (!band) {  // a replay: the level the run recorded for this generation
        if (epoch < 0 || epoch >= static_cast<int>(c.curriculum_levels.size())) {
          throw io::InputError(
              fmt::format("curriculum: no recorded level for generation {} (the run folder's "
                          "curriculum.csv gives {})",
                          epoch + 1, c.curriculum_levels.size()));
        }
        const auto bands = curriculum_bands(c.curriculum, c.fresh_mazes, c.seed, kept, c.robot.radius);
        recorded = bands.at(static_cast<std::size_t>(c.curriculum_levels[static_cast<std::size_t>(epoch)]));
        band = &recorded;
      }
      keep = [&](const mazes::Maze& m) { return band->holds(difficulty(m, c.curriculum.measure)); };
    }
    s.made = fresh_sample(c.fresh_mazes, c.mazes_per_evaluation, c.seed, epoch, kept, c.robot.radius, keep);
    // Each maze's poses come from streams of its own (seed, epoch, maze), so they are made side by side.
    // A failure is raised for the first maze that fails, as in a serial loop.
    s.poses.resize(s.made.size());
    s.fields = mazes::shared_fields(s.made, c.robot.radius, c.robot.touch_radius);
    std::vector<std::exception_ptr> errors(s.made.size());
    tbb::parallel_for(std::size_t{0}, s.made.size(), [&](std::size_t m) {
      try {
        s.poses[m] = slot_poses(s.made[m], static_cast<int>(m), c.start_slots(), c.start_sampling(), c.seed, epoch,
                                s.fields[m].get());
      } catch (...) {
        errors[m] = std::current_exception();
      }
    });
    for (const auto& e : errors) {
      if (e) std::rethrow_exception(e);
    }
    for (int m = 0; m < static_cast<int>(s.made.size()); ++m) s.mazes.push_back(m);
    return s;
  }
  const std::vector<mazes::Maze> one =
      c.training_mazes.empty() ? std::vector<mazes::Maze>{c.maze} : std::vector<mazes::Maze>{};
  const auto& mazes = c.training_mazes.empty() ? one : c.training_mazes.mazes;
  s.mazes =
      maze_sample(c.maze_schedule, static_cast<int>(mazes.size()), c.mazes_per_evaluation_or_all(), c.seed, epoch);
  if (plain_run(c)) return s;
  for (const int m : s.mazes) {
    s.poses.push_back(
        slot_poses(mazes[static_cast<std::size_t>(m)], m, c.start_slots(), c.start_sampling(), c.seed, epoch));
  }
  return s;
}

std::vector<mazes::Maze> episode_mazes(const EvolutionConfig& c, int generation) {
  if (c.fresh_mazes.empty()) return c.training_set();
  return epoch_sample(c, sample_epoch(c.maze_schedule, c.maze_rotate_every, generation)).made;
}

std::vector<EvalEpisode> sample_episodes(const EvolutionConfig& c, const EpochSample& sample, int generation,
                                         int slot) {
  const int slots = c.start_slots();
  std::vector<EvalEpisode> out;
  const auto add = [&](std::size_t k, int s) {
    out.push_back({sample.mazes[k], s, sample.poses[k][static_cast<std::size_t>(s)]});
  };
  if (c.groups_by == GroupsBy::maze && generation <= c.generations_phase1 && slot >= 0) {
    for (int s = 0; s < slots; ++s) add(static_cast<std::size_t>(slot) % sample.mazes.size(), s);
    return out;
  }
  for (std::size_t k = 0; k < sample.mazes.size(); ++k) {
    if (c.starts == StartAssignment::all || slot < 0) {
      for (int s = 0; s < slots; ++s) add(k, s);
    } else {
      add(k, slot % slots);
    }
  }
  return out;
}

std::vector<EvalEpisode> scored_episodes(const EvolutionConfig& c, int generation, int slot) {
  if (plain_run(c)) {
    std::vector<EvalEpisode> out;
    const int slots = c.start_slots();
    for (int s = 0; s < slots; ++s) {
      const bool mine = c.starts == StartAssignment::all || slot < 0 || s == slot % slots;
      if (mine) out.push_back({0, s, start_pose(c.maze, s)});
    }
    return out;
  }
  return sample_episodes(c, epoch_sample(c, sample_epoch(c.maze_schedule, c.maze_rotate_every, generation)), generation,
                         slot);
}

}  // namespace evonav::evolution
