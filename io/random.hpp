// Random streams (SPEC 8). Every draw comes from a generator seeded from the run seed through a named stream:
// stream(seed, "tournament", generation, group) always gives the same sequence, whatever else ran before or on
// which thread. The generator is xoshiro256** seeded by SplitMix64; uniform doubles use the top 53 bits, so the
// numbers do not depend on the standard library's distributions.
#pragma once

#include <cstdint>
#include <string_view>

namespace evonav::io {

// The ziggurat of the standard normal density f(x) = exp(-x^2 / 2) in 128 layers of equal area V (random.cpp).
struct Ziggurat {
  static constexpr double kR = 3.442619855899;
  static constexpr double kV = 9.91256303526217e-3;
  double x[129];
  double f_at[129];
  Ziggurat();
};
extern const Ziggurat kZiggurat;

class Rng {
 public:
  explicit Rng(std::uint64_t seed);
  // In this header, so that the noise of every sensor reading (26 draws a step) is inlined into the step.
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi);
  std::uint64_t below(std::uint64_t n);  // [0, n), unbiased
  // Standard normal by the ziggurat method (Marsaglia & Tsang 2000, 128 layers, in doubles): one 64-bit draw gives
  // the layer (its low 7 bits) and a uniform in [-1, 1) (its top 53 bits), and most calls end there; the rest take
  // more draws from the same stream. About 5 ns a call, against 40 ns for Box-Muller's log, sqrt and cos.
  double normal() {
    const std::uint64_t b = next();
    const int i = static_cast<int>(b & 127);
    const double v = (static_cast<double>(b >> 11) * 0x1.0p-52 - 1.0) * kZiggurat.x[i];  // u in [-1, 1), times x[i]
    if (v < kZiggurat.x[i + 1] && -v < kZiggurat.x[i + 1]) return v;  // wholly under the curve: most calls end here
    return normal_beyond(b);
  }
  bool coin() { return (next() >> 63) != 0; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  // The rest of a normal draw whose first 64 bits `b` fell outside the layer's inner part: the tail or the wedge,
  // then new draws as the method goes on.
  double normal_beyond(std::uint64_t b);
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
