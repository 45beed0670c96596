// The made-ahead sample (prefetch.hpp), and the generation's entry into its sample epoch, which takes it.
#include "evolution/prefetch.hpp"

#include "evolution/procedure.hpp"

#include <tbb/task_group.h>

namespace evonav::evolution {

struct SamplePrefetch::Task {
  tbb::task_group_context context{tbb::task_group_context::isolated};
  tbb::task_group group{context};
};

SamplePrefetch::SamplePrefetch() : task_(std::make_unique<Task>()) {}

SamplePrefetch::~SamplePrefetch() {
  try {
    wait();
  } catch (...) {
  }
}

void SamplePrefetch::wait() {
  if (!running_) return;
  task_->group.wait();
  running_ = false;
}

void SamplePrefetch::start(const EvolutionConfig& c, int epoch, const std::set<std::string>& excluded,
                           const Band* band, int level) {
  wait();
  epoch_ = epoch;
  level_ = level;
  sample_ = {};
  error_ = nullptr;
  running_ = true;
  task_->group.run([this, &c, epoch, &excluded, band] {
    try {
      sample_ = epoch_sample(c, epoch, &excluded, band);
    } catch (...) {
      error_ = std::current_exception();
    }
  });
}

std::optional<EpochSample> SamplePrefetch::take(int epoch, int level) {
  wait();
  if (epoch_ != epoch || level_ != level || error_ || epoch_ < 0) return std::nullopt;
  epoch_ = -1;
  return std::move(sample_);
}

void Evolution::enter(int generation) {
  const int epoch = sample_epoch(config_.maze_schedule, config_.maze_rotate_every, generation);
  if (epoch == epoch_) return;
  epoch_ = epoch;
  const Band* band = bands_.empty() ? nullptr : &bands_[static_cast<std::size_t>(state_.curriculum_level)];
  auto ahead = prefetch_.take(epoch, state_.curriculum_level);
  sample_ = ahead ? std::move(*ahead) : epoch_sample(config_, epoch, &excluded_, band);
  if (!config_.fresh_mazes.empty()) {
    const int next = sample_epoch(config_.maze_schedule, config_.maze_rotate_every, generation + 1);
    if (next != epoch) prefetch_.start(config_, next, excluded_, band, state_.curriculum_level);
  }
  if (!sample_.made.empty()) {
    // Fresh mazes: the evaluator's list is this epoch's, and the stored results (keyed by maze index) are of others.
    evaluator_.replace_mazes(std::move(sample_.made), std::move(sample_.fields));
    sample_.made.clear();
    sample_.fields.clear();
    memo_.clear();
  }
}

}  // namespace evonav::evolution
