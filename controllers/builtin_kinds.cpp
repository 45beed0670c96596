// The registry's built-in kinds. It stands above every kind's file, so that the kinds include only kind.hpp.
#include "controllers/bug.hpp"
#include "controllers/cpnc.hpp"
#include "controllers/ctrnn.hpp"
#include "controllers/elman.hpp"
#include "controllers/ffnc.hpp"
#include "controllers/kind.hpp"
#include "controllers/wall_follow.hpp"

namespace evonav::controllers {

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
