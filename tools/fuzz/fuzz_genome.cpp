#include "evolution/genome_file.hpp"
#include "tools/fuzz/fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz_json(data, size, [](const nlohmann::json& j) {
    const auto g = evonav::evolution::genome_from_json(j, "fuzz.json");
    // A valid genome builds a controller that answers.
    auto c = g.kind_ref().build(g.genes, g.params);
    evonav::controllers::Inputs x{};
    (void)c->act(x);
  });
}
