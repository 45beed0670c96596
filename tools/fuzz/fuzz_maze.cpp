#include "mazes/maze.hpp"
#include "tools/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz_json(data, size, [](const nlohmann::json& j) {
    const auto m = evonav::mazes::parse_maze(j, "fuzz.json");
    (void)evonav::mazes::parse_maze(evonav::mazes::to_json(m), "again.json");  // a valid maze round-trips
  });
}
