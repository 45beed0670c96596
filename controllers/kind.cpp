#include "controllers/kind.hpp"

#include <stdexcept>

namespace evonav::controllers {

void ControllerKind::check(const ControllerParams& p) const {
  if (p.neurons < 1 || p.neurons > 1000) {
    throw std::invalid_argument("neurons = " + std::to_string(p.neurons) + " is out of range, allowed 1..1000");
  }
}

}  // namespace evonav::controllers
