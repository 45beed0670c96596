// Shared by the libFuzzer targets: a loader must accept the input or reject it with io::InputError;
// any other exception or a crash is a bug.
#pragma once

#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

template <typename F>
int fuzz_json(const std::uint8_t* data, std::size_t size, F&& load) {
  nlohmann::json j;
  try {
    // The loaders' own parser (read_json_file), with its nesting limit.
    j = evonav::io::parse_json(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const evonav::io::InputError&) {
    return 0;  // not JSON, or nested too deep: reported as InputError
  }
  try {
    load(j);
  } catch (const evonav::io::InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "loader threw a non-InputError exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
