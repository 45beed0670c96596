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
    j = nlohmann::json::parse(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const nlohmann::json::exception&) {
    return 0;  // not JSON: read_json_file reports these as InputError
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
