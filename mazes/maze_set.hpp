// Maze sets: named splits (train, validation, test, or any names) of generated mazes or of maze files.
//
//   {"name": "grid-small", "family": "grid", "params": {"cell": 20},
//    "splits": {"train": [0, 99], "validation": [1000, 1099], "test": [2000, 2999]}}
//
// A split is an inclusive seed range of the set's family, or a list of maze files (relative to the set file). A set
// of several families has "parts": [{"family", "params", "splits"}, ...]; a split then holds the mazes of every part
// that names it, part by part. No maze may be in two splits: splits are compared by a geometry hash (the arena and
// the walls, boxes and discs, sorted and rounded to 0.01 mm), not by seed, so a layout that two seeds give is caught.
// The hashes of generated mazes are cached (cache_dir()), so that a use does not generate every maze again.
#pragma once

#include "mazes/generate.hpp"
#include "mazes/maze.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace evonav::io {
class JsonFields;
}

namespace evonav::mazes {

// One maze of a split: generated (family, params, seed) or a file.
struct SetEntry {
  std::string family;  // empty for a file
  MazeParams params;
  std::uint64_t seed = 0;
  std::string file;  // the path of a file entry

  std::string label() const;  // "<family>-<seed>", or the file's path
};

struct MazeSet {
  std::string name, file;
  std::vector<std::string> split_names;  // train, validation, test, then the others alphabetically
  // The entries of split `name`; throws InputError naming the splits there are.
  std::vector<SetEntry> entries(const std::string& name) const;

  struct Part {
    std::string family;
    MazeParams params;
    std::vector<std::pair<std::string, std::vector<SetEntry>>> splits;
  };
  std::vector<Part> parts;
};

// Reads and checks a set file (families, params, ranges, files that exist). Throws InputError naming the field.
MazeSet load_maze_set(const std::string& path);

// The maze of an entry: generated (through the cache of made mazes, measured as `measured` asks), or loaded and
// validated for `radius`.
Maze make_entry(const SetEntry& e, double radius = kDefaultClearance, Measured measured = Measured::all);

// A generator family and its parameters as a set part gives them: "family" (empty when absent) and "params",
// resolved (every parameter, checked). Throws InputError naming the field.
struct FamilySpec {
  std::string family;
  MazeParams params;
};
FamilySpec read_family_spec(const io::JsonFields& f);

// Geometry hash of a maze: SHA-256 of its canonical arena and walls.
std::string geometry_hash(const Maze& m);

// Runs `each(i)` for i in [0, n) (the caller's parallel loop, or a plain one).
using ForEach = std::function<void(std::size_t n, const std::function<void(std::size_t)>& each)>;

// Checks that no maze occurs in two splits of the set; throws InputError naming both. The hashes come from the cache
// where they are there (and are stored there after).
// Mazes are generated for a robot of `radius` (the reachability check may pick another sub-seed for another radius).
void check_overlap(const MazeSet& set, const ForEach& for_each, double radius = kDefaultClearance);
// The entries of split `split` with their geometry hashes, in order, computed as check_overlap computes them (so
// from the cache when they are there) without keeping the mazes.
std::vector<std::pair<SetEntry, std::string>> split_hashes(const MazeSet& set, const std::string& split,
                                                          const ForEach& for_each, double radius = kDefaultClearance);

// The folder for cached hashes: $EVONAV_CACHE_DIR, else $XDG_CACHE_HOME/evonav, else $HOME/.cache/evonav.
std::string cache_dir();

// "FILE:SPLIT" -> {FILE, SPLIT}; throws InputError when there is no split.
std::pair<std::string, std::string> parse_set_spec(const std::string& spec, const std::string& option);

}  // namespace evonav::mazes
