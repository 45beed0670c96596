#include "io/csv.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <charconv>
#include <limits>
#include <utility>

namespace evonav::io {

namespace {

// The cells of one line and the character column where each starts.
std::pair<std::vector<std::string>, std::vector<std::size_t>> split_line(const std::string& line) {
  std::vector<std::string> cells;
  std::vector<std::size_t> at;
  std::size_t begin = 0;
  while (true) {
    const auto comma = line.find(',', begin);
    cells.push_back(line.substr(begin, comma - begin));
    at.push_back(begin + 1);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return {cells, at};
}

}  // namespace

CsvTable::CsvTable(const std::string& text, std::string file) : file_(std::move(file)) {
  if (text.empty()) throw InputError(fmt::format("{}:1:1: empty file, expected a header line", file_));
  if (text.back() != '\n') {
    std::size_t lines = 1;
    for (const char ch : text) lines += ch == '\n';
    throw InputError(fmt::format("{}:{}: the last line is cut short (no newline at its end); the file is damaged",
                                 file_, lines));
  }
  std::size_t begin = 0, line_no = 0;
  while (begin < text.size()) {
    const auto end = text.find('\n', begin);
    std::string line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_no;
    auto [cells, at] = split_line(line);
    if (line_no == 1) {
      header_ = std::move(cells);
      continue;
    }
    if (cells.size() != header_.size()) {
      throw InputError(fmt::format("{}:{}:{}: {} cells, the header has {}; the file is damaged", file_, line_no,
                                   line.size() + 1, cells.size(), header_.size()));
    }
    cells_.push_back(std::move(cells));
    columns_.push_back(std::move(at));
  }
}

bool CsvTable::has_column(const std::string& name) const {
  for (const auto& h : header_) {
    if (h == name) return true;
  }
  return false;
}

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return i;
  }
  std::string names;
  for (const auto& h : header_) names += (names.empty() ? "" : ",") + h;
  throw InputError(fmt::format("{}:1: no column '{}' (header: {})", file_, name, names));
}

std::string CsvTable::where(std::size_t row, std::size_t col) const {
  return fmt::format("{}:{}:{}", file_, row + 2, columns_[row][col]);
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string& s = cells_[row][col];
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) {
    throw InputError(fmt::format("{}: {}: '{}' is not a number; the file is damaged", where(row, col), header_[col], s));
  }
  return v;
}

CsvTable read_csv(const std::string& path) { return CsvTable(read_text_file(path, kAnySize), path); }

}  // namespace evonav::io
