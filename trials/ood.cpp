#include "trials/ood.hpp"

#include "evolution/evaluate.hpp"
#include "trials/statistics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace evonav::trials {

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

}  // namespace

OodReference ood_reference(const evolution::Genome& g, const evolution::Environment& env,
                           const std::vector<ReferenceEpisode>& episodes, std::size_t size) {
  engine::EpisodeOptions o(env.episode);
  std::vector<controllers::Inputs> all;
  o.inputs = &all;
  OodReference ref;
  for (const auto& ep : episodes) {
    const auto e = evolution::run_genome(g, *ep.maze, env.robot, ep.pose, o, evolution::scored_after_learning(g));
    ref.training_qe += e.quantisation_error / episodes.size();
  }
  for (std::size_t i : spread(all.size(), size)) ref.sample.push_back(all[i]);
  ref.index();
  return ref;
}

OodReference ood_reference(const evolution::Genome& g, const evolution::Environment& env, const mazes::Maze& training,
                           std::size_t size) {
  std::vector<ReferenceEpisode> episodes;
  for (int s = 0; s < static_cast<int>(training.starts.size()); ++s)
    episodes.push_back({&training, evolution::start_pose(training, s)});
  return ood_reference(g, env, episodes, size);
}

void OodReference::index() {
  std::stable_sort(sample.begin(), sample.end(),
                   [](const controllers::Inputs& a, const controllers::Inputs& b) { return norm(a) < norm(b); });
  norms.clear();
  for (const auto& x : sample) norms.push_back(norm(x));
}

double nearest_distance(const controllers::Inputs& x, const std::vector<controllers::Inputs>& sample) {
  double best = std::numeric_limits<double>::infinity();  // squared
  for (const auto& y : sample) best = std::min(best, squared_within(x, y, best));
  return std::sqrt(best);
}

double nearest_distance(const controllers::Inputs& x, const OodReference& ref) {
  if (ref.norms.size() != ref.sample.size()) return nearest_distance(x, ref.sample);
  constexpr double kSlack = 1e-9;  // far above the rounding of |x|^2 + |y|^2 - 2 x.y for values in [0, 1]
  std::array<int, controllers::kInputs> nonzero{};
  int m = 0;
  for (int k = 0; k < controllers::kInputs; ++k) {
    if (x[k] != 0.0) nonzero[m++] = k;
  }
  const double nx = norm(x), nx2 = nx * nx;
  const auto n = static_cast<std::ptrdiff_t>(ref.norms.size());
  std::ptrdiff_t up = std::lower_bound(ref.norms.begin(), ref.norms.end(), nx) - ref.norms.begin(), down = up - 1;
  double best = std::numeric_limits<double>::infinity();  // the least estimate of a squared distance
  std::vector<std::pair<double, std::ptrdiff_t>> near;    // candidates within kSlack of the least estimate
  while (up < n || down >= 0) {
    const double gap_up = up < n ? ref.norms[up] - nx : std::numeric_limits<double>::infinity();
    const double gap_down = down >= 0 ? nx - ref.norms[down] : std::numeric_limits<double>::infinity();
    const bool go_up = gap_up <= gap_down;
    const double gap = go_up ? gap_up : gap_down;
    if (gap * gap > best + kSlack) break;
    const std::ptrdiff_t i = go_up ? up++ : down--;
    const auto& y = ref.sample[i];
    double dot = 0.0;
    for (int j = 0; j < m; ++j) dot += x[nonzero[j]] * y[nonzero[j]];
    const double estimate = nx2 + ref.norms[i] * ref.norms[i] - 2.0 * dot;
    if (estimate <= best + kSlack) {
      near.push_back({estimate, i});
      best = std::min(best, estimate);
    }
  }
  double exact = std::numeric_limits<double>::infinity();
  for (const auto& [estimate, i] : near) {
    if (estimate <= best + kSlack) exact = std::min(exact, squared_within(x, ref.sample[i], exact));
  }
  return std::sqrt(exact);
}

OodMeasure ood_of(const std::vector<controllers::Inputs>& inputs, double quantisation_error, const OodReference& ref,
                  std::size_t points) {
  OodMeasure m;
  std::vector<double> d;
  for (std::size_t i : spread(inputs.size(), points)) d.push_back(nearest_distance(inputs[i], ref));
  if (!d.empty()) {
    m.median = quantile(d, 0.5);
    m.p90 = quantile(d, 0.9);
  }
  if (ref.training_qe > 0.0) m.qe_ratio = quantisation_error / ref.training_qe;
  return m;
}

}  // namespace evonav::trials
