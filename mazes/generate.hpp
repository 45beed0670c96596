// Seeded maze families. generate_maze(family, seed, params) gives the same maze, to the byte, on any machine and at
// any thread count: every draw comes from the project's xoshiro streams (io/random.hpp) as integers, and every
// coordinate is an integer number of millimetres. A maze is kept only when every target is reachable from every
// start (mazes/cspace.hpp) and every start is at least kMinStartPathCm of shortest path from every target; otherwise
// the next sub-seed of the same seed is tried, up to kGenerateTries times.
//
//   grid       a perfect maze on a grid of cells (depth-first search), corridors one cell wide, optional loops
//   rooms      a grid of rooms of jittered sizes, joined by doorways (a spanning tree, and optional extra doors)
//   pillars    an open arena with boxes and discs at a given density
//   corridors  the paper's testing-maze shape: the start in a narrow corridor along one wall, the target far across
//              the arena behind obstacles
#pragma once

#include "mazes/maze.hpp"

#include <map>
#include <string>
#include <vector>

namespace evonav::mazes {

struct FamilyParam {
  std::string name;
  double lo = 0, hi = 0, fallback = 0;
  bool integer = false;
  std::string doc;
};

struct FamilyInfo {
  std::string name;
  int version = 1;
  std::string doc;
  std::vector<FamilyParam> params;
};

// Every family, in the order above.
const std::vector<FamilyInfo>& maze_families();
// The family of that name; throws InputError naming the known families.
const FamilyInfo& maze_family(const std::string& name);

using MazeParams = std::map<std::string, double>;

// Every parameter of `family`: the given ones checked (a known name, inside its range, whole where it must be), the
// rest at their defaults. Throws InputError naming the parameter, the value and what is allowed.
MazeParams resolve_params(const FamilyInfo& family, const MazeParams& given);

// Tries per seed before giving up.
inline constexpr int kGenerateTries = 20;
// The least shortest path (cm, to the touch region) from any start to any target of a generated maze: more than a
// grid cell of the default 12 cm, so that no episode starts beside its target and is won at once.
inline constexpr double kMinStartPathCm = 20.0;

struct Generated {
  Maze maze;
  int attempt = 0;  // the sub-seed that gave a reachable maze (0: the first try)
};

// What generate_maze measures of the maze it keeps. Both make the same maze: the same tries, each kept or passed over
// by the same exact reachability and start-to-target checks. `all` adds the measures a maze file records (its
// min_clearance_cm and free_area_fraction are most of the cost of making a maze); `walls` leaves the maze without
// measures, for a caller that needs only its walls, starts and targets (a training episode, a geometry hash).
enum class Measured { all, walls };

// The maze of `family` for `seed` and `params` (resolved here), reachable for a robot of `radius`, named
// "<family>-<seed>", with its provenance and (with Measured::all) its measures. Throws InputError when no try of
// kGenerateTries gives a reachable maze.
Generated generate_maze(const std::string& family, std::uint64_t seed, const MazeParams& params = {},
                        double radius = kDefaultClearance, Measured measured = Measured::all);

}  // namespace evonav::mazes
