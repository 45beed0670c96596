// reach: whether the episode touched a target. The value is 1 + 0.001 (1 - t / T) for a first touch at step t of the
// budget T, else 0: any touch outranks none, and of two touching episodes the faster ranks higher (the tie-break
// for speed, never more than 0.001). Over the episodes of an evaluation the mean is the share reached, to 0.001.
#include "engine/objectives.hpp"

namespace evonav::engine {

namespace {

class Reach final : public Objective {
 public:
  std::string name() const override { return "reach"; }
  bool running_max() const override { return true; }
  double step(const StepView& s) const override {
    if (s.touched == 0) return 0.0;
    return 1.0 + kSpeedTieBreak * (1.0 - static_cast<double>(s.step) / s.options->max_steps);
  }
  double value(double best, int, const EpisodeOptions&) const override { return best; }

 private:
  static constexpr double kSpeedTieBreak = 0.001;
};

}  // namespace

std::unique_ptr<Objective> make_reach() { return std::make_unique<Reach>(); }

}  // namespace evonav::engine
