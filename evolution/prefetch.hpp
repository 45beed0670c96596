// The next sample epoch's mazes, made while this one's episodes run. A fresh run makes a generation's mazes (and
// their start poses) before it can score anyone; made ahead, on whichever thread is free, they cost the generation
// that needs them nothing. The sample is the one epoch_sample gives then (it depends only on the schedule, the epoch
// and the curriculum band), so a run's bytes do not depend on whether it was made ahead.
#pragma once

#include "evolution/curriculum.hpp"
#include "evolution/epochs.hpp"

#include <exception>
#include <memory>
#include <optional>
#include <set>
#include <string>

namespace evonav::evolution {

class SamplePrefetch {
 public:
  SamplePrefetch();
  SamplePrefetch(const SamplePrefetch&) = delete;
  SamplePrefetch& operator=(const SamplePrefetch&) = delete;
  ~SamplePrefetch();

  // Starts making epoch `epoch`'s sample at curriculum level `level` (its band `band`, null without a curriculum).
  // The config `t` views and `band` must outlive the prefetch (the run that owns it). A prefetch in flight is waited
  // for and dropped first.
  void start(const TrainingSchedule& t, int epoch, const Band* band, int level);
  // The sample made ahead for `epoch` at `level`, or nothing (none made, another epoch or level, or it failed: the
  // caller then makes it itself and meets the failure where a serial run would).
  std::optional<EpochSample> take(int epoch, int level);

 private:
  void wait();
  struct Task;  // the TBB task group, kept out of this public header
  std::unique_ptr<Task> task_;
  bool running_ = false;
  int epoch_ = -1, level_ = -1;
  EpochSample sample_;
  std::exception_ptr error_;
};

}  // namespace evonav::evolution
