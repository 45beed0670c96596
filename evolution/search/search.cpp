#include "evolution/search/search.hpp"

#include "evolution/config.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <numeric>

namespace evonav::evolution {

SearchRegistry::SearchRegistry() : Registry("algorithm") {
  add(make_openai_es());
  add(make_cmaes());
  add(make_xnes());
  add(make_novelty());
  add(make_map_elites());
}

SearchRegistry& SearchRegistry::instance() {
  static SearchRegistry registry;  // thread-safe initialisation
  return registry;
}

void require_one_objective(const EvolutionConfig& c, const std::string& where, const std::string& algorithm) {
  if (c.mode == Mode::moop) {
    throw io::InputError(fmt::format(
        "{}: algorithm: '{}' searches on one objective: give mode soop-f1, soop-f2 or soop, not moop", where, algorithm));
  }
}

std::vector<std::size_t> best_first(const std::vector<double>& fitness) {
  std::vector<std::size_t> order(fitness.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b]; });
  return order;
}

void require_population(const EvolutionConfig& c, const std::string& where, const std::string& algorithm, int least) {
  if (c.population < least) {
    throw io::InputError(
        fmt::format("{}: population: {} is too small for {} (at least {})", where, c.population, algorithm, least));
  }
}

std::vector<double> state_numbers(const io::JsonFields& f, const char* key, std::size_t count) {
  const auto& a = f.require(key);
  if (!a.is_array() || a.size() != count) f.fail(key, fmt::format("expected {} numbers", count));
  std::vector<double> out;
  out.reserve(count);
  for (const auto& x : a) out.push_back(io::finite_number(x, f.field(key)));
  return out;
}

}  // namespace evonav::evolution
