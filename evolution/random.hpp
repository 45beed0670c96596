// The evolution layer draws from the project's random streams (io/random.hpp) under its own names.
#pragma once

#include "io/random.hpp"

namespace evonav::evolution {

using io::fnv1a;
using io::Rng;
using io::stream;
using io::stream_seed;

}  // namespace evonav::evolution
