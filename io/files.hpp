// Files: reading whole files, and atomic writes (temporary file in the same folder, flushed, then renamed), so that
// no partial output is ever left behind.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace evonav::io {

// The whole file as bytes; throws InputError naming the file if it is missing, a folder or unreadable.
std::string read_text_file(const std::string& path);
// Reads and parses a JSON file; throws InputError naming the file for a missing file or malformed JSON.
nlohmann::json read_json_file(const std::string& path);
// Parses JSON text; `what` names it in messages. Malformed text or nesting deeper than kMaxJsonDepth levels throws
// InputError.
inline constexpr int kMaxJsonDepth = 512;
nlohmann::json parse_json(const std::string& text, const std::string& what);

// Whether a write waits for the data to reach the disk (fsync) before the rename. Final files do; frequent
// checkpoints may not (the rename stays atomic either way: a crash of the process never leaves a torn file).
enum class Durability { fsync, no_fsync };

// Writes `content` to `path` atomically. Throws InputError naming the path and the OS reason if it cannot.
void write_file_atomic(const std::string& path, const std::string& content, Durability d = Durability::fsync);

// Creates the folder `path` and its parents if missing; true if it created `path`. Throws InputError naming the
// path and the reason: a symbolic link to a missing target, a file in the way, or the OS reason (read-only file
// system, no space, permission).
bool make_folder(const std::string& path);

// Appends `text` to the file at `path` (created if missing); throws InputError naming the path and the OS reason.
// Used for the per-generation CSV rows of a run, whose checkpoint records the length that goes with it.
void append_file(const std::string& path, const std::string& text);

}  // namespace evonav::io
