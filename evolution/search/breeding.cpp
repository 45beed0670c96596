#include "evolution/search/breeding.hpp"

#include <algorithm>
#include <cmath>

namespace evonav::evolution {

void sbx_pair(double& a, double& b, double lo, double hi, double eta, Rng& rng) {
  constexpr double kEps = 1.0e-14;
  if (rng.uniform() > 0.5) return;
  if (std::abs(a - b) <= kEps) return;
  const double y1 = std::min(a, b), y2 = std::max(a, b);
  const double u = rng.uniform();
  const double expo = 1.0 / (eta + 1.0);
  const auto betaq = [&](double beta) {
    const double alpha = 2.0 - std::pow(beta, -(eta + 1.0));
    return u <= 1.0 / alpha ? std::pow(u * alpha, expo) : std::pow(1.0 / (2.0 - u * alpha), expo);
  };
  double c1 = 0.5 * ((y1 + y2) - betaq(1.0 + 2.0 * (y1 - lo) / (y2 - y1)) * (y2 - y1));
  double c2 = 0.5 * ((y1 + y2) + betaq(1.0 + 2.0 * (hi - y2) / (y2 - y1)) * (y2 - y1));
  c1 = std::clamp(c1, lo, hi);
  c2 = std::clamp(c2, lo, hi);
  if (rng.uniform() <= 0.5) {
    a = c2;
    b = c1;
  } else {
    a = c1;
    b = c2;
  }
}

double polynomial_mutation(double x, double lo, double hi, double eta, Rng& rng) {
  if (!(hi > lo)) return x;
  const double d1 = (x - lo) / (hi - lo), d2 = (hi - x) / (hi - lo);
  const double u = rng.uniform();
  const double pow_m = 1.0 / (eta + 1.0);
  double dq;
  if (u <= 0.5) {
    const double v = 2.0 * u + (1.0 - 2.0 * u) * std::pow(1.0 - d1, eta + 1.0);
    dq = std::pow(v, pow_m) - 1.0;
  } else {
    const double v = 2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(1.0 - d2, eta + 1.0);
    dq = 1.0 - std::pow(v, pow_m);
  }
  return std::clamp(x + dq * (hi - lo), lo, hi);
}

void crossover_pair(std::vector<double>& x, std::vector<double>& y, const std::vector<controllers::GeneBounds>& bounds,
                    double probability, double eta_c, Rng& cx) {
  if (cx.uniform() >= probability) return;
  for (std::size_t i = 0; i < bounds.size(); ++i) sbx_pair(x[i], y[i], bounds[i].lo, bounds[i].hi, eta_c, cx);
}

void mutate(std::vector<double>& x, const std::vector<controllers::GeneBounds>& bounds, double probability,
            double eta_m, Rng& mut, const std::vector<bool>* mask) {
  for (std::size_t i = 0; i < bounds.size(); ++i) {
    if (mask && !(*mask)[i]) continue;
    if (mut.uniform() < probability) x[i] = polynomial_mutation(x[i], bounds[i].lo, bounds[i].hi, eta_m, mut);
  }
}

std::vector<std::vector<double>> warm_population(const std::vector<double>& start, std::size_t count,
                                                 const std::vector<controllers::GeneBounds>& bounds, double probability,
                                                 double eta_m, Rng& rng, const std::vector<bool>* mask) {
  std::vector<std::vector<double>> out(count, start);
  for (std::size_t i = 1; i < count; ++i) mutate(out[i], bounds, probability, eta_m, rng, mask);
  return out;
}

void breed_pair(std::vector<double>& x, std::vector<double>& y, const std::vector<controllers::GeneBounds>& bounds,
                const Breeding& b, Rng& cx, Rng& mut) {
  crossover_pair(x, y, bounds, b.crossover, b.eta_c, cx);
  mutate(x, bounds, b.mutation, b.eta_m, mut);
  mutate(y, bounds, b.mutation, b.eta_m, mut);
}

}  // namespace evonav::evolution
