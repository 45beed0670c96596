// Made mazes, kept by their recipe (the family, its version, every parameter, the seed and the robot's radius), so
// that the runs of a study, a resumed run and `evonav test` make each generated maze once:
//  - in memory, the mazes this process asked for last (at most memory_mazes of them, the least recently used go);
//  - on disk, one file per recipe in cache_dir()/mazes, at most disk_bytes in all (EVONAV_MAZE_CACHE_MB, default
//    512; 0 keeps nothing on disk). When a write takes the folder past it, the least recently used files go until
//    it holds at most 80% of it.
// A file is a header line (its format, the recipe, the sub-seed that gave the maze, the size and SHA-256 of the rest)
// and the maze file as `maze generate` writes it. It is trusted only when the recipe is the one asked for, the
// digest matches and the maze reads back through the loader with that provenance; a damaged or foreign file is made
// again and written anew, never used. A maze kept without its measures (Measured::walls) serves a caller that needs
// its walls only; one that asks for the measures makes it again, and the file then keeps them. A caller that asks for
// the walls gets no measures, whatever the cache held.
//
// A kept maze is the made one to the byte (the file reads back to the same doubles), so a run's bytes do not depend on
// whether its mazes came from the cache. Processes may share the folder: a file is written whole under a temporary
// name and renamed, and each process keeps the bound by what it sees of the folder.
#pragma once

#include "mazes/generate.hpp"

#include <cstdint>
#include <string>

namespace evonav::mazes {

struct MazeCacheLimits {
  std::size_t memory_mazes = 2048;
  std::uint64_t disk_bytes = 512ull << 20;
};

struct MazeCacheCounts {
  long memory_hits = 0, disk_hits = 0, made = 0, damaged = 0, evicted = 0;
};

// generate_maze through the process's cache.
Generated cached_maze(const std::string& family, std::uint64_t seed, const MazeParams& params = {},
                      double radius = kDefaultClearance, Measured measured = Measured::all);

// The process's cache: its folder ("" when off), limits and counts. set_maze_cache empties the memory level and
// takes the folder and limits given (tests; the folder is read from the environment otherwise).
std::string maze_cache_dir();
MazeCacheLimits maze_cache_limits();
MazeCacheCounts maze_cache_counts();
void set_maze_cache(const std::string& dir, const MazeCacheLimits& limits);

// The recipe of a generated maze as the cache keys it, and the file that holds it.
std::string maze_recipe(const std::string& family, std::uint64_t seed, const MazeParams& params, double radius);
std::string maze_cache_file(const std::string& dir, const std::string& recipe);

}  // namespace evonav::mazes
