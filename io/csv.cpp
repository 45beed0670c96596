#include "io/csv.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <charconv>
#include <limits>
#include <utility>

namespace evonav::io {

std::string csv_cell(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char ch : text) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

CsvTable::CsvTable(const std::string& text, std::string file) : file_(std::move(file)) {
  if (text.empty()) throw InputError(fmt::format("{}:1:1: empty file, expected a header line", file_));
  if (text.back() != '\n') {
    std::size_t lines = 1;
    for (const char ch : text) lines += ch == '\n';
    throw InputError(
        fmt::format("{}:{}: the last line is cut short (no newline at its end); the file is damaged", file_, lines));
  }
  std::size_t pos = 0, line_no = 1, line_start = 0;
  const auto here = [&] { return fmt::format("{}:{}:{}", file_, line_no, pos - line_start + 1); };
  bool header = true;
  while (pos < text.size()) {
    std::vector<std::string> cells;
    std::vector<std::size_t> at;
    const std::size_t first_line = line_no;
    for (;;) {  // one cell, then the comma or the newline after it
      at.push_back(pos - line_start + 1);
      std::string cell;
      if (text[pos] == '"') {
        const std::string opened = here();
        for (++pos;; ++pos) {
          if (pos >= text.size())
            throw InputError(fmt::format("{}: a quoted cell without its closing quote; the file is damaged", opened));
          const char ch = text[pos];
          if (ch == '"') {
            if (pos + 1 < text.size() && text[pos + 1] == '"') {
              cell += '"';
              ++pos;
              continue;
            }
            ++pos;
            break;
          }
          if (ch == '\n') {
            ++line_no;
            line_start = pos + 1;
          }
          cell += ch;
        }
        if (text[pos] != ',' && text[pos] != '\n') {
          throw InputError(fmt::format("{}: text after a closing quote; the file is damaged", here()));
        }
      } else {
        const auto end = text.find_first_of(",\n", pos);
        cell = text.substr(pos, end - pos);
        if (const auto quote = cell.find('"'); quote != std::string::npos) {
          pos += quote;
          throw InputError(fmt::format("{}: a quote inside an unquoted cell; the file is damaged", here()));
        }
        pos = end;
      }
      cells.push_back(std::move(cell));
      if (text[pos++] == '\n') break;
    }
    if (header) {
      header_ = std::move(cells);
      header = false;
    } else if (cells.size() != header_.size()) {
      throw InputError(fmt::format("{}:{}:{}: {} cells, the header has {}; the file is damaged", file_, line_no,
                                   pos - line_start, cells.size(), header_.size()));
    } else {
      cells_.push_back(std::move(cells));
      columns_.push_back(std::move(at));
      lines_.push_back(first_line);
    }
    ++line_no;
    line_start = pos;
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
  return fmt::format("{}:{}:{}", file_, lines_[row], columns_[row][col]);
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string& s = cells_[row][col];
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) {
    throw InputError(
        fmt::format("{}: {}: '{}' is not a number; the file is damaged", where(row, col), header_[col], s));
  }
  return v;
}

CsvTable read_csv(const std::string& path) { return CsvTable(read_text_file(path, kAnySize), path); }

}  // namespace evonav::io
