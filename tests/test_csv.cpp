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
  EXPECT_EQ(input_error([] { CsvTable("a,b\n1,2\n3\n", "S.csv"); }), "S.csv:3:2: 1 cells, the header has 2; the file is damaged");
  EXPECT_EQ(input_error([] { CsvTable("a,b\n1,2\n3,", "S.csv"); }),
            "S.csv:3: the last line is cut short (no newline at its end); the file is damaged");
  EXPECT_EQ(input_error([] { CsvTable("", "S.csv"); }), "S.csv:1:1: empty file, expected a header line");
  EXPECT_EQ(input_error([] { CsvTable("a,b\n", "S.csv").column("c"); }), "S.csv:1: no column 'c' (header: a,b)");
  EXPECT_EQ(input_error([] { evonav::io::read_csv("/nonexistent/S.csv"); }), "/nonexistent/S.csv: cannot open file for reading (No such file or directory)");
}
