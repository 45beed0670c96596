// The files a finished run leaves in its folder besides its logs: population.json, front.json, best_f1.json,
// best_f2.json (each genome file with the run's environment) and validation.csv. With `champion: validation` the
// front and the best files name the validated champions, each with the validation objectives that chose it.
#pragma once

#include "evolution/procedure.hpp"

#include <string>
#include <vector>

namespace evonav::evolution {

// A finished run's files besides the logs: population.json, front.json, the best genome files, validation.csv, and
// those of its search algorithm, whose names it returns (for the manifest).
std::vector<std::string> write_final(const std::string& dir, const Evolution& evo);
// Mode soop's champion file, best_OBJECTIVE.json (best_progress.json), beside best_f1.json and best_f2.json.
std::string single_best_file(const EvolutionConfig& c);

}  // namespace evonav::evolution
