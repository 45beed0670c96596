// Config files (JSON): every field of EvolutionConfig, the maze embedded under "maze", the robot spec under "robot".
#pragma once

#include "evolution/config.hpp"
#include "evolution/genome.hpp"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace evonav::io {
class JsonFields;
}

namespace evonav::evolution {

// The whole config as JSON (the maze embedded under "maze").
nlohmann::json to_json(const EvolutionConfig& c);
// The same with every field, also those to_json leaves out at their defaults (training beyond one maze, the
// objectives, f1_speed), an empty list standing for none; it reads back to the same config.
nlohmann::json to_json_with_every_field(const EvolutionConfig& c);
// Applies the fields present in `j` on top of `base`; validates everything. `file` names the source in messages.
// A "maze" object is used as is; otherwise "maze_file" is loaded.
EvolutionConfig config_from_json(const nlohmann::json& j, const std::string& file, EvolutionConfig base);
EvolutionConfig config_from_json(const nlohmann::json& j, const std::string& file);  // on top of the defaults
// A config file (a run's config.json, say) on top of the defaults, its relative maze and set paths found as written
// when they exist from here, else beside the file or in a folder above it (resolve_path); the config keeps them as
// written, so its hash is the one the run recorded. A maze or set that is found nowhere is an error naming the file
// and the field ("run/config.json: training_mazes.set: myset.json: cannot open file for reading").
EvolutionConfig config_from_file(const std::string& path);
// 16 hex digits of FNV-1a over the config's JSON text: equal configs (seed included) have equal hashes. Studies cache
// runs by it, and genome files name their run's config by it.
std::string config_hash(const EvolutionConfig& c);
// The environment a run's genomes are evolved in (robot, episode readings, maze file, config hash).
Environment environment_of(const EvolutionConfig& c);
}  // namespace evonav::evolution
