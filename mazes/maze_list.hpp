// Lists of mazes as run configs name them: maze files, or the mazes of a set split ("SETFILE:SPLIT", maze_set.hpp),
// each recorded with the SHA-256 of its canonical text; references to one maze ("SETFILE:SPLIT#LABEL") and how a file
// named in a run folder is found from elsewhere.
#pragma once

#include "mazes/maze.hpp"
#include "mazes/maze_set.hpp"

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <utility>
#include <vector>

namespace evonav::io {
class JsonFields;
}

namespace evonav::mazes {

// A list of mazes: files, or the mazes of a set split ("SETFILE:SPLIT"). Each is recorded with the SHA-256 of its
// canonical text (maze_text), which a run's config.json keeps and a resume checks.
struct MazeList {
  std::string set;                   // "SETFILE:SPLIT" when the list is a set split
  std::vector<std::string> sources;  // per maze: its file, or its label in the set ("grid-3")
  std::vector<std::string> sha256;
  std::vector<Maze> mazes;

  bool empty() const { return mazes.empty(); }
  std::size_t size() const { return mazes.size(); }
};

// The mazes of split SPLIT of a maze set, from "SETFILE:SPLIT" (mazes/maze_set.hpp): the overlap check of the whole
// set first, then the split's mazes generated or loaded for a robot of `radius`, in parallel. `labels` name them
// ("grid-2000", or the file's path); `where` names the option or field in messages.
struct SetMazes {
  std::vector<std::string> labels;
  std::vector<Maze> mazes;
};
SetMazes load_set_split(const std::string& spec, double radius, const std::string& where);
// The entries of a set split with their geometry hashes, after the same overlap check, without making the mazes where
// the hash cache (mazes/maze_set.hpp) has them: what a leakage check needs.
std::vector<std::pair<SetEntry, std::string>> load_split_hashes(const std::string& spec, double radius,
                                                                const std::string& where);
// The maze a genome's environment names: a file, or "SETFILE:SPLIT#LABEL" for a maze of a set split (what a run on a
// set's mazes records as its first training maze). Throws io::InputError naming the reference.
// `ref` (a maze file or SETFILE:SPLIT#LABEL) as found from here: as written when that exists (or is absolute), else
// beside `near_file` or in the nearest folder above it that holds it (a genome file's recorded training maze is
// relative to where its run was started). Unchanged when found nowhere, so that the reader's error names it.
std::string resolve_maze_ref(const std::string& ref, const std::string& near_file);
// The same for a plain file and for "SETFILE:SPLIT" (its file part); an empty `near_file` leaves `file` as it is.
std::string resolve_path(const std::string& file, const std::string& near_file);
std::string resolve_set_spec(const std::string& spec, const std::string& near_file);
Maze load_maze_ref(const std::string& ref, double radius);
// The reference of maze i of a list: its file, or "SETFILE:SPLIT#LABEL".
std::string maze_ref(const MazeList& list, std::size_t i);
// A parallel loop (oneTBB) for check_overlap and the like.
ForEach parallel_each();

// Reads field `key` of `f`: a string "SETFILE:SPLIT", an array of maze files, or the array of {"path"|"label",
// "sha256"} objects that to_json writes (with "set" beside it for a split). Mazes are loaded for `radius`; a recorded
// SHA-256 that the maze no longer has is an error naming the maze. Throws io::InputError naming the field. With
// `near_file` (a run's config.json), relative paths that do not exist from here are found beside it or in a folder
// above it (resolve_path); the list keeps them as written.
MazeList maze_list_from(const io::JsonFields& f, const std::string& key, double radius,
                        const std::string& near_file = "");
// Files given on the command line, in order.
MazeList maze_list_of_files(const std::vector<std::string>& files, double radius);
// {"set": ..., "mazes": [{"label"|"path", "sha256"}, ...]} (set only for a split).
nlohmann::json to_json(const MazeList& list);
// Refuses (io::InputError naming both) a maze of `validation` whose geometry (geometry_hash) is in `training`.
void check_disjoint(const std::vector<Maze>& training, const MazeList& validation, const std::string& where);

}  // namespace evonav::mazes
