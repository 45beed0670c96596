#include "evolution/epochs.hpp"

#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <tbb/parallel_for.h>

#include <exception>
#include <functional>
#include <memory>
#include <stdexcept>

namespace evonav::evolution {

TrainingSchedule prepare_fresh(TrainingSchedule t) {
  if (!t.is_fresh() || t.excluded) return t;
  auto excluded =
      std::make_shared<const std::set<std::string>>(fresh_exclusions(*t.fresh, *t.validation, t.radius, "fresh_mazes"));
  t.bands = std::make_shared<const std::vector<Band>>(
      t.curriculum->enabled() ? curriculum_bands(*t.curriculum, *t.fresh, t.seed, *excluded, t.radius)
                              : std::vector<Band>{});
  t.excluded = std::move(excluded);
  return t;
}

EpochSample epoch_sample(const TrainingSchedule& t, int epoch, const Band* band) {
  EpochSample s;
  if (t.is_fresh()) {
    if (!t.excluded) throw std::logic_error("epoch_sample: a fresh run's schedule needs prepare_fresh first");
    const auto& kept = *t.excluded;
    std::function<bool(const mazes::Maze&)> keep;
    Band recorded;
    if (t.curriculum->enabled()) {
      if (!band) {  // a replay: the level the run recorded for this generation
        const auto& levels = *t.curriculum_levels;
        if (epoch < 0 || epoch >= static_cast<int>(levels.size())) {
          throw io::InputError(
              fmt::format("curriculum: no recorded level for generation {} (the run folder's "
                          "curriculum.csv gives {})",
                          epoch + 1, levels.size()));
        }
        recorded = t.bands->at(static_cast<std::size_t>(levels[static_cast<std::size_t>(epoch)]));
        band = &recorded;
      }
      keep = [&](const mazes::Maze& m) { return band->holds(difficulty(m, t.curriculum->measure)); };
    }
    // A curriculum reads each maze's difficulty from its measures; the episodes need only its walls.
    s.made = fresh_sample(*t.fresh, t.mazes_per_evaluation, t.seed, epoch, kept, t.radius, keep,
                          keep ? mazes::Measured::all : mazes::Measured::walls);
    // Each maze's poses come from streams of its own (seed, epoch, maze), so they are made side by side.
    // A failure is raised for the first maze that fails, as in a serial loop.
    s.poses.resize(s.made.size());
    s.fields = mazes::shared_fields(s.made, t.radius, t.touch_radius);
    std::vector<std::exception_ptr> errors(s.made.size());
    tbb::parallel_for(std::size_t{0}, s.made.size(), [&](std::size_t m) {
      try {
        s.poses[m] = slot_poses(s.made[m], static_cast<int>(m), t.slots, t.starts, t.seed, epoch, s.fields[m].get());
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
      t.training->empty() ? std::vector<mazes::Maze>{*t.maze} : std::vector<mazes::Maze>{};
  const auto& mazes = t.training->empty() ? one : *t.training;
  s.mazes =
      maze_sample(t.maze_schedule, static_cast<int>(mazes.size()), t.mazes_per_evaluation_or_all(), t.seed, epoch);
  if (t.plain()) return s;
  for (const int m : s.mazes) {
    s.poses.push_back(slot_poses(mazes[static_cast<std::size_t>(m)], m, t.slots, t.starts, t.seed, epoch));
  }
  return s;
}

std::vector<mazes::Maze> episode_mazes(const TrainingSchedule& t, int generation) {
  if (!t.is_fresh()) return t.training_set();
  return epoch_sample(t, t.epoch_of(generation)).made;
}

std::vector<EvalEpisode> sample_episodes(const TrainingSchedule& t, const EpochSample& sample, int generation,
                                         int slot) {
  std::vector<EvalEpisode> out;
  const auto add = [&](std::size_t k, int s) {
    out.push_back({sample.mazes[k], s, sample.poses[k][static_cast<std::size_t>(s)]});
  };
  if (t.groups_by == GroupsBy::maze && generation <= t.phase1_generations && slot >= 0) {
    for (int s = 0; s < t.slots; ++s) add(static_cast<std::size_t>(slot) % sample.mazes.size(), s);
    return out;
  }
  for (std::size_t k = 0; k < sample.mazes.size(); ++k) {
    if (t.assignment == StartAssignment::all || slot < 0) {
      for (int s = 0; s < t.slots; ++s) add(k, s);
    } else {
      add(k, slot % t.slots);
    }
  }
  return out;
}

std::vector<EvalEpisode> scored_episodes(const TrainingSchedule& t, int generation, int slot) {
  if (t.plain()) {
    std::vector<EvalEpisode> out;
    for (int s = 0; s < t.slots; ++s) {
      const bool mine = t.assignment == StartAssignment::all || slot < 0 || s == slot % t.slots;
      if (mine) out.push_back({0, s, start_pose(*t.maze, s)});
    }
    return out;
  }
  return sample_episodes(t, epoch_sample(t, t.epoch_of(generation)), generation, slot);
}

}  // namespace evonav::evolution
