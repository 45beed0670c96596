// Files: reading whole files, and atomic writes (temporary file in the same folder, flushed, then renamed), so that
// no partial output is ever left behind.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <string>

namespace evonav::io {

// The largest input file evonav reads whole by default (mazes, plans, genomes, configs, checkpoints, manifests):
// 64 MiB, about a thousand times the largest such file evonav writes.
inline constexpr std::uintmax_t kMaxInputBytes = 64ull << 20;
// No size limit: CSV files that evonav wrote itself (a study's trials.csv reaches about 100 MB).
inline constexpr std::uintmax_t kAnySize = ~std::uintmax_t{0};

// The whole file as bytes; throws InputError naming the file if the path is empty, the file is missing, a folder,
// not a regular file (a device, pipe or socket), larger than `max_bytes`, or unreadable.
std::string read_text_file(const std::string& path, std::uintmax_t max_bytes = kMaxInputBytes);
// Reads and parses a JSON file (at most kMaxInputBytes); throws InputError naming the file for a missing file or
// malformed JSON.
nlohmann::json read_json_file(const std::string& path);
// Parses JSON text; `what` names it in messages. Malformed text or nesting deeper than kMaxJsonDepth levels throws
// InputError.
inline constexpr int kMaxJsonDepth = 512;
nlohmann::json parse_json(const std::string& text, const std::string& what);

// Whether a write waits for the data to reach the disk (fsync) before the rename. Final files do; frequent
// checkpoints may not (the rename stays atomic either way: a crash of the process never leaves a torn file).
enum class Durability { fsync, no_fsync };

// Writes `content` to `path` atomically: a new temporary file beside it (created exclusively, never through a
// symbolic link), then renamed over `path` (which replaces a link at `path` instead of following it). Throws
// InputError naming the path and the OS reason if it cannot.
void write_file_atomic(const std::string& path, const std::string& content, Durability d = Durability::fsync);

// Removes the temporary files that atomic writes of a process no longer running left in `dir` and its subfolders
// (`.NAME.tmpPID-N`, after a kill during a write); those of running processes stay. Returns how many it removed.
int remove_stale_temporaries(const std::string& dir);

// Creates the folder `path` and its parents if missing; true if it created `path`. Throws InputError naming the
// path and the reason: a symbolic link to a missing target, a file in the way, or the OS reason (read-only file
// system, no space, permission).
bool make_folder(const std::string& path);

// A folder evonav makes inside its output folder (tables/, figures/, a run's case folder ...): created if missing,
// refused with InputError when it is a symbolic link, which would make evonav write outside its output folder.
void make_own_folder(const std::string& path);
// The first part of `path` below `root` (both as given; `path` starts with `root`) that is a symbolic link, or ""
// when none is. `root` itself may be a link: it is the user's.
std::string first_link_below(const std::string& root, const std::string& path);

// Appends `text` to the file at `path` (created if missing; never through a symbolic link); throws InputError
// naming the path and the OS reason.
// Used for the per-generation CSV rows of a run, whose checkpoint records the length that goes with it.
void append_file(const std::string& path, const std::string& text);

}  // namespace evonav::io
