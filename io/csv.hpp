// The CSV files evonav writes and reads: a header line, then rows of comma-separated cells, each line ended by a
// newline. A cell that holds a comma, a double quote, or a line break (a genome file or case label can) is quoted as
// RFC 4180 says: in double quotes, with its quotes doubled; every other cell is written as it is. Every reading
// error names FILE:LINE:COLUMN and what was expected, so a damaged table is reported, never read into a wrong one.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace evonav::io {

// `text` as one CSV cell: unchanged unless it holds ',', '"', '\n' or '\r', then quoted.
std::string csv_cell(std::string_view text);

class CsvTable {
 public:
  // Parses `text`; `file` names it in messages. Throws InputError for a row whose cell count differs from the
  // header's, a last line without its newline (a cut-off file), a quoted cell without its closing quote, or a quote
  // inside an unquoted cell or after a closing one.
  CsvTable(const std::string& text, std::string file);

  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return cells_.size(); }
  // The index of the column `name`; throws InputError naming the file and the header if it is absent.
  std::size_t column(const std::string& name) const;
  bool has_column(const std::string& name) const;
  const std::string& cell(std::size_t row, std::size_t col) const { return cells_[row][col]; }
  // The cell as a number: an empty cell is NaN (not applicable); nan and inf are read as evonav writes them;
  // anything else that is not wholly a number throws "FILE:LINE:COLUMN: COLUMN_NAME: 'x' is not a number".
  double number(std::size_t row, std::size_t col) const;
  // "FILE:LINE:COLUMN" of a cell's start (LINE counts the header as 1, COLUMN counts characters from 1).
  std::string where(std::size_t row, std::size_t col) const;

 private:
  std::string file_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<std::vector<std::size_t>> columns_;  // character column (from 1) of each cell
  std::vector<std::size_t> lines_;                 // the line (from 1) each row starts on
};

// Reads and parses the file at `path` (InputError naming it if it cannot be read).
CsvTable read_csv(const std::string& path);

}  // namespace evonav::io
