// progress: how much of the way to a target an episode covered, 1 - d_best / d_start, with d the geodesic distance
// to the nearest present target's touch disc (mazes/distance_field.hpp), d_start its value at the start and d_best
// its least value over the episode's steps; 1 when a target is touched. In [0, 1]; 0 from a start that reaches no
// target.
#include "engine/objectives.hpp"

#include <algorithm>
#include <cmath>

namespace evonav::engine {

namespace {

class Progress final : public Objective {
 public:
  std::string name() const override { return "progress"; }
  bool needs_geodesic() const override { return true; }
  bool running_max() const override { return true; }
  double step(const StepView& s) const override {
    if (s.touched > 0) return 1.0;
    if (!(s.start_geodesic > 0.0) || !std::isfinite(s.start_geodesic) || !std::isfinite(s.geodesic)) return 0.0;
    return std::clamp(1.0 - s.geodesic / s.start_geodesic, 0.0, 1.0);
  }
  double value(double best, int, const EpisodeOptions&) const override { return best; }
};

}  // namespace

std::unique_ptr<Objective> make_progress() { return std::make_unique<Progress>(); }

}  // namespace evonav::engine
