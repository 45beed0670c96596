// The shared gene layout of CPNC and FFNC (SPEC 5, A8), for n neurons and 16 inputs:
//   genes[0 .. 16n-1]      first layer, neuron-major: neuron j owns genes[16j .. 16j+15]
//   genes[16n .. 18n-1]    second layer: neuron j to the left wheel genes[16n+2j], to the right genes[16n+2j+1]
//   genes[18n]             sigmoid slope s
// For n = 9: 144 + 18 + 1 = 163 genes.
#pragma once

#include "controllers/controller.hpp"

#include <cmath>

namespace evonav::controllers {

struct Layout {
  int neurons = 9;
  int first(int neuron, int input) const { return kInputs * neuron + input; }
  int second(int neuron, int wheel) const { return kInputs * neurons + 2 * neuron + wheel; }
  int second_begin() const { return kInputs * neurons; }
  int slope() const { return kInputs * neurons + 2 * neurons; }
  int count() const { return slope() + 1; }
};

inline double sigmoid(double z) { return 1.0 / (1.0 + std::exp(-z)); }

// A9 bounds.
inline constexpr double kSlopeLo = 0.5, kSlopeHi = 5.0;
inline constexpr double kSecondLo = -1.0, kSecondHi = 1.0;

}  // namespace evonav::controllers
