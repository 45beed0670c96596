// RUN/checkpoint.json: the state of a run after its last finished generation (EvolutionState), read back through
// JsonFields so that a damaged file names its field.
//   {"generation": G, "next_id": .., "evaluations": .., "population": [{"id", "start", "f1", "f2", "touches",
//     "genes", "clustering": [used, used_5pct, dead, top_share, quantisation_error], "learning_steps"}, ...],
//    "complete": bool, "files": {"generations.csv": bytes, "summary.csv": bytes}}
#pragma once

#include "evolution/procedure.hpp"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace evonav::evolution {

nlohmann::json to_json(const EvolutionState& s);
// `file` names the source in messages.
EvolutionState state_from_json(const nlohmann::json& j, const std::string& file);

}  // namespace evonav::evolution
