// fit_ffnc_by_adam: the imitation loss of an FFNC (controllers/ffnc.hpp: h = sigma(s U x), o = sigma(s V h), wheels
// o - 0.5) brought down by Adam (Kingma & Ba 2015: beta1 0.9, beta2 0.999, epsilon 1e-8) on minibatches of steps.
// The gradient of one step's (dl^2 + dr^2) / 2, with d_k = (o_k - 0.5 - y_k) o_k (1 - o_k) and
// e_j = h_j (1 - h_j) s sum_k d_k V_kj:
//   dL/dV_kj = d_k s h_j,   dL/dU_ji = e_j s x_i,   dL/ds = sum_k d_k (V h)_k + sum_j e_j (U x)_j.
// Each epoch visits the steps in an order from stream ("imitate-adam", epoch); each gene is clamped to its bounds
// after every step (A9). Serial, so that its bytes do not depend on the threads.
#include "evolution/imitation.hpp"

#include "controllers/layout.hpp"
#include "evolution/random.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace evonav::evolution {

namespace {

// Adds one step's gradient of (dl^2 + dr^2) / 2 to `grad`.
void add_gradient(const controllers::Layout& l, const std::vector<double>& g, const Labelled& step,
                  std::vector<double>& grad) {
  const int n = l.neurons;
  const double s = g[static_cast<std::size_t>(l.slope())];
  std::vector<double> ux(static_cast<std::size_t>(n), 0.0), h(ux.size());
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < controllers::kInputs; ++i) ux[j] += g[static_cast<std::size_t>(l.first(j, i))] * step.x[i];
    h[j] = controllers::sigmoid(s * ux[j]);
  }
  double vh[2] = {0.0, 0.0}, d[2];
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < n; ++j) vh[k] += g[static_cast<std::size_t>(l.second(j, k))] * h[j];
    const double o = controllers::sigmoid(s * vh[k]);
    const double target = k == 0 ? step.y.left : step.y.right;
    d[k] = (o - 0.5 - target) * o * (1.0 - o);
  }
  double ds = d[0] * vh[0] + d[1] * vh[1];
  for (int j = 0; j < n; ++j) {
    double back = 0.0;
    for (int k = 0; k < 2; ++k) {
      grad[static_cast<std::size_t>(l.second(j, k))] += d[k] * s * h[j];
      back += d[k] * g[static_cast<std::size_t>(l.second(j, k))];
    }
    const double e = h[j] * (1.0 - h[j]) * s * back;  // dL / d(s U x)_j
    ds += e * ux[j];
    for (int i = 0; i < controllers::kInputs; ++i) grad[static_cast<std::size_t>(l.first(j, i))] += e * s * step.x[i];
  }
  grad[static_cast<std::size_t>(l.slope())] += ds;
}

}  // namespace

std::vector<double> fit_ffnc_by_adam(const controllers::ControllerParams& params, std::vector<double> start,
                                     const ImitationData& data, const FitOptions& o) {
  const auto& kind = controllers::KindRegistry::instance().get("ffnc");
  const auto bounds = kind.bounds(params);
  const controllers::Layout l{params.neurons};
  std::vector<const Labelled*> steps;
  for (const auto& e : data.episodes) {
    for (const auto& s : e) steps.push_back(&s);
  }
  std::vector<double> g = start, m(g.size(), 0.0), v(g.size(), 0.0), grad(g.size());
  std::vector<double> best = std::move(start);
  double best_loss = imitation_loss(kind, params, best, data);
  long long t = 0;
  const double b1 = 0.9, b2 = 0.999, eps = 1e-8;
  for (int epoch = 1; epoch <= o.epochs && !steps.empty(); ++epoch) {
    Rng rng = stream(o.seed, "imitate-adam", static_cast<std::uint64_t>(epoch));
    for (std::size_t k = steps.size(); k > 1; --k) {  // Fisher-Yates
      const auto j = std::min(k - 1, static_cast<std::size_t>(rng.uniform() * static_cast<double>(k)));
      std::swap(steps[k - 1], steps[j]);
    }
    for (std::size_t begin = 0; begin < steps.size(); begin += o.adam_batch) {
      const std::size_t end = std::min(steps.size(), begin + o.adam_batch);
      std::fill(grad.begin(), grad.end(), 0.0);
      for (std::size_t k = begin; k < end; ++k) add_gradient(l, g, *steps[k], grad);
      ++t;
      const double scale = 1.0 / static_cast<double>(end - begin);
      const double c1 = 1.0 - std::pow(b1, static_cast<double>(t)), c2 = 1.0 - std::pow(b2, static_cast<double>(t));
      for (std::size_t i = 0; i < g.size(); ++i) {
        const double gi = grad[i] * scale;
        m[i] = b1 * m[i] + (1.0 - b1) * gi;
        v[i] = b2 * v[i] + (1.0 - b2) * gi * gi;
        g[i] =
            std::clamp(g[i] - o.learning_rate * (m[i] / c1) / (std::sqrt(v[i] / c2) + eps), bounds[i].lo, bounds[i].hi);
      }
    }
    const double loss = imitation_loss(kind, params, g, data);
    if (loss < best_loss) {
      best_loss = loss;
      best = g;
    }
  }
  return best;
}

}  // namespace evonav::evolution
