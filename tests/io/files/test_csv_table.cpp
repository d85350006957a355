#include <gtest/gtest.h>

#include "tests/error_text.h"

#include <cmath>

#include "io/files/csv_table.h"
#include "io/files/imu_csv.h"

using namespace flexnav;
using flexnav::testing::errorOf;


TEST(CsvTable, CommentsThenHeaderColumnsByNameExtraColumnsIgnored) {
  const CsvTable t = CsvTable::parse("# a comment\n# another\nt, ax ,ay,label\n0,1.5,2,left\n1,-3e-2,nan,right\n", "f.csv");
  ASSERT_EQ(t.rows(), 2u);
  const auto c = t.columns({"ay", "ax"});
  EXPECT_DOUBLE_EQ(t.value(0, c[1]), 1.5);
  EXPECT_DOUBLE_EQ(t.value(1, c[1]), -0.03);
  EXPECT_TRUE(std::isnan(t.value(1, c[0])));
  EXPECT_NE(errorOf([&] { t.column("label"); }).find("f.csv:4: column 'label' is not a number: 'left'"),
            std::string::npos);
}

TEST(CsvTable, BadInputsGiveOneClearError) {
  EXPECT_NE(errorOf([] { CsvTable::parse("", "e.csv"); }).find("e.csv: empty file"), std::string::npos);
  EXPECT_NE(errorOf([] { CsvTable::parse("# only comments\n", "e.csv"); }).find("empty file"), std::string::npos);
  const CsvTable t = CsvTable::parse("ax,ay\n1,2\n", "m.csv");
  EXPECT_NE(errorOf([&] { t.columns({"ax", "az", "gx"}); }).find("m.csv: missing column(s) az,gx"), std::string::npos);
  EXPECT_NE(errorOf([] { CsvTable::parse("a,b,c\n1,2\n", "s.csv"); }).find("s.csv:2: expected 3 fields, found 2"),
            std::string::npos);
  EXPECT_NE(errorOf([] { CsvTable::parse("a,b\n1,\n", "x.csv").column("b"); }).find("x.csv:2: column 'b'"),
            std::string::npos);
  EXPECT_NE(errorOf([] { CsvTable::read("/nonexistent/file.csv"); }).find("cannot open"), std::string::npos);
}

TEST(CsvTable, NumbersAsStrtodReadThemAndNothingElse) {
  const CsvTable t = CsvTable::parse("a,b,c,d,e,f\n+1.5, -2e3 ,inf,1e400,0.5x,\n", "n.csv");
  EXPECT_DOUBLE_EQ(t.value(0, t.column("a")), 1.5);
  EXPECT_DOUBLE_EQ(t.value(0, t.column("b")), -2000.0);
  EXPECT_TRUE(std::isinf(t.value(0, t.column("c"))));
  EXPECT_NE(errorOf([&] { t.column("d"); }).find("n.csv:2: column 'd' is not a number: '1e400'"), std::string::npos);
  EXPECT_NE(errorOf([&] { t.column("e"); }).find("column 'e' is not a number: '0.5x'"), std::string::npos);
  EXPECT_NE(errorOf([&] { t.column("f"); }).find("column 'f' is not a number: ''"), std::string::npos);
}

TEST(CsvTable, AnEmptyColumnNameIsMissingNotAnIndex) {
  // `--columns ax,,az` and `--columns ,,` once read past the end of the column list.
  const CsvTable t = CsvTable::parse("ax,ay,az\n1,2,3\n", "m.csv");
  EXPECT_NE(errorOf([&] { t.columns(splitCommaList(",,")); }).find("m.csv: missing column(s) '','',''"), std::string::npos);
  EXPECT_NE(errorOf([&] { t.columns(splitCommaList("ax,,az")); }).find("missing column(s) ''"), std::string::npos);
  const CsvTable blank = CsvTable::parse("ax,,az\n1,2,3\n", "b.csv");
  EXPECT_NE(errorOf([&] { blank.column(""); }).find("missing column(s) ''"), std::string::npos);
}

TEST(CsvTable, RowsWithoutTheirLastNewlineAndWithCarriageReturns) {
  const CsvTable t = CsvTable::parse("a,b\r\n1,2\r\n\r\n3,4", "r.csv");
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_DOUBLE_EQ(t.value(1, t.column("b")), 4.0);
}

TEST(ImuChainCsv, SensorIdsAreWholeNumbersInRange) {
  const std::string header = "t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz\n";
  const auto chainOf = [&](const std::string& id) {
    return readImuChain(CsvTable::parse(header + "0," + id + ",0,0,9.8,0,0,0,20,0,-40\n", "c.csv"));
  };
  EXPECT_EQ(chainOf("7").begin()->first, 7);
  // 1e30 was once cast to int unchecked (reported as sensor -2147483648).
  EXPECT_NE(errorOf([&] { chainOf("1e30"); }).find("row 1: sensor id is outside 0..1000000"), std::string::npos);
  EXPECT_NE(errorOf([&] { chainOf("-1"); }).find("sensor id is outside"), std::string::npos);
  EXPECT_NE(errorOf([&] { chainOf("2.5"); }).find("sensor id is not a whole number"), std::string::npos);
  EXPECT_NE(errorOf([&] { chainOf("nan"); }).find("sensor id is not a whole number"), std::string::npos);
}

TEST(ImuChainCsv, SamplesAreFiniteAndPhysicallyPossible) {
  // `orient` once turned accelerations of 1e308 m/s^2 into NaN quaternions.
  const std::string header = "t,sensor,ax,ay,az,gx,gy,gz,mx,my,mz\n";
  const auto chainOf = [&](const std::string& row) { return readImuChain(CsvTable::parse(header + row + "\n", "c.csv")); };
  EXPECT_EQ(chainOf("0,0,0,0,9.8,0,0,0,20,0,-40").at(0).size(), 1u);
  EXPECT_NE(errorOf([&] { chainOf("0,0,0,0,1e308,0,0,0,20,0,-40"); }).find("c.csv: row 1: acceleration (m/s^2) is beyond 10000"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { chainOf("0,0,0,0,9.8,0,-2e3,0,20,0,-40"); }).find("rotation rate (rad/s) is beyond 1000"), std::string::npos);
  EXPECT_NE(errorOf([&] { chainOf("0,0,0,0,9.8,0,0,0,nan,0,-40"); }).find("magnetic field (uT) is not a number"), std::string::npos);
  EXPECT_NE(errorOf([&] { chainOf("inf,0,0,0,9.8,0,0,0,20,0,-40"); }).find("time is not a number"), std::string::npos);
  EXPECT_NE(errorOf([&] { readTriads(CsvTable::parse("ax,ay,az\n1,2,1e9\n", "t.csv"), {"ax", "ay", "az"}); })
                .find("t.csv: row 1: a value is beyond 1e+07"), std::string::npos);
}
