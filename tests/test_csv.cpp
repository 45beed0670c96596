// The one CSV reader: cells by header, numbers read strictly, and every damage named FILE:LINE:COLUMN.
#include "io/csv.hpp"
#include "io/json_fields.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using evonav::io::CsvTable;
using evonav::testing::input_error;

TEST(Csv, CellsAndNumbersByColumn) {
  const CsvTable t("generation,best_f1,note\n1,0.25,a\n2,,b\n3,nan,c\n4,-inf,d\n", "S.csv");
  ASSERT_EQ(t.rows(), 4u);
  EXPECT_EQ(t.column("best_f1"), 1u);
  EXPECT_TRUE(t.has_column("note"));
  EXPECT_FALSE(t.has_column("best_f2"));
  EXPECT_EQ(t.number(0, 1), 0.25);
  EXPECT_TRUE(std::isnan(t.number(1, 1)));  // empty: not applicable
  EXPECT_TRUE(std::isnan(t.number(2, 1)));
  EXPECT_EQ(t.number(3, 1), -HUGE_VAL);
  EXPECT_EQ(t.cell(1, 2), "b");
  EXPECT_EQ(t.where(2, 2), "S.csv:4:7");
}

TEST(Csv, DamageIsNamedByFileLineAndColumn) {
  EXPECT_EQ(input_error([] { CsvTable("a,b\n1,2x\n", "S.csv").number(0, 1); }),
            "S.csv:2:3: b: '2x' is not a number; the file is damaged");
  EXPECT_EQ(input_error([] { CsvTable("a,b\n1,2\n3\n", "S.csv"); }),
            "S.csv:3:2: 1 cells, the header has 2; the file is damaged");
  EXPECT_EQ(input_error([] { CsvTable("a,b\n1,2\n3,", "S.csv"); }),
            "S.csv:3: the last line is cut short (no newline at its end); the file is damaged");
  EXPECT_EQ(input_error([] { CsvTable("", "S.csv"); }), "S.csv:1:1: empty file, expected a header line");
  EXPECT_EQ(input_error([] { CsvTable("a,b\n", "S.csv").column("c"); }), "S.csv:1: no column 'c' (header: a,b)");
  EXPECT_EQ(input_error([] { evonav::io::read_csv("/nonexistent/S.csv"); }),
            "/nonexistent/S.csv: cannot open file for reading (No such file or directory)");
}

TEST(Csv, CellsThatHoldCommasQuotesOrLineBreaksAreQuotedAndReadBack) {
  using evonav::io::csv_cell;
  EXPECT_EQ(csv_cell("cpnc-moop"), "cpnc-moop");  // what needs no quotes is written as it is (same bytes as before)
  EXPECT_EQ(csv_cell(""), "");
  EXPECT_EQ(csv_cell("with,comma.json"), "\"with,comma.json\"");
  EXPECT_EQ(csv_cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_cell("two\nlines"), "\"two\nlines\"");
  const std::vector<std::string> names = {"with,comma.json", "a \"quoted\" label", "line\nbreak,and comma", "plain",
                                          ""};
  std::string text = "name,n\n";
  for (std::size_t i = 0; i < names.size(); ++i) text += csv_cell(names[i]) + "," + std::to_string(i) + "\n";
  const CsvTable t(text, "q.csv");
  ASSERT_EQ(t.rows(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(t.cell(i, 0), names[i]);
    EXPECT_EQ(t.number(i, 1), static_cast<double>(i));
  }
  // Rows after a cell with a line break are named by the line they start on.
  EXPECT_EQ(t.where(2, 0), "q.csv:4:1");
  EXPECT_EQ(t.where(3, 1), "q.csv:6:7");
}

TEST(Csv, BrokenQuotingIsNamed) {
  EXPECT_EQ(input_error([] { CsvTable("a,b\n\"open,1\n", "q.csv"); }),
            "q.csv:2:1: a quoted cell without its closing quote; the file is damaged");
  EXPECT_EQ(input_error([] { CsvTable("a,b\n\"x\"y,1\n", "q.csv"); }),
            "q.csv:2:4: text after a closing quote; the file is damaged");
  EXPECT_EQ(input_error([] { CsvTable("a,b\nx\"y,1\n", "q.csv"); }),
            "q.csv:2:2: a quote inside an unquoted cell; the file is damaged");
  EXPECT_EQ(input_error([] { CsvTable("a,b\n\"x,y\"\n", "q.csv"); }),
            "q.csv:2:6: 1 cells, the header has 2; the file is damaged");
}
