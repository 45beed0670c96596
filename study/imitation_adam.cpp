// fit_by_adam: the imitation loss of an FFNC, an Elman network or a CTRNN (controllers/ffnc.hpp, elman.hpp, ctrnn.hpp;
// for the first two
// h_t = sigma(s (U x_t + W h_{t-1})), o = sigma(s V h_t), wheels o - 0.5; the FFNC has no W) brought down by Adam
// (Kingma & Ba 2015: beta1 0.9, beta2 0.999, epsilon 1e-8). The gradient of one window of steps, with
// d_k = (o_k - 0.5 - y_k) o_k (1 - o_k), a_t = U x_t + W h_{t-1}, and e_t = h_t (1 - h_t) (s V^T d_t + r_t):
//   dL/dV_kj = d_k s h_j,   dL/dU_ji = e_j s x_i,   dL/dW_ji = e_j s h_{t-1,i},
//   dL/ds = sum_k d_k (V h_t)_k + sum_j e_j a_t,j,   r_{t-1} = s W^T e_t within the window (0 at its start).
// So an Elman network (and a CTRNN, add_ctrnn_window_gradient) learns through time, truncated every `bptt` steps
// (Williams & Peng 1990), its state carried on from window to window of a demonstration. The FFNC's minibatches are
// `adam_batch` steps in an order from stream ("imitate-adam", epoch); a recurrent network's are the windows of each
// demonstration in turn, the demonstrations in such an order. Each gene is clamped to its bounds (A9) after every step.
// Serial, so that its bytes do not depend on the threads.
#include "study/imitation.hpp"

#include "controllers/layout.hpp"
#include "evolution/random.hpp"

#include <algorithm>
#include <cmath>

namespace evonav::study {

using evolution::Rng;
using evolution::stream;

namespace {

struct Step {  // one step's forward pass
  std::vector<double> before, a, h;
  double q[2], o[2];
};

// Steps [begin, end) of `steps` forward from the hidden state `h` (left at the state after the last).
std::vector<Step> forward(const controllers::Layout& l, std::span<const double> g, bool recurrent,
                          const Demonstration& steps, std::size_t begin, std::size_t end, std::vector<double>& h) {
  const int n = l.neurons;
  const double s = g[static_cast<std::size_t>(l.slope())];
  std::vector<Step> out;
  for (std::size_t t = begin; t < end; ++t) {
    Step f;
    f.before = h;
    f.a.assign(static_cast<std::size_t>(n), 0.0);
    f.h.resize(f.a.size());
    for (int j = 0; j < n; ++j) {
      double a = 0.0;
      for (int i = 0; i < controllers::kInputs; ++i) a += g[static_cast<std::size_t>(l.first(j, i))] * steps[t].x[i];
      for (int i = 0; recurrent && i < n; ++i) a += g[static_cast<std::size_t>(l.count() + n * j + i)] * h[i];
      f.a[j] = a;
      f.h[j] = controllers::sigmoid(s * a);
    }
    for (int k = 0; k < 2; ++k) {
      f.q[k] = 0.0;
      for (int j = 0; j < n; ++j) f.q[k] += g[static_cast<std::size_t>(l.second(j, k))] * f.h[j];
      f.o[k] = controllers::sigmoid(s * f.q[k]);
    }
    h = f.h;
    out.push_back(std::move(f));
  }
  return out;
}

// Adds the gradient of the loss summed over steps [begin, end) to `grad`, truncated at `begin`; `h` as forward().
void add_window_gradient(const controllers::Layout& l, std::span<const double> g, bool recurrent,
                         const Demonstration& steps, std::size_t begin, std::size_t end, std::vector<double>& h,
                         std::vector<double>& grad) {
  const int n = l.neurons;
  const double s = g[static_cast<std::size_t>(l.slope())];
  const auto passes = forward(l, g, recurrent, steps, begin, end, h);
  std::vector<double> r(static_cast<std::size_t>(n), 0.0), e(r.size());
  double& ds = grad[static_cast<std::size_t>(l.slope())];
  for (std::size_t t = end; t-- > begin;) {
    const Step& f = passes[t - begin];
    const double y[2] = {steps[t].y.left, steps[t].y.right};
    double d[2];
    for (int k = 0; k < 2; ++k) {
      d[k] = (f.o[k] - 0.5 - y[k]) * f.o[k] * (1.0 - f.o[k]);
      ds += d[k] * f.q[k];
    }
    for (int j = 0; j < n; ++j) {
      double back = r[j];
      for (int k = 0; k < 2; ++k) {
        grad[static_cast<std::size_t>(l.second(j, k))] += d[k] * s * f.h[j];
        back += s * d[k] * g[static_cast<std::size_t>(l.second(j, k))];
      }
      e[j] = f.h[j] * (1.0 - f.h[j]) * back;
      ds += e[j] * f.a[j];
      for (int i = 0; i < controllers::kInputs; ++i)
        grad[static_cast<std::size_t>(l.first(j, i))] += e[j] * s * steps[t].x[i];
      for (int i = 0; recurrent && i < n; ++i)
        grad[static_cast<std::size_t>(l.count() + n * j + i)] += e[j] * s * f.before[i];
    }
    for (int i = 0; i < n; ++i) {  // into the step before, within the window
      r[i] = 0.0;
      for (int j = 0; recurrent && t > begin && j < n; ++j)
        r[i] += s * g[static_cast<std::size_t>(l.count() + n * j + i)] * e[j];
    }
  }
}

// The CTRNN's (controllers/ctrnn.hpp) gradient of the loss summed over steps [begin, end), truncated at `begin`;
// `y` is the state before `begin`, left at the state after the last step. With f_t = sigma(y_{t-1} + theta),
// d_t = U x_t + W f_t, y_t = y_{t-1} + (d_t - y_{t-1}) / tau, g_t = sigma(y_t + theta), o = sigma(s V g_t), and Y the
// loss's derivative by y_t (through the output and through y_{t+1}):
//   dL/dU_ji = Y_j x_i / tau_j,   dL/dW_ji = Y_j f_i / tau_j,   dL/dtau_j = -Y_j (d_j - y_{t-1,j}) / tau_j^2,
//   dL/dtheta_i = F_i f_i (1 - f_i) + G_i g_i (1 - g_i),   Y_{t-1,i} = Y_i (1 - 1 / tau_i) + F_i f_i (1 - f_i),
// with F_i = sum_j Y_j W_ji / tau_j and G_j = s sum_k d_k V_kj.
void add_ctrnn_window_gradient(const controllers::Layout& l, std::span<const double> g, const Demonstration& steps,
                               std::size_t begin, std::size_t end, std::vector<double>& y, std::vector<double>& grad) {
  const int n = l.neurons;
  const std::size_t w0 = static_cast<std::size_t>(l.count()), theta0 = w0 + n * n, tau0 = theta0 + n;
  const double s = g[static_cast<std::size_t>(l.slope())];
  struct Pass {
    std::vector<double> before, f, d, after, out;
    double q[2], o[2];
  };
  std::vector<Pass> passes;
  for (std::size_t t = begin; t < end; ++t) {
    Pass p;
    p.before = y;
    p.f.resize(static_cast<std::size_t>(n));
    p.d.assign(p.f.size(), 0.0);
    p.after.resize(p.f.size());
    p.out.resize(p.f.size());
    for (int i = 0; i < n; ++i) p.f[i] = controllers::sigmoid(y[i] + g[theta0 + i]);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < controllers::kInputs; ++i)
        p.d[j] += g[static_cast<std::size_t>(l.first(j, i))] * steps[t].x[i];
      for (int i = 0; i < n; ++i) p.d[j] += g[w0 + n * j + i] * p.f[i];
      p.after[j] = y[j] + (p.d[j] - y[j]) / g[tau0 + j];
      p.out[j] = controllers::sigmoid(p.after[j] + g[theta0 + j]);
    }
    for (int k = 0; k < 2; ++k) {
      p.q[k] = 0.0;
      for (int j = 0; j < n; ++j) p.q[k] += g[static_cast<std::size_t>(l.second(j, k))] * p.out[j];
      p.o[k] = controllers::sigmoid(s * p.q[k]);
    }
    y = p.after;
    passes.push_back(std::move(p));
  }
  std::vector<double> carry(static_cast<std::size_t>(n), 0.0), big_y(carry.size()), big_f(carry.size());
  for (std::size_t t = end; t-- > begin;) {
    const Pass& p = passes[t - begin];
    const double target[2] = {steps[t].y.left, steps[t].y.right};
    double d[2];
    for (int k = 0; k < 2; ++k) {
      d[k] = (p.o[k] - 0.5 - target[k]) * p.o[k] * (1.0 - p.o[k]);
      grad[static_cast<std::size_t>(l.slope())] += d[k] * p.q[k];
    }
    for (int j = 0; j < n; ++j) {
      double gj = 0.0;  // G_j
      for (int k = 0; k < 2; ++k) {
        grad[static_cast<std::size_t>(l.second(j, k))] += d[k] * s * p.out[j];
        gj += s * d[k] * g[static_cast<std::size_t>(l.second(j, k))];
      }
      const double through_out = gj * p.out[j] * (1.0 - p.out[j]);
      grad[theta0 + j] += through_out;
      big_y[j] = through_out + carry[j];
    }
    std::fill(big_f.begin(), big_f.end(), 0.0);
    for (int j = 0; j < n; ++j) {
      const double tau = g[tau0 + j], by = big_y[j] / tau;  // dL/dd_j
      for (int i = 0; i < controllers::kInputs; ++i)
        grad[static_cast<std::size_t>(l.first(j, i))] += by * steps[t].x[i];
      for (int i = 0; i < n; ++i) {
        grad[w0 + n * j + i] += by * p.f[i];
        big_f[i] += by * g[w0 + n * j + i];
      }
      grad[tau0 + j] -= big_y[j] * (p.d[j] - p.before[j]) / (tau * tau);
    }
    for (int i = 0; i < n; ++i) {
      const double through_f = big_f[i] * p.f[i] * (1.0 - p.f[i]);
      grad[theta0 + i] += through_f;
      carry[i] = t > begin ? big_y[i] * (1.0 - 1.0 / g[tau0 + i]) + through_f : 0.0;
    }
  }
}

class Adam {
 public:
  Adam(std::size_t genes, double rate) : m_(genes, 0.0), v_(genes, 0.0), rate_(rate) {}
  // One step down `grad` (already averaged), each gene clamped to its bounds.
  void step(std::vector<double>& g, const std::vector<double>& grad, const std::vector<controllers::GeneBounds>& b) {
    ++t_;
    const double c1 = 1.0 - std::pow(0.9, static_cast<double>(t_)), c2 = 1.0 - std::pow(0.999, static_cast<double>(t_));
    for (std::size_t i = 0; i < g.size(); ++i) {
      m_[i] = 0.9 * m_[i] + 0.1 * grad[i];
      v_[i] = 0.999 * v_[i] + 0.001 * grad[i] * grad[i];
      g[i] = std::clamp(g[i] - rate_ * (m_[i] / c1) / (std::sqrt(v_[i] / c2) + 1e-8), b[i].lo, b[i].hi);
    }
  }

 private:
  std::vector<double> m_, v_;
  double rate_;
  long long t_ = 0;
};

template <class T>
void shuffle(std::vector<T>& v, Rng& rng) {  // Fisher-Yates
  for (std::size_t k = v.size(); k > 1; --k) {
    const auto j = std::min(k - 1, static_cast<std::size_t>(rng.uniform() * static_cast<double>(k)));
    std::swap(v[k - 1], v[j]);
  }
}

}  // namespace

namespace {

// A window's gradient of the kind's loss (ffnc, elman or ctrnn), its state `h` carried.
void add_gradient(const std::string& kind, const controllers::Layout& l, std::span<const double> genes,
                  const Demonstration& steps, std::size_t begin, std::size_t end, std::vector<double>& h,
                  std::vector<double>& grad) {
  if (kind == "ctrnn") return add_ctrnn_window_gradient(l, genes, steps, begin, end, h, grad);
  add_window_gradient(l, genes, kind == "elman", steps, begin, end, h, grad);
}

}  // namespace

std::vector<double> imitation_gradient(const std::string& kind, const controllers::ControllerParams& params,
                                       std::span<const double> genes, const Demonstration& steps, std::size_t bptt) {
  const controllers::Layout l{params.neurons};
  std::vector<double> grad(genes.size(), 0.0), h(static_cast<std::size_t>(l.neurons), 0.0);
  for (std::size_t begin = 0; begin < steps.size(); begin += bptt)
    add_gradient(kind, l, genes, steps, begin, std::min(steps.size(), begin + bptt), h, grad);
  return grad;
}

std::vector<double> fit_by_adam(const controllers::ControllerKind& kind, const controllers::ControllerParams& params,
                                std::vector<double> start, const ImitationData& data, const FitOptions& o) {
  const auto bounds = kind.bounds(params);
  const controllers::Layout l{params.neurons};
  const bool recurrent = kind.name() != "ffnc";
  std::vector<double> g = start, grad(g.size());
  std::vector<double> best = std::move(start);
  double best_loss = imitation_loss(kind, params, best, data);
  Adam adam(g.size(), o.learning_rate);
  const auto down = [&](std::size_t steps) {
    for (auto& x : grad) x /= static_cast<double>(steps);
    adam.step(g, grad, bounds);
    std::fill(grad.begin(), grad.end(), 0.0);
  };
  std::vector<std::pair<std::size_t, std::size_t>> units;  // (demonstration, step); a whole demonstration for elman
  for (std::size_t e = 0; e < data.episodes.size(); ++e) {
    for (std::size_t t = 0; t < (recurrent ? 1 : data.episodes[e].size()); ++t) units.push_back({e, t});
  }
  for (int epoch = 1; epoch <= o.epochs && data.steps() > 0; ++epoch) {
    Rng rng = stream(o.seed, "imitate-adam", static_cast<std::uint64_t>(epoch));
    shuffle(units, rng);
    std::size_t held = 0;
    for (const auto& [e, t] : units) {
      const auto& steps = data.episodes[e];
      std::vector<double> h(static_cast<std::size_t>(l.neurons), 0.0);
      if (recurrent) {  // each window of the demonstration in turn, a step of Adam each
        for (std::size_t begin = 0; begin < steps.size(); begin += o.bptt) {
          const auto end = std::min(steps.size(), begin + o.bptt);
          add_gradient(kind.name(), l, g, steps, begin, end, h, grad);
          down(end - begin);
        }
        continue;
      }
      add_window_gradient(l, g, false, steps, t, t + 1, h, grad);
      if (++held == o.adam_batch) {
        down(held);
        held = 0;
      }
    }
    if (held > 0) down(held);
    const double loss = imitation_loss(kind, params, g, data);
    if (loss < best_loss) {
      best_loss = loss;
      best = g;
    }
  }
  return best;
}

}  // namespace evonav::study
