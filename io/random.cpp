#include "io/random.hpp"

#include <cmath>

namespace evonav::io {

namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

Rng::Rng(std::uint64_t seed) {
  for (auto& s : s_) s = splitmix64(seed);
}

double Rng::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

// The ziggurat: x[0] = V / f(R) (the base layer's width, its tail beyond R included), x[1] = R,
// x[i + 1] = f^-1(f(x[i]) + V / x[i]), x[128] = 0; f_at[i] = f(x[i]).
Ziggurat::Ziggurat() {
  const auto f = [](double v) { return std::exp(-0.5 * v * v); };
  x[0] = kV / f(kR);
  x[1] = kR;
  for (int i = 1; i < 127; ++i) x[i + 1] = std::sqrt(-2.0 * std::log(f(x[i]) + kV / x[i]));
  x[128] = 0.0;
  for (int i = 0; i <= 128; ++i) f_at[i] = f(x[i]);
}

const Ziggurat kZiggurat;

double Rng::normal_beyond(std::uint64_t b) {
  const Ziggurat& z = kZiggurat;
  for (;;) {
    const int i = static_cast<int>(b & 127);
    const double u = static_cast<double>(b >> 11) * 0x1.0p-52 - 1.0;  // [-1, 1)
    const double v = u * z.x[i];
    if (std::abs(v) < z.x[i + 1]) return v;  // inside the layer's part that lies wholly under the curve
    if (i == 0) {  // the tail beyond R (Marsaglia 1964)
      double t = 0.0, y = 0.0;
      do {
        t = -std::log(1.0 - uniform()) / Ziggurat::kR;
        y = -std::log(1.0 - uniform());
      } while (2.0 * y < t * t);
      return u < 0.0 ? -(Ziggurat::kR + t) : Ziggurat::kR + t;
    }
    if (z.f_at[i] + uniform() * (z.f_at[i + 1] - z.f_at[i]) < std::exp(-0.5 * v * v)) return v;
    b = next();
  }
}

std::uint64_t Rng::below(std::uint64_t n) {
  // Rejection of the top partial block keeps the draw unbiased.
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  std::uint64_t r = next();
  while (r >= limit) r = next();
  return r % n;
}

std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  return h;
}

std::uint64_t stream_seed(std::uint64_t run_seed, std::string_view name, std::uint64_t a, std::uint64_t b) {
  const std::uint64_t h = fnv1a(name);
  std::uint64_t x = run_seed;
  std::uint64_t out = splitmix64(x) ^ h;
  x = out;
  out = splitmix64(x) ^ a;
  x = out;
  out = splitmix64(x) ^ b;
  x = out;
  return splitmix64(x);
}

}  // namespace evonav::io
