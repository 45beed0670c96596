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

ObjectiveRegistry::ObjectiveRegistry() {
  add(std::make_unique<F1>());
  add(std::make_unique<F2>());
}

ObjectiveRegistry& ObjectiveRegistry::instance() {
  static ObjectiveRegistry registry;  // thread-safe initialisation
  return registry;
}

void ObjectiveRegistry::add(std::unique_ptr<Objective> objective) {
  const std::string n = objective->name();
  if (!objectives_.emplace(n, std::move(objective)).second) throw std::invalid_argument("objective '" + n + "' exists");
}

const Objective* ObjectiveRegistry::find(const std::string& name) const {
  const auto it = objectives_.find(name);
  return it == objectives_.end() ? nullptr : it->second.get();
}

const Objective& ObjectiveRegistry::get(const std::string& name) const {
  if (const auto* o = find(name)) return *o;
  throw std::invalid_argument("unknown objective '" + name + "' (known: " + known() + ")");
}

std::string ObjectiveRegistry::known() const {
  std::string out;
  for (const auto& [n, o] : objectives_) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace evonav::engine
