// The checks a run folder passes before a resume trusts it: an unfinished run's checkpoint against its own digest and
// its record of config.json, and a finished run's files against its manifest (or, for folders of versions before
// manifests, the sizes its final checkpoint records). Every failure is an io::InputError naming the file.
#pragma once

#include "evolution/config.hpp"
#include "io/json_fields.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace evonav::evolution::run_checks {

// The files of a finished run, all listed in its manifest.json (size and SHA-256 of each).
inline const std::vector<std::string> kFinishedFiles = {"config.json", "generations.csv", "summary.csv",
                                                        "population.json", "front.json", "best_f1.json",
                                                        "best_f2.json"};

// Throws InputError "PATH: WHAT; remove the run folder to recompute it".
[[noreturn]] void damaged(const std::string& path, const std::string& what);

// A CSV file's record in a checkpoint or manifest.
struct FileRecord {
  std::uintmax_t size = 0;
  std::string sha256;  // empty in checkpoints of versions before manifests, which record sizes only
};
FileRecord record_of(const io::JsonFields& files, const std::string& name);

nlohmann::json read_checkpoint(const std::string& dir);
// Checks an unfinished run's checkpoint (its `text`, parsed as `cp`): its digest, and its record of config.json
// (whose text is `config_text`).
void check_unfinished_checkpoint(const std::string& dir, const std::string& text, const nlohmann::json& cp,
                                 const std::string& config_text);
// A finished run: every file its complete flag implies, checked against the manifest.
void verify_finished(const std::string& dir, const EvolutionConfig& config, const nlohmann::json& checkpoint);

}  // namespace evonav::evolution::run_checks
