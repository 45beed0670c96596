// A controller kind's parameters (controllers::ControllerParams) as the JSON object "params" of genome and config
// files: every named parameter, and the kinds' own numbers and switches under "extra". Absent params keep their
// defaults.
#pragma once

#include "controllers/kind.hpp"

#include <nlohmann/json_fwd.hpp>

#include <string>

namespace evonav::evolution {

nlohmann::json params_to_json(const controllers::ControllerParams& p);
// `file` and `where` name the source in messages.
controllers::ControllerParams params_from_json(const nlohmann::json& j, const std::string& file,
                                               const std::string& where);

}  // namespace evonav::evolution
