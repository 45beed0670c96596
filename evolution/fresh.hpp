// Training mazes without end (maze_schedule: fresh): each generation a new sample of K mazes (mazes_per_evaluation),
// generated on the fly from a generator family and a seed range, or from several:
//
//   "fresh_mazes": {"family": "grid", "params": {"cell": 12}, "seeds": [0, 999999], "exclude": ["sets/s.json:test"]}
//
// Sample epoch e (one per generation) draws its K seeds from stream ("fresh", e) of the run seed: an index below the
// ranges' total, taken in their order, redrawn when the epoch has it already. A drawn maze whose walls (its geometry
// hash) are those of a maze in an `exclude` split or in the run's validation_mazes is never trained on: the next
// draw takes its place. The mazes come from the bounded cache of made mazes (mazes/maze_cache.hpp), else are made; the
// run keeps only the epoch's, so its memory does not grow.
#pragma once

#include "mazes/generate.hpp"
#include "mazes/maze.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace evonav::io {
class JsonFields;
}

namespace evonav::evolution {

struct FreshSource {
  std::string family;
  mazes::MazeParams params;          // resolved
  std::uint64_t lo = 0, hi = 0;      // seeds, both included
  std::vector<std::string> exclude;  // "SETFILE:SPLIT"
};

// Field `key` of `f`: one source object or a non-empty array of them. Throws io::InputError naming the field.
std::vector<FreshSource> fresh_sources_from(const io::JsonFields& f, const std::string& key);
nlohmann::json to_json(const std::vector<FreshSource>& sources);

// The geometry hashes no fresh maze may have: every maze of the sources' `exclude` splits and of `validation`.
// Refuses (io::InputError naming both) a source whose family, params and seed range give a maze of those splits, or
// a validation maze, outright.
std::set<std::string> fresh_exclusions(const std::vector<FreshSource>& sources,
                                       const std::vector<mazes::Maze>& validation, double radius,
                                       const std::string& where);

// The K mazes of sample epoch `epoch`, for a robot of `radius`, measured as `measured` asks (a training episode needs
// no measures; a curriculum's difficulty does).
// With `keep`, a drawn maze it refuses is passed over as an excluded one is.
std::vector<mazes::Maze> fresh_sample(const std::vector<FreshSource>& sources, int k, std::uint64_t seed, int epoch,
                                      const std::set<std::string>& excluded, double radius,
                                      const std::function<bool(const mazes::Maze&)>& keep = {},
                                      mazes::Measured measured = mazes::Measured::all);

}  // namespace evonav::evolution
