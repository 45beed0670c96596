// The makers of the seeded maze families (generate.hpp documents the families and the rules every maze keeps). A
// maker draws one maze of its family from `rng` into `m`, whose name and arena size are set; it returns false when
// the draw cannot be placed (the next sub-seed is then tried). Every coordinate is whole millimetres.
#pragma once

#include "io/random.hpp"
#include "mazes/generate.hpp"

namespace evonav::mazes::families {

// Rounds to whole millimetres.
double mm(double cm);

bool make_grid(const MazeParams& p, io::Rng& rng, Maze& m);
bool make_rooms(const MazeParams& p, io::Rng& rng, Maze& m);
bool make_pillars(const MazeParams& p, io::Rng& rng, Maze& m);
bool make_corridors(const MazeParams& p, io::Rng& rng, Maze& m);

}  // namespace evonav::mazes::families
