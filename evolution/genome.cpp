#include "evolution/genome.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace evonav::evolution {

using io::InputError;
using io::JsonFields;

const controllers::ControllerKind& Genome::kind_ref() const { return controllers::KindRegistry::instance().get(kind); }

Genome random_genome(const std::string& kind, const controllers::ControllerParams& params, Rng& rng) {
  Genome g;
  g.kind = kind;
  g.params = params;
  const auto& k = g.kind_ref();
  k.check(params);
  for (const auto& b : k.bounds(params)) g.genes.push_back(rng.uniform(b.lo, b.hi));
  return g;
}

void validate(const Genome& g, const std::string& where) {
  const auto* kind = controllers::KindRegistry::instance().find(g.kind);
  if (kind == nullptr) {
    throw InputError(fmt::format("{}: kind: unknown controller kind '{}' (known: {})", where, g.kind,
                                 controllers::KindRegistry::instance().known()));
  }
  try {
    kind->check(g.params);
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("{}: params: {}", where, e.what()));
  }
  const auto bounds = kind->bounds(g.params);
  if (g.genes.size() != bounds.size()) {
    throw InputError(fmt::format("{}: genes: {} genes, but kind '{}' with {} neurons needs {}", where, g.genes.size(),
                                 g.kind, g.params.neurons, bounds.size()));
  }
  for (std::size_t i = 0; i < g.genes.size(); ++i) {
    const double v = g.genes[i];
    if (!std::isfinite(v)) throw InputError(fmt::format("{}: genes[{}]: {} is not finite", where, i, v));
    if (v < bounds[i].lo || v > bounds[i].hi) {
      throw InputError(fmt::format("{}: genes[{}]: {} is outside the bounds [{}, {}] of kind '{}'", where, i, v,
                                   bounds[i].lo, bounds[i].hi, g.kind));
    }
  }
}

}  // namespace evonav::evolution
