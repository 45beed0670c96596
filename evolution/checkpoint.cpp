#include "evolution/checkpoint.hpp"

#include "io/json_fields.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <limits>

namespace evonav::evolution {

namespace {

nlohmann::json member_json(const Individual& ind) {
  nlohmann::json p = {{"id", ind.id}, {"start", ind.start},     {"f1", ind.f1},
                      {"f2", ind.f2}, {"touches", ind.touches}, {"genes", ind.genes}};
  if (ind.clustering.valid) {
    p["clustering"] = {ind.clustering.used, ind.clustering.used_5pct, ind.clustering.dead, ind.clustering.top_share,
                       ind.clustering.quantisation_error};
  }
  if (ind.learning_steps > 0) p["learning_steps"] = ind.learning_steps;
  if (!ind.extra.empty()) p["extra"] = ind.extra;
  return p;
}

}  // namespace

nlohmann::json to_json(const EvolutionState& s) {
  nlohmann::json j;
  j["generation"] = s.generation;
  j["next_id"] = s.next_id;
  j["evaluations"] = s.evaluations;
  j["population"] = nlohmann::json::array();
  for (const auto& ind : s.population) j["population"].push_back(member_json(ind));
  if (!s.search.empty()) j["search"] = nlohmann::json::parse(s.search);  // another algorithm's state; NSGA-II checkpoints keep their bytes
  if (!s.curriculum.empty() || s.curriculum_level > 0) {  // a curriculum's (its bands are the config's)
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : s.curriculum) rows.push_back({r.generation, r.level, r.reached_share});
    j["curriculum"] = {{"level", s.curriculum_level}, {"rows", rows}};
  }
  // Validation state only in runs that validate, so the checkpoints of the others keep their bytes.
  if (!s.validation.empty()) {
    j["validation"] = nlohmann::json::array();
    for (const auto& r : s.validation) {
      nlohmann::json row = {r.generation, r.id, r.train_f1, r.train_f2, r.f1, r.f2, r.reached};
      // the other objectives only when there are some: other checkpoints keep their bytes
      for (std::size_t k = 0; k < r.extra.size(); ++k) {
        row.push_back(k < r.train_extra.size() ? r.train_extra[k] : 0.0);
        row.push_back(r.extra[k]);
      }
      j["validation"].push_back(row);
    }
    j["champions"] = nlohmann::json::array();
    for (const auto& c : s.champions) {
      j["champions"].push_back({{"generation", c.generation},
                                {"f1", c.f1},
                                {"f2", c.f2},
                                {"reached", c.reached},
                                {"member", member_json(c.member)}});
      if (!c.extra.empty()) j["champions"].back()["extra"] = c.extra;  // only then: other checkpoints keep their bytes
    }
    j["validations_since_better"] = s.validations_since_better;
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

constexpr long long kBig = std::numeric_limits<long long>::max();
constexpr double kHuge = std::numeric_limits<double>::max();

Individual member_from(const io::JsonFields& p) {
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
  return ind;
}

}  // namespace

EvolutionState state_from_json(const nlohmann::json& j, const std::string& file) {
  const io::JsonFields f(j, file);
  EvolutionState s;
  s.generation = static_cast<int>(f.integer("generation", 0, std::numeric_limits<int>::max()));
  s.next_id = f.unsigned_or("next_id", 0);
  s.evaluations = f.integer("evaluations", 0, kBig);
  const auto& pop = f.require("population");
  if (!pop.is_array()) f.fail("population", fmt::format("expected an array, got {}", io::type_name(pop)));
  for (std::size_t i = 0; i < pop.size(); ++i) {
    s.population.push_back(member_from(io::JsonFields(pop[i], file, fmt::format("population[{}]", i))));
  }
  if (f.has("search")) s.search = f.require("search").dump();  // read back by the algorithm, which checks it
  if (f.has("curriculum")) {
    const auto cur = f.object("curriculum");
    s.curriculum_level = static_cast<int>(cur.integer("level", 0, 1000));
    for (const auto& r : cur.require("rows")) {
      if (!r.is_array() || r.size() != 3 || !r[0].is_number_integer() || !r[1].is_number_integer())
        cur.fail("rows", "expected [generation, level, reached_share] rows (two integers and a number)");
      CurriculumRow row;
      row.generation = r[0].get<int>();
      row.level = r[1].get<int>();
      row.reached_share = io::finite_number(r[2], cur.field("rows"));
      s.curriculum.push_back(row);
    }
  }
  if (f.has("validation")) {
    const auto& rows = f.require("validation");
    if (!rows.is_array()) f.fail("validation", "expected an array of rows");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& r = rows[i];
      const auto where = fmt::format("{}: validation[{}]", file, i);
      if (!r.is_array() || r.size() < 7 || r.size() % 2 == 0 || !r[0].is_number_integer() ||
          !r[1].is_number_unsigned()) {
        throw io::InputError(where +
                             ": expected [generation, id, train_f1, train_f2, f1, f2, reached] and a (training, "
                             "validation) pair for each other objective");
      }
      ValidationRow row{r[0].get<int>(), r[1].get<std::uint64_t>(), io::finite_number(r[2], where),
                        io::finite_number(r[3], where), io::finite_number(r[4], where),
                        io::finite_number(r[5], where), io::finite_number(r[6], where)};
      for (std::size_t k = 7; k + 1 < r.size(); k += 2) {
        row.train_extra.push_back(io::finite_number(r[k], where));
        row.extra.push_back(io::finite_number(r[k + 1], where));
      }
      s.validation.push_back(std::move(row));
    }
    const auto& champions = f.require("champions");
    if (!champions.is_array()) f.fail("champions", "expected an array");
    for (std::size_t i = 0; i < champions.size(); ++i) {
      const io::JsonFields c(champions[i], file, fmt::format("champions[{}]", i));
      Validated v;
      v.generation = static_cast<int>(c.integer("generation", 0, std::numeric_limits<int>::max()));
      v.f1 = c.number("f1", -kHuge, kHuge);
      v.f2 = c.number("f2", -kHuge, kHuge);
      v.reached = c.number("reached", 0.0, 1.0);
      v.member = member_from(c.object("member"));
      if (c.has("extra")) {
        const auto& extra = c.require("extra");
        if (!extra.is_array()) c.fail("extra", "expected an array of numbers");
        for (std::size_t k = 0; k < extra.size(); ++k)
          v.extra.push_back(io::finite_number(extra[k], fmt::format("{}: champions[{}].extra[{}]", file, i, k)));
      }
      s.champions.push_back(std::move(v));
    }
    s.validations_since_better = static_cast<int>(f.integer("validations_since_better", 0, 1'000'000'000));
  }
  return s;
}

}  // namespace evonav::evolution
