// The coordinates the evolution strategies search in: each gene in units of half its bound's width about the
// bound's centre (z = (gene - centre) / half-width), so that one step size suits every gene. A point outside
// [-1, 1] maps to a gene clipped to its bounds.
#pragma once

#include "controllers/kind.hpp"
#include "evolution/random.hpp"

#include <algorithm>
#include <vector>

namespace evonav::evolution {

class GeneSpace {
 public:
  explicit GeneSpace(const std::vector<controllers::GeneBounds>& bounds) : bounds_(bounds) {
    for (const auto& b : bounds_) {
      centre_.push_back((b.lo + b.hi) / 2.0);
      half_.push_back(std::max(1e-12, (b.hi - b.lo) / 2.0));
    }
  }
  std::size_t size() const { return bounds_.size(); }
  double gene(std::size_t i, double z) const {
    return std::clamp(centre_[i] + half_[i] * z, bounds_[i].lo, bounds_[i].hi);
  }
  std::vector<double> genes(const std::vector<double>& z) const {
    std::vector<double> out(z.size());
    for (std::size_t i = 0; i < z.size(); ++i) out[i] = gene(i, z[i]);
    return out;
  }
  // The genes of the point mean + sigma step.
  std::vector<double> genes(const std::vector<double>& mean, double sigma, const std::vector<double>& step) const {
    std::vector<double> out(mean.size());
    for (std::size_t i = 0; i < mean.size(); ++i) out[i] = gene(i, mean[i] + sigma * step[i]);
    return out;
  }
  // The point of `genes` (a warm start).
  std::vector<double> point(const std::vector<double>& genes) const {
    std::vector<double> z(genes.size());
    for (std::size_t i = 0; i < genes.size(); ++i) z[i] = (genes[i] - centre_[i]) / half_[i];
    return z;
  }
  // A strategy's first point: the warm start's when it has one, else drawn (draw) from stream `name` of `seed`.
  std::vector<double> first(const std::vector<double>& start, const std::vector<controllers::GeneBounds>& initial,
                            std::uint64_t seed, const char* name) const {
    if (!start.empty()) return point(start);
    Rng rng = stream(seed, name);
    return draw(rng, initial);
  }
  // A point drawn uniformly within the kind's initial bounds, gene by gene.
  std::vector<double> draw(Rng& rng, const std::vector<controllers::GeneBounds>& initial) const {
    std::vector<double> z;
    for (std::size_t i = 0; i < bounds_.size(); ++i) z.push_back((rng.uniform(initial[i].lo, initial[i].hi) - centre_[i]) / half_[i]);
    return z;
  }

 private:
  std::vector<controllers::GeneBounds> bounds_;
  std::vector<double> centre_, half_;
};

}  // namespace evonav::evolution
