#include "engine/readings_file.hpp"

#include "engine/objectives.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>

namespace evonav::engine {

void put_readings(nlohmann::json& j, const EpisodeReadings& r, bool f1_speed_always) {
  j["max_steps"] = r.max_steps;
  j["target_score"] = r.target_score;
  j["on_contact"] = to_string(r.on_contact);
  if (f1_speed_always || r.f1_speed != F1Speed::abs) j["f1_speed"] = to_string(r.f1_speed);
  if (!r.objectives.empty()) j["objectives"] = r.objectives;  // the paper's pair is left out (and out of the hash)
}

EpisodeReadings readings_from(const io::JsonFields& f, EpisodeReadings r) {
  r.max_steps = static_cast<int>(f.integer_or("max_steps", r.max_steps, 1, 1000000));
  r.target_score = f.number_or("target_score", r.target_score, 0.0, 1e9);
  r.on_contact = f.choice("on_contact", kOnContactNames, r.on_contact);
  r.f1_speed = f.choice("f1_speed", kF1SpeedNames, r.f1_speed);
  if (f.has("objectives")) {
    const auto& list = f.require("objectives");
    if (!list.is_array() || list.empty()) f.fail("objectives", "expected a non-empty array of objective names");
    r.objectives.clear();
    for (const auto& name : list) {
      if (!name.is_string()) f.fail("objectives", "expected a non-empty array of objective names");
      const auto n = name.get<std::string>();
      if (ObjectiveRegistry::instance().find(n) == nullptr) {
        f.fail("objectives",
               fmt::format("unknown objective '{}' (known: {})", n, ObjectiveRegistry::instance().known()));
      }
      if (std::find(r.objectives.begin(), r.objectives.end(), n) != r.objectives.end()) {
        f.fail("objectives", fmt::format("'{}' is named twice", n));
      }
      r.objectives.push_back(n);
    }
    if (r.objectives == paper_objectives()) r.objectives.clear();
  }
  return r;
}

}  // namespace evonav::engine
