// The made-ahead sample (prefetch.hpp).
#include "evolution/prefetch.hpp"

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

void SamplePrefetch::start(const TrainingSchedule& t, int epoch, const Band* band, int level) {
  wait();
  epoch_ = epoch;
  level_ = level;
  sample_ = {};
  error_ = nullptr;
  running_ = true;
  task_->group.run([this, t, epoch, band] {
    try {
      sample_ = epoch_sample(t, epoch, band);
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

}  // namespace evonav::evolution
