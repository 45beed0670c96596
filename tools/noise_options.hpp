// The test's noise options: --noise CHANNEL=SIGMA,... and --noise-sweep CHANNEL=LO:HI:N.
#pragma once

#include "engine/robot.hpp"

#include <string>
#include <vector>

namespace evonav::tools {

// The setting of noise channel `name` (ir, target, wheel, dropout), or nullptr for another name.
double* noise_channel(engine::RobotNoise& n, const std::string& name);

// --noise: "none", or channel=sigma pairs (ir, target, wheel, dropout) joined by commas; channels not named are 0.
// Throws io::InputError naming an unknown channel or an out-of-range sigma.
engine::RobotNoise parse_noise(const std::string& text);

// --noise-sweep CHANNEL=LO:HI:N: N levels of one channel from LO to HI, evenly spaced.
struct Sweep {
  std::string channel;
  std::vector<double> levels;
};
Sweep parse_sweep(const std::string& text);

}  // namespace evonav::tools
