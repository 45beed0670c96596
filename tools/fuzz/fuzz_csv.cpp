// The CSV reader: any bytes are a table or an InputError naming FILE:LINE:COLUMN; every cell reads as a number or
// an InputError.
#include "io/csv.hpp"
#include "io/json_fields.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const evonav::io::CsvTable t(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    for (std::size_t r = 0; r < t.rows(); ++r) {
      for (std::size_t c = 0; c < t.header().size(); ++c) {
        try {
          (void)t.number(r, c);
        } catch (const evonav::io::InputError&) {
        }
      }
    }
  } catch (const evonav::io::InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "csv reader threw a non-InputError exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
