#include "evolution/checkpoint.hpp"
#include "tools/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz_json(data, size,
                   [](const nlohmann::json& j) { (void)evonav::evolution::state_from_json(j, "checkpoint.json"); });
}
