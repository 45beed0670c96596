#include "evolution/study/ood.hpp"

#include "evolution/evaluate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace evonav::study {

namespace {

// `count` indices spread evenly over [0, n): all of them when n <= count.
std::vector<std::size_t> spread(std::size_t n, std::size_t count) {
  std::vector<std::size_t> out;
  if (n <= count) {
    for (std::size_t i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  for (std::size_t k = 0; k < count; ++k) out.push_back(k * n / count);
  return out;
}

double norm(const controllers::Inputs& x) {
  double s = 0.0;
  for (double v : x) s += v * v;
  return std::sqrt(s);
}

// Squared distance, given up once it passes `bound`.
double squared_within(const controllers::Inputs& x, const controllers::Inputs& y, double bound) {
  double d = 0.0;
  for (std::size_t k = 0; k < x.size() && d < bound; ++k) d += (x[k] - y[k]) * (x[k] - y[k]);
  return d;
}

double quantile_of(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double at = q * (v.size() - 1);
  const auto i = static_cast<std::size_t>(at);
  return i + 1 < v.size() ? v[i] + (at - i) * (v[i + 1] - v[i]) : v.back();
}

}  // namespace

OodReference ood_reference(const evolution::Genome& g, const evolution::Environment& env, const mazes::Maze& training,
                           std::size_t size) {
  engine::EpisodeOptions o(env.episode);
  o.record = true;
  std::vector<controllers::Inputs> all;
  OodReference ref;
  for (int s = 0; s < static_cast<int>(training.starts.size()); ++s) {
    const auto e = evolution::run_genome(g, training, env.robot, evolution::start_pose(training, s), o,
                                         evolution::scored_after_learning(g));
    // The record holds the start pose first; each later record holds the inputs read before its move.
    for (std::size_t i = 1; i < e.trajectory.size(); ++i) all.push_back(e.trajectory[i].inputs);
    ref.training_qe += e.quantisation_error / training.starts.size();
  }
  for (std::size_t i : spread(all.size(), size)) ref.sample.push_back(all[i]);
  std::stable_sort(ref.sample.begin(), ref.sample.end(),
                   [](const controllers::Inputs& a, const controllers::Inputs& b) { return norm(a) < norm(b); });
  for (const auto& x : ref.sample) ref.norms.push_back(norm(x));
  return ref;
}

double nearest_distance(const controllers::Inputs& x, const std::vector<controllers::Inputs>& sample) {
  double best = std::numeric_limits<double>::infinity();  // squared
  for (const auto& y : sample) best = std::min(best, squared_within(x, y, best));
  return std::sqrt(best);
}

double nearest_distance(const controllers::Inputs& x, const OodReference& ref) {
  if (ref.norms.size() != ref.sample.size()) return nearest_distance(x, ref.sample);
  const double nx = norm(x);
  const auto n = static_cast<std::ptrdiff_t>(ref.norms.size());
  std::ptrdiff_t up = std::lower_bound(ref.norms.begin(), ref.norms.end(), nx) - ref.norms.begin(), down = up - 1;
  double best = std::numeric_limits<double>::infinity();  // squared
  while (up < n || down >= 0) {
    const double gap_up = up < n ? ref.norms[up] - nx : std::numeric_limits<double>::infinity();
    const double gap_down = down >= 0 ? nx - ref.norms[down] : std::numeric_limits<double>::infinity();
    const bool go_up = gap_up <= gap_down;
    const double gap = go_up ? gap_up : gap_down;
    if (gap * gap >= best) break;
    best = std::min(best, squared_within(x, ref.sample[go_up ? up++ : down--], best));
  }
  return std::sqrt(best);
}

OodMeasure ood_of(const engine::EpisodeResult& trial, const OodReference& ref, std::size_t points) {
  OodMeasure m;
  const std::size_t n = trial.trajectory.size() > 0 ? trial.trajectory.size() - 1 : 0;
  std::vector<double> d;
  for (std::size_t i : spread(n, points)) d.push_back(nearest_distance(trial.trajectory[i + 1].inputs, ref));
  m.median = quantile_of(d, 0.5);
  m.p90 = quantile_of(d, 0.9);
  if (ref.training_qe > 0.0) m.qe_ratio = trial.quantisation_error / ref.training_qe;
  return m;
}

}  // namespace evonav::study
