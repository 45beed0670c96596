// The episodes a run scores its individuals in, by generation: the sample epoch's mazes of the training list and
// the poses of their start slots (training.hpp gives the rules). Evolution draws them here, and so do the tools that
// replay what a genome was scored on (the viewer) or measure what it saw in training (the OOD reference).
#pragma once

#include "engine/pose.hpp"
#include "evolution/evaluate.hpp"
#include "evolution/schedule.hpp"
#include "mazes/distance_field.hpp"

#include <set>
#include <string>
#include <vector>

namespace evonav::evolution {

struct EpochSample {
  std::vector<int> mazes;                        // indices into the training list (TrainingSchedule::training_set)
  std::vector<std::vector<engine::Pose>> poses;  // per maze of the sample, per start slot (empty for a plain run)
  std::vector<mazes::Maze> made;                 // maze_schedule fresh: the epoch's mazes, which `mazes` index
  // maze_schedule fresh: their distance fields for the run's robot, made already where the start poses needed them
  std::vector<std::shared_ptr<const mazes::SharedDistanceField>> fields;
};
// `t` with a fresh run's exclusions and curriculum levels made (TrainingSchedule::excluded, ::bands); `t` as it is
// for a run without fresh mazes. Every use of a fresh schedule's epochs needs it first (std::logic_error otherwise).
TrainingSchedule prepare_fresh(TrainingSchedule t);
// The mazes and slot poses of sample epoch `epoch` of a run. A fresh run's mazes are generated here, kept apart from
// the schedule's exclusions. With a curriculum, the mazes come from `band`, else from the level the run recorded for
// the epoch's generation (TrainingSchedule::curriculum_levels; io::InputError when it has none).
EpochSample epoch_sample(const TrainingSchedule& t, int epoch, const Band* band = nullptr);
// The mazes the episodes of generation `generation` index: the training set, or a fresh run's sample of it.
std::vector<mazes::Maze> episode_mazes(const TrainingSchedule& t, int generation);

// The episodes of generation `generation` (1-based) for an individual of start slot `slot`: one per maze of the
// epoch, from that slot, or from every slot with `starts: all` or `slot` < 0. A plain run's are its maze's starts.
std::vector<EvalEpisode> scored_episodes(const TrainingSchedule& t, int generation, int slot);
// The same episodes from an epoch's sample already drawn (a run that is not plain): under `groups_by: maze` in phase 1,
// maze `slot` mod K of the sample from every slot.
std::vector<EvalEpisode> sample_episodes(const TrainingSchedule& t, const EpochSample& sample, int generation,
                                         int slot);

}  // namespace evonav::evolution
