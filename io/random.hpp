// Random streams (SPEC 8). Every draw comes from a generator seeded from the run seed through a named stream:
// stream(seed, "tournament", generation, group) always gives the same sequence, whatever else ran before or on
// which thread. The generator is xoshiro256** seeded by SplitMix64; uniform doubles use the top 53 bits, so the
// numbers do not depend on the standard library's distributions.
#pragma once

#include <cstdint>
#include <string_view>

namespace evonav::io {

class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  std::uint64_t next();
  double uniform();  // [0, 1)
  double uniform(double lo, double hi);
  std::uint64_t below(std::uint64_t n);  // [0, n), unbiased
  // Standard normal by the ziggurat method (Marsaglia & Tsang 2000, 128 layers, in doubles): one 64-bit draw gives
  // the layer (its low 7 bits) and a uniform in [-1, 1) (its top 53 bits), and most calls end there; the rest take
  // more draws from the same stream. About 5 ns a call, against 40 ns for Box-Muller's log, sqrt and cos.
  double normal();
  bool coin() { return (next() >> 63) != 0; }

 private:
  std::uint64_t s_[4];
};

// The seed of stream `name` with indices (a, b) of a run with seed `run_seed`.
std::uint64_t stream_seed(std::uint64_t run_seed, std::string_view name, std::uint64_t a = 0, std::uint64_t b = 0);
// 64-bit FNV-1a of a text (stream names, config hashes).
std::uint64_t fnv1a(std::string_view text);
inline Rng stream(std::uint64_t run_seed, std::string_view name, std::uint64_t a = 0, std::uint64_t b = 0) {
  return Rng(stream_seed(run_seed, name, a, b));
}

}  // namespace evonav::io
