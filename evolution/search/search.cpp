#include "evolution/search/search.hpp"

#include "evolution/config.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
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

std::vector<std::vector<double>> state_rows(const io::JsonFields& f, const char* key, std::size_t rows,
                                            std::size_t width, std::size_t most) {
  const auto& a = f.require(key);
  if (!a.is_array()) f.fail(key, fmt::format("expected an array of rows, got {}", io::type_name(a)));
  if (rows != kAnyRows && a.size() != rows) f.fail(key, fmt::format("expected {} rows, got {}", rows, a.size()));
  if (rows == kAnyRows && a.size() > most) f.fail(key, fmt::format("expected at most {} rows, got {}", most, a.size()));
  std::vector<std::vector<double>> out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto row = fmt::format("{}[{}]", key, i);
    if (!a[i].is_array() || a[i].size() != width) {
      f.fail(row, fmt::format("expected {} numbers, got {}", width,
                              a[i].is_array() ? fmt::format("{}", a[i].size()) : io::type_name(a[i])));
    }
    std::vector<double> r;
    r.reserve(width);
    for (const auto& x : a[i]) r.push_back(io::finite_number(x, f.field(row)));
    out.push_back(std::move(r));
  }
  return out;
}

void require_descriptors(const std::vector<std::vector<double>>& behaviour, std::size_t members, std::size_t width,
                         const std::string& algorithm) {
  if (behaviour.size() != members) {
    throw io::InputError(fmt::format("behaviour: {} needs one descriptor per member ({}), got {}", algorithm, members,
                                     behaviour.size()));
  }
  for (std::size_t i = 0; i < behaviour.size(); ++i) {
    if (behaviour[i].size() != width) {
      throw io::InputError(fmt::format("behaviour[{}]: {} needs descriptors of {} numbers, got {}", i, algorithm, width,
                                       behaviour[i].size()));
    }
    for (const double v : behaviour[i]) {
      if (!std::isfinite(v)) throw io::InputError(fmt::format("behaviour[{}]: {} is not a finite number", i, v));
    }
  }
}

}  // namespace evonav::evolution
