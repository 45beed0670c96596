// The CSV reader: any bytes are a table or an InputError naming FILE:LINE:COLUMN; every cell reads as a number or
// an InputError; and a table written back with csv_cell reads as the same cells.
#include "io/csv.hpp"
#include "io/json_fields.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const evonav::io::CsvTable t(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    std::string again;
    const auto line = [&](const std::vector<std::string>& cells) {
      for (std::size_t c = 0; c < cells.size(); ++c) again += (c ? "," : "") + evonav::io::csv_cell(cells[c]);
      again += "\n";
    };
    line(t.header());
    for (std::size_t r = 0; r < t.rows(); ++r) {
      std::vector<std::string> cells;
      for (std::size_t c = 0; c < t.header().size(); ++c) {
        cells.push_back(t.cell(r, c));
        try {
          (void)t.number(r, c);
        } catch (const evonav::io::InputError&) {
        }
      }
      line(cells);
    }
    const evonav::io::CsvTable back(again, "again.csv");
    if (back.header() != t.header() || back.rows() != t.rows()) std::abort();
    for (std::size_t r = 0; r < t.rows(); ++r) {
      for (std::size_t c = 0; c < t.header().size(); ++c) {
        if (back.cell(r, c) != t.cell(r, c)) std::abort();
      }
    }
  } catch (const evonav::io::InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "csv reader threw a non-InputError exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
