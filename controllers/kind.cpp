#include "controllers/kind.hpp"

#include "controllers/cpnc.hpp"
#include "controllers/bug.hpp"
#include "controllers/ctrnn.hpp"
#include "controllers/elman.hpp"
#include "controllers/ffnc.hpp"
#include "controllers/wall_follow.hpp"

#include <array>
#include <stdexcept>

namespace evonav::controllers {

void ControllerKind::check(const ControllerParams& p) const {
  if (p.neurons < 1 || p.neurons > 1000) {
    throw std::invalid_argument("neurons = " + std::to_string(p.neurons) + " is out of range, allowed 1..1000");
  }
}

KindRegistry::KindRegistry() : Registry("controller kind") {
  add(make_cpnc_kind());
  add(make_ffnc_kind());
  add(make_wall_follow_kind());
  add(make_elman_kind());
  add(make_bug_kind());
  add(make_ctrnn_kind());
}

KindRegistry& KindRegistry::instance() {
  static KindRegistry registry;  // thread-safe initialisation
  return registry;
}

}  // namespace evonav::controllers
