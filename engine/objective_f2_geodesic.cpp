// f2_geodesic: F2 (paper 3.4) with d the geodesic distance instead of the straight line. In a maze the straight line
// to a target runs through walls, so F2 rewards stopping short of the wall nearest the target; the geodesic is the
// shortest way the robot could drive (mazes/distance_field.hpp), so the term grows only along the way to a target.
#include "engine/objectives.hpp"

namespace evonav::engine {

namespace {

class F2Geodesic final : public Objective {
 public:
  std::string name() const override { return "f2_geodesic"; }
  bool needs_geodesic() const override { return true; }
  // H on a step that touches a target, else 1 / (1 + d) with d the geodesic distance to the nearest present
  // target's touch disc (0 where none can be reached).
  double step(const StepView& s) const override {
    return s.touched > 0 ? s.options->target_score : 1.0 / (1.0 + s.geodesic);
  }
};

}  // namespace

std::unique_ptr<Objective> make_f2_geodesic() { return std::make_unique<F2Geodesic>(); }

}  // namespace evonav::engine
