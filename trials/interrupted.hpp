// Thrown when a stop request (SIGINT/SIGTERM) ends an analysis or a test between two of its steps.
#pragma once

#include <stdexcept>

namespace evonav::trials {

struct Interrupted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace evonav::trials
