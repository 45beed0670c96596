#include "engine/objectives.hpp"

#include <cmath>
#include <stdexcept>

namespace evonav::engine {

double Objective::value(double sum, int, const EpisodeOptions& options) const { return sum / options.max_steps; }

namespace {

class F1 final : public Objective {
 public:
  std::string name() const override { return "f1"; }
  double step(const StepView& s) const override { return f1_term(s); }
};

class F2 final : public Objective {
 public:
  std::string name() const override { return "f2"; }
  double step(const StepView& s) const override { return f2_term(s); }
};

}  // namespace

ObjectiveRegistry::ObjectiveRegistry() : Registry("objective") {
  add(std::make_unique<F1>());
  add(std::make_unique<F2>());
  add(make_f2_geodesic());
  add(make_progress());
  add(make_reach());
}

ObjectiveRegistry& ObjectiveRegistry::instance() {
  static ObjectiveRegistry registry;  // thread-safe initialisation
  return registry;
}

}  // namespace evonav::engine
