// An episode's readings (EpisodeReadings: step budget, H, contact rule, F1 speed term, objectives) as flat fields of
// a JSON object, as run configs and genome environments hold them.
#pragma once

#include "engine/episode.hpp"

#include <nlohmann/json_fwd.hpp>

namespace evonav::io {
class JsonFields;
}

namespace evonav::engine {

// The readings' fields into `j`; f1_speed only when not the default unless `f1_speed_always`, and objectives only
// when named (the paper's pair is left out, and out of a config's hash).
void put_readings(nlohmann::json& j, const EpisodeReadings& r, bool f1_speed_always);
// The readings `f` holds, on top of `r` (io::InputError naming the field).
EpisodeReadings readings_from(const io::JsonFields& f, EpisodeReadings r);

}  // namespace evonav::engine
