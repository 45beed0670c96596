// A curriculum for fresh training mazes (maze_schedule: fresh): levels of a maze measure that the run advances
// through as the population learns, after the level-based curricula of evolutionary robotics and the frontier of
// PLR (Jiang et al. 2021). Config:
//
//   "curriculum": {"measure": "shortest_path_cm", "levels": 4, "advance_at": 0.5, "calibration": 200}
//
// The difficulty of a maze is its measure (the shortest start-target path, the turns of that path, or minus the
// least clearance along it, so that larger is harder). A calibration sample of `calibration` fresh mazes (stream
// "curriculum-calibration" of the run seed) gives the levels: level l (0 the easiest) holds the difficulties between
// the sample's l/L and (l+1)/L quantiles, the first open below and the last above. Every generation draws its K
// fresh mazes from the current level (a drawn maze of another level is passed over), and after it the run moves
// one level up when the reached share, the mean over the population of the share of each member's scored episodes
// that touched a target, is at least `advance_at`. The level of each generation is in the checkpoint and in RUN/curriculum.csv, which replays
// (view, test --ood) read to make a generation's mazes again.
#pragma once

#include "evolution/fresh.hpp"

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <set>
#include <string>
#include <vector>

namespace evonav::evolution {

struct Curriculum {
  std::string measure;  // empty: none
  int levels = 4;
  double advance_at = 0.5;
  int calibration = 200;
  bool enabled() const { return !measure.empty(); }
};

inline constexpr std::array<const char*, 3> kCurriculumMeasures = {"shortest_path_cm", "turns", "min_clearance_cm"};

// Field `key` of `f` (an object); throws io::InputError naming the field and what is allowed.
Curriculum curriculum_from(const io::JsonFields& f, const std::string& key);
nlohmann::json to_json(const Curriculum& c);

// A maze's difficulty by `measure` (larger harder), from its generator's measures; io::InputError without them.
double difficulty(const mazes::Maze& m, const std::string& measure);

struct Band {
  double lo = 0.0, hi = 0.0;  // difficulties, both included
  bool holds(double d) const { return d >= lo && d <= hi; }
};
// The levels' bands of difficulty, from the calibration sample of `sources` (kept apart from `excluded`).
std::vector<Band> curriculum_bands(const Curriculum& cur, const std::vector<FreshSource>& sources,
                                   std::uint64_t seed, const std::set<std::string>& excluded, double radius);

// One generation of a curriculum: its level and band, and the population's reached share that decided the next.
struct CurriculumRow {
  int generation = 0, level = 0;
  double lo = 0.0, hi = 0.0, reached_share = 0.0;
};
// RUN/curriculum.csv: generation,level,difficulty_lo,difficulty_hi,reached_share (the open ends as -inf/inf).
std::string curriculum_csv(const std::vector<CurriculumRow>& rows);
// The level of each generation (index generation - 1) from such a file; io::InputError naming it when damaged.
std::vector<int> read_curriculum_levels(const std::string& path);

}  // namespace evonav::evolution
