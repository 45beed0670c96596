#include "evolution/checkpoint.hpp"

#include "io/json_fields.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <limits>

namespace evonav::evolution {

nlohmann::json to_json(const EvolutionState& s) {
  nlohmann::json j;
  j["generation"] = s.generation;
  j["next_id"] = s.next_id;
  j["evaluations"] = s.evaluations;
  j["population"] = nlohmann::json::array();
  for (const auto& ind : s.population) {
    nlohmann::json p = {{"id", ind.id}, {"start", ind.start},     {"f1", ind.f1},
                        {"f2", ind.f2}, {"touches", ind.touches}, {"genes", ind.genes}};
    if (ind.clustering.valid) {
      p["clustering"] = {ind.clustering.used, ind.clustering.used_5pct, ind.clustering.dead, ind.clustering.top_share,
                         ind.clustering.quantisation_error};
    }
    if (ind.learning_steps > 0) p["learning_steps"] = ind.learning_steps;
    if (!ind.extra.empty()) p["extra"] = ind.extra;
    j["population"].push_back(std::move(p));
  }
  return j;
}

namespace {

std::vector<double> numbers(const io::JsonFields& f, const std::string& key) {
  const auto& v = f.require(key);
  if (!v.is_array()) f.fail(key, fmt::format("expected an array of numbers, got {}", io::type_name(v)));
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i)
    out.push_back(io::finite_number(v[i], fmt::format("{}[{}]", f.field(key), i)));
  return out;
}

}  // namespace

EvolutionState state_from_json(const nlohmann::json& j, const std::string& file) {
  const io::JsonFields f(j, file);
  constexpr long long kBig = std::numeric_limits<long long>::max();
  constexpr double kHuge = std::numeric_limits<double>::max();
  EvolutionState s;
  s.generation = static_cast<int>(f.integer("generation", 0, std::numeric_limits<int>::max()));
  s.next_id = f.unsigned_or("next_id", 0);
  s.evaluations = f.integer("evaluations", 0, kBig);
  const auto& pop = f.require("population");
  if (!pop.is_array()) f.fail("population", fmt::format("expected an array, got {}", io::type_name(pop)));
  for (std::size_t i = 0; i < pop.size(); ++i) {
    const io::JsonFields p(pop[i], file, fmt::format("population[{}]", i));
    Individual ind;
    ind.id = p.unsigned_or("id", 0);
    ind.start = static_cast<int>(p.integer("start", 0, 1'000'000));
    ind.f1 = p.number("f1", -kHuge, kHuge);
    ind.f2 = p.number("f2", -kHuge, kHuge);
    ind.touches = static_cast<int>(p.integer("touches", 0, std::numeric_limits<int>::max()));
    ind.genes = numbers(p, "genes");
    if (p.has("clustering")) {  // absent in checkpoints of versions before the clustering diagnostics
      const auto c = numbers(p, "clustering");
      if (c.size() != 5) p.fail("clustering", fmt::format("expected 5 numbers, got {}", c.size()));
      ind.clustering = {true, c[0], c[1], c[2], c[3], c[4]};
    }
    ind.learning_steps = p.integer_or("learning_steps", 0, 0, kBig);
    if (p.has("extra")) ind.extra = numbers(p, "extra");
    s.population.push_back(std::move(ind));
  }
  return s;
}

}  // namespace evonav::evolution
