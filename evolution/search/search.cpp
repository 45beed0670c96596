#include "evolution/search/search.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <utility>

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

std::vector<SearchSetting> every_search_setting() {
  std::vector<SearchSetting> out;
  for (const auto& name : SearchRegistry::instance().added()) {
    for (auto& d : SearchRegistry::instance().get(name).settings()) {
      const bool seen = std::any_of(out.begin(), out.end(), [&](const SearchSetting& o) { return o.name == d.name; });
      if (!seen) out.push_back(std::move(d));
    }
  }
  return out;
}

SearchSettings default_search_settings() { return SearchSettings::defaults(every_search_setting()); }

std::vector<std::string> unread_search_settings(const SearchSettings& s, const std::string& algorithm) {
  // Each setting with the algorithms that read it; a line per set of algorithms, in the order of its first setting.
  std::map<std::string, std::vector<std::string>> readers_of;  // setting -> the algorithms that declare it
  for (const auto& name : SearchRegistry::instance().added()) {
    for (const auto& d : SearchRegistry::instance().get(name).settings()) readers_of[d.name].push_back(name);
  }
  std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> lines;  // (readers, changed labels)
  for (const auto& d : every_search_setting()) {
    const auto& readers = readers_of[d.name];
    if (!changed(d, s) || std::find(readers.begin(), readers.end(), algorithm) != readers.end()) continue;
    auto it = std::find_if(lines.begin(), lines.end(), [&](const auto& l) { return l.first == readers; });
    if (it == lines.end()) it = lines.insert(lines.end(), {readers, {}});
    it->second.push_back(setting_label(d, s));
  }
  std::vector<std::string> out;
  for (const auto& [readers, labels] : lines) {
    const bool one = labels.size() == 1;
    out.push_back(fmt::format("{} {} no effect: {} counts only with algorithm {} (this run: {})",
                              fmt::join(labels, ", "), one ? "has" : "have", one ? "it" : "each",
                              fmt::join(readers, " or "), algorithm));
  }
  return out;
}

SearchSetting behaviour_setting() {
  return SearchSetting::choice("behaviour", {"final_position", "wall_and_heading"},
                               "the behaviour descriptor: the final position over the arena, or the shares of steps "
                               "near a wall and heading for the target");
}

SearchSetting initial_sigma_setting() {
  return SearchSetting::number("es_initial_sigma", 0.3, 1e-6, 10.0,
                               "the first step size, in half-widths of each gene's bounds");
}

void require_one_objective(bool multi_objective, const std::string& where, const std::string& algorithm) {
  if (multi_objective) {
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

void require_population(int population, const std::string& where, const std::string& algorithm, int least) {
  if (population < least) {
    throw io::InputError(
        fmt::format("{}: population: {} is too small for {} (at least {})", where, population, algorithm, least));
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
