#include "launcher/sweep/csv.h"

#include <gtest/gtest.h>

#include <cmath>

namespace antsar::sweep {
namespace {

TEST(Csv, QuotesOnlyWhenNeeded) {
  EXPECT_EQ(csv_line({"a", "b c", "5,5", "say \"hi\"", ""}), "a,b c,\"5,5\",\"say \"\"hi\"\"\",\n");
}

TEST(Csv, RoundTrip) {
  CsvRow h = {"id", "text", "n"};
  CsvRow r1 = {"1", "5,5", "3.25"};
  CsvRow r2 = {"2", "line\nbreak \"q\"", ""};
  CsvTable t = parse_csv(csv_line(h) + csv_line(r1) + csv_line(r2));
  EXPECT_EQ(t.header, h);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0], r1);
  EXPECT_EQ(t.rows[1], r2);
  EXPECT_EQ(t.dropped, 0u);
}

TEST(Csv, CutOffLastRecordIsDropped) {
  std::string text = csv_line({"a", "b"}) + csv_line({"1", "2"}) + "3,";
  CsvTable t = parse_csv(text);
  EXPECT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.dropped, 1u);
  // Cut inside a quoted field.
  t = parse_csv(csv_line({"a", "b"}) + "1,\"x\ny");
  EXPECT_EQ(t.rows.size(), 0u);
  EXPECT_EQ(t.dropped, 1u);
  // Wrong width.
  t = parse_csv("a,b\n1,2,3\n4,5\n");
  EXPECT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.dropped, 1u);
}

TEST(Csv, Numbers) {
  EXPECT_EQ(format_number(1234.0), "1234");
  EXPECT_EQ(format_number(100000.0), "100000");
  EXPECT_EQ(format_number(-3.0), "-3");
  EXPECT_EQ(format_number(1e20), "1e+20");
  EXPECT_EQ(format_number(2.5e-7), "2.5e-07");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(-0.0), "0");
  EXPECT_EQ(format_number(std::nan("")), "");
  double v = 1.0 / 3.0, back;
  ASSERT_TRUE(parse_number(format_number(v), back));
  EXPECT_EQ(back, v);
  EXPECT_FALSE(parse_number("", back));
  EXPECT_FALSE(parse_number("12x", back));
}

}  // namespace
}  // namespace antsar::sweep
