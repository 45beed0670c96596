#include "evolution/curriculum.hpp"

#include "io/csv.hpp"
#include "io/number.hpp"
#include "io/json_fields.hpp"
#include "io/random.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace evonav::evolution {

Curriculum curriculum_from(const io::JsonFields& parent, const std::string& key) {
  const auto f = parent.object(key);
  f.only({"measure", "levels", "advance_at", "calibration", "comment"});
  Curriculum c;
  c.measure = f.string("measure");
  if (std::find_if(kCurriculumMeasures.begin(), kCurriculumMeasures.end(),
                   [&](const char* m) { return c.measure == m; }) == kCurriculumMeasures.end()) {
    f.fail("measure", fmt::format("'{}' is unknown (allowed: {})", c.measure, fmt::join(kCurriculumMeasures, ", ")));
  }
  c.levels = static_cast<int>(f.integer_or("levels", c.levels, 2, 20));
  c.advance_at = f.number_or("advance_at", c.advance_at, 0.0, 1.0);
  if (c.advance_at <= 0.0) f.fail("advance_at", "expected a share above 0 and at most 1");
  c.calibration = static_cast<int>(f.integer_or("calibration", c.calibration, 10, 10000));
  if (c.calibration < c.levels)
    f.fail("calibration", fmt::format("{} mazes cannot calibrate {} levels", c.calibration, c.levels));
  return c;
}

nlohmann::json to_json(const Curriculum& c) {
  return {{"measure", c.measure}, {"levels", c.levels}, {"advance_at", c.advance_at}, {"calibration", c.calibration}};
}

double difficulty(const mazes::Maze& m, const std::string& measure) {
  if (!m.measures) throw io::InputError(fmt::format("maze '{}': no measures for a curriculum", m.name));
  if (measure == "turns") return m.measures->turns;
  if (measure == "min_clearance_cm") return -m.measures->min_clearance_cm;
  return m.measures->shortest_path_cm;
}

std::vector<Band> curriculum_bands(const Curriculum& cur, const std::vector<FreshSource>& sources,
                                   std::uint64_t seed, const std::set<std::string>& excluded, double radius) {
  const auto sample =
      fresh_sample(sources, cur.calibration, io::stream_seed(seed, "curriculum-calibration"), 0, excluded, radius);
  std::vector<double> d;
  for (const auto& m : sample) d.push_back(difficulty(m, cur.measure));
  std::sort(d.begin(), d.end());
  const auto quantile = [&](int l) {
    return d[static_cast<std::size_t>(std::lround(static_cast<double>(l) / cur.levels * (d.size() - 1)))];
  };
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<Band> out;
  for (int l = 0; l < cur.levels; ++l)
    out.push_back({l == 0 ? -inf : quantile(l), l == cur.levels - 1 ? inf : quantile(l + 1)});
  return out;
}

std::string curriculum_csv(const std::vector<CurriculumRow>& rows) {
  std::string s = "generation,level,difficulty_lo,difficulty_hi,reached_share\n";
  for (const auto& r : rows)
    s += fmt::format("{},{},{},{},{}\n", r.generation, r.level, io::number(r.lo), io::number(r.hi),
                     io::number(r.reached_share));
  return s;
}

std::vector<int> read_curriculum_levels(const std::string& path) {
  const auto t = io::read_csv(path);
  const auto g = t.column("generation"), l = t.column("level");
  std::vector<int> out;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (std::stoi(t.cell(r, g)) != static_cast<int>(r) + 1)
      throw io::InputError(fmt::format("{}: row {}: expected generation {}", path, r + 1, r + 1));
    out.push_back(std::stoi(t.cell(r, l)));
  }
  return out;
}

}  // namespace evonav::evolution
