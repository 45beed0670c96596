#include "evolution/config_file.hpp"
#include "tools/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz_json(data, size, [](const nlohmann::json& j) {
    // Without a "maze" object the config would load maze_file from disk: give it the bundled one by default.
    nlohmann::json k = j;
    if (k.is_object() && !k.contains("maze") && !k.contains("maze_file"))
      k["maze_file"] = EVONAV_SOURCE_DIR "/mazes/training.json";
    (void)evonav::evolution::config_from_json(k, "fuzz.json");
  });
}
