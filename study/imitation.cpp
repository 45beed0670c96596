#include "study/imitation.hpp"

#include "controllers/cpnc.hpp"
#include "evolution/random.hpp"
#include "evolution/search/search.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace evonav::study {

using evolution::default_search_settings;
using evolution::Rng;
using evolution::SearchRegistry;
using evolution::SearchSetup;
using evolution::stream;

std::size_t ImitationData::steps() const {
  std::size_t n = 0;
  for (const auto& e : episodes) n += e.size();
  return n;
}

double imitation_loss(const controllers::ControllerKind& kind, const controllers::ControllerParams& params,
                      std::span<const double> genes, const ImitationData& data) {
  const auto student = kind.build(genes, params);
  double sum = 0.0;
  std::size_t n = 0;
  const double m = data.max_wheel;
  for (const auto& episode : data.episodes) {
    student->begin_episode(false);
    for (const auto& step : episode) {
      const auto w = student->act(step.x);
      const double dl = std::clamp(w.left, -m, m) - step.y.left, dr = std::clamp(w.right, -m, m) - step.y.right;
      sum += (dl * dl + dr * dr) / 2.0;
      ++n;
    }
  }
  return n == 0 ? 0.0 : sum / static_cast<double>(n);
}

void check_fit(const FitOptions& o, const std::string& kind) {
  if (std::find(std::begin(kFitters), std::end(kFitters), o.fitter) == std::end(kFitters))
    throw io::InputError(fmt::format("--fitter {}: unknown (allowed: es, adam, rule)", o.fitter));
  if (o.fitter == "adam" && kind != "ffnc" && kind != "elman" && kind != "ctrnn") {
    throw io::InputError(
        fmt::format("--fitter adam: fits an ffnc, elman or ctrnn (this student: {}); es fits any kind", kind));
  }
  if (o.fitter == "rule" && kind != "cpnc")
    throw io::InputError(fmt::format("--fitter rule: fits a cpnc only (this student: {}); es fits any kind", kind));
  const auto positive = [](double v, const char* name, double hi) {
    if (!(v > 0.0 && v <= hi)) throw io::InputError(fmt::format("{} {}: allowed above 0, up to {}", name, v, hi));
  };
  positive(o.sigma, "--sigma", 10.0);
  positive(o.learning_rate, "--learning-rate", 10.0);
  positive(static_cast<double>(o.generations), "--generations", 1e6);
  positive(static_cast<double>(o.epochs), "--epochs", 1e6);
  positive(static_cast<double>(o.rule_iterations), "--rule-iterations", 1e6);
  positive(static_cast<double>(o.batch), "--batch", 1e9);
  positive(static_cast<double>(o.bptt), "--bptt", 1e6);
  if (o.population != 0 && o.population < 4)
    throw io::InputError(fmt::format("--population {}: allowed 0 (CMA-ES's default) or at least 4", o.population));
}

namespace {

std::vector<double> drawn_genes(const controllers::ControllerKind& kind, const controllers::ControllerParams& params,
                                std::uint64_t seed) {
  Rng rng = stream(seed, "imitate-init");
  std::vector<double> genes;
  for (const auto& b : kind.initial_bounds(params)) genes.push_back(rng.uniform(b.lo, b.hi));
  return genes;
}

// Whole demonstrations drawn (without repeats) until they hold `steps` steps: generation g's minibatch.
ImitationData minibatch(const ImitationData& data, std::size_t steps, Rng& rng) {
  if (data.steps() <= steps) return data;
  std::vector<std::size_t> order(data.episodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  ImitationData out;
  out.max_wheel = data.max_wheel;
  std::size_t held = 0;
  for (std::size_t k = 0; k < order.size() && held < steps; ++k) {
    const auto pick = k + static_cast<std::size_t>(rng.uniform() * static_cast<double>(order.size() - k));
    std::swap(order[k], order[std::min(pick, order.size() - 1)]);
    out.episodes.push_back(data.episodes[order[k]]);
    held += out.episodes.back().size();
  }
  return out;
}

}  // namespace

std::vector<double> fit_by_es(const controllers::ControllerKind& kind, const controllers::ControllerParams& params,
                              std::vector<double> start, const ImitationData& data, const FitOptions& o) {
  const auto bounds = kind.bounds(params);
  SearchSetup s;
  s.settings = default_search_settings();
  s.settings.set("es_initial_sigma", o.sigma);
  s.bounds = bounds;
  s.initial = kind.initial_bounds(params);
  s.seed = o.seed;
  s.population = o.population > 0
                     ? o.population
                     : 4 + static_cast<int>(std::floor(3.0 * std::log(static_cast<double>(bounds.size()))));
  s.start = start;
  auto cma = SearchRegistry::instance().get("cmaes").make(s);
  std::vector<double> best = std::move(start);
  double best_loss = imitation_loss(kind, params, best, data);
  std::vector<double> candidate;  // the best sample of the generations since the last whole-data check
  double candidate_loss = std::numeric_limits<double>::infinity();
  for (int g = 1; g <= o.generations; ++g) {
    Rng rng = stream(o.seed, "imitate-batch", static_cast<std::uint64_t>(g));
    const auto batch = minibatch(data, o.batch, rng);
    const auto xs = cma->ask(g);
    std::vector<double> loss(xs.size());
    tbb::parallel_for(std::size_t{0}, xs.size(),
                      [&](std::size_t k) { loss[k] = imitation_loss(kind, params, xs[k], batch); });
    std::vector<double> fitness;
    for (std::size_t k = 0; k < xs.size(); ++k) {
      fitness.push_back(-loss[k]);
      if (loss[k] < candidate_loss) {
        candidate_loss = loss[k];
        candidate = xs[k];
      }
    }
    cma->tell(fitness, {});
    if (g % 10 == 0 || g == o.generations) {  // the candidate on the whole data set
      const double whole = imitation_loss(kind, params, candidate, data);
      if (whole < best_loss) {
        best_loss = whole;
        best = candidate;
      }
      candidate_loss = std::numeric_limits<double>::infinity();
    }
  }
  return best;
}

std::vector<double> fit_cpnc_by_rule(const controllers::ControllerParams& params, const ImitationData& data,
                                     const FitOptions& o) {
  const controllers::Layout l{params.neurons};
  std::vector<const Labelled*> steps;
  for (const auto& e : data.episodes) {
    for (const auto& s : e) steps.push_back(&s);
  }
  if (steps.empty()) throw io::InputError("imitation: no steps to fit the rule to");
  std::vector<double> genes(static_cast<std::size_t>(l.count()), 0.0);
  genes[static_cast<std::size_t>(l.slope())] = controllers::kSlopeHi;
  // Prototypes drawn among the inputs, distinct where the data allows (a few tries each).
  Rng rng = stream(o.seed, "imitate-rule");
  std::vector<std::size_t> chosen;
  for (int j = 0; j < l.neurons; ++j) {
    std::size_t pick = 0;
    for (int tries = 0; tries < 20; ++tries) {
      pick = static_cast<std::size_t>(rng.uniform() * static_cast<double>(steps.size()));
      const bool seen =
          std::any_of(chosen.begin(), chosen.end(), [&](std::size_t c) { return steps[c]->x == steps[pick]->x; });
      if (!seen) break;
    }
    chosen.push_back(pick);
    for (int i = 0; i < controllers::kInputs; ++i)
      genes[static_cast<std::size_t>(l.first(j, i))] = steps[pick]->x[static_cast<std::size_t>(i)];
  }
  std::vector<int> winner(steps.size(), -1);
  for (int it = 0; it < o.rule_iterations; ++it) {
    const controllers::Cpnc net(genes, params);
    bool moved = false;
    std::vector<std::array<double, controllers::kInputs>> sum(static_cast<std::size_t>(l.neurons));
    std::vector<std::size_t> count(static_cast<std::size_t>(l.neurons), 0);
    for (auto& s : sum) s.fill(0.0);
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const int w = net.winner(steps[k]->x);
      moved = moved || w != winner[k];
      winner[k] = w;
      ++count[static_cast<std::size_t>(w)];
      for (int i = 0; i < controllers::kInputs; ++i)
        sum[static_cast<std::size_t>(w)][static_cast<std::size_t>(i)] += steps[k]->x[static_cast<std::size_t>(i)];
    }
    if (!moved) break;
    for (int j = 0; j < l.neurons; ++j) {  // an empty class keeps its prototype
      if (count[static_cast<std::size_t>(j)] == 0) continue;
      for (int i = 0; i < controllers::kInputs; ++i)
        genes[static_cast<std::size_t>(l.first(j, i))] = sum[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)] /
                                                         static_cast<double>(count[static_cast<std::size_t>(j)]);
    }
  }
  // The Grossberg layer: each class's mean action, sigma(s G) - 0.5 = mean, within G's bounds.
  const controllers::Cpnc net(genes, params);
  std::vector<double> left(static_cast<std::size_t>(l.neurons), 0.0), right(left);
  std::vector<std::size_t> count(left.size(), 0);
  for (const auto* s : steps) {
    const auto w = static_cast<std::size_t>(net.winner(s->x));
    left[w] += s->y.left;
    right[w] += s->y.right;
    ++count[w];
  }
  const auto weight = [](double mean) {
    const double o = std::clamp(mean + 0.5, 1e-9, 1.0 - 1e-9);
    return std::clamp(std::log(o / (1.0 - o)) / controllers::kSlopeHi, controllers::kSecondLo, controllers::kSecondHi);
  };
  for (int j = 0; j < l.neurons; ++j) {
    const auto c = static_cast<double>(std::max<std::size_t>(1, count[static_cast<std::size_t>(j)]));
    genes[static_cast<std::size_t>(l.second(j, 0))] = weight(left[static_cast<std::size_t>(j)] / c);
    genes[static_cast<std::size_t>(l.second(j, 1))] = weight(right[static_cast<std::size_t>(j)] / c);
  }
  return genes;
}

std::vector<double> fit_imitation(const controllers::ControllerKind& kind, const controllers::ControllerParams& params,
                                  std::vector<double> start, const ImitationData& data, const FitOptions& options) {
  check_fit(options, kind.name());
  if (options.fitter == "rule") return fit_cpnc_by_rule(params, data, options);
  if (start.empty()) start = drawn_genes(kind, params, options.seed);
  if (options.fitter == "adam") return fit_by_adam(kind, params, std::move(start), data, options);
  return fit_by_es(kind, params, std::move(start), data, options);
}

}  // namespace evonav::study
