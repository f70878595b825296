// SPDX-License-Identifier: BSD-3-Clause
// csv_records_test.cpp — the quote-aware record splitter.
#include <nrtrack/flightlog/csv_records.hpp>

#include <gtest/gtest.h>

namespace nrtrack::flightlog {
namespace {

TEST(CsvRecords, QuotedCellsWithLineBreaksAndEscapes) {
  CsvRecords r("a,b\r\n1,\"x\ny\"\r\n2,\"say \"\"hi\"\"\"\n3,\n");
  std::vector<std::string_view> cells;
  ASSERT_TRUE(r.next(cells));
  EXPECT_EQ(cells, (std::vector<std::string_view>{"a", "b"}));
  ASSERT_TRUE(r.next(cells));
  EXPECT_EQ(r.line_number(), 2u);
  EXPECT_EQ(cells[1], "x\ny");
  ASSERT_TRUE(r.next(cells));
  EXPECT_EQ(r.line_number(), 4u);  // the previous record took lines 2 and 3
  EXPECT_EQ(unquoted(cells[1]), "say \"hi\"");
  ASSERT_TRUE(r.next(cells));
  EXPECT_EQ(cells, (std::vector<std::string_view>{"3", ""}));
  EXPECT_FALSE(r.unterminated());
  EXPECT_FALSE(r.next(cells));
}

TEST(CsvRecords, UnterminatedLastRecord) {
  CsvRecords r("a\n1");
  std::vector<std::string_view> cells;
  ASSERT_TRUE(r.next(cells));
  ASSERT_TRUE(r.next(cells));
  EXPECT_TRUE(r.unterminated());
}

TEST(CsvRecords, BlankLinesAreReported) {
  CsvRecords r("a\n\n1\n\n");
  std::vector<std::string_view> cells;
  ASSERT_TRUE(r.next(cells));
  ASSERT_TRUE(r.next(cells));
  EXPECT_EQ(r.blank_line_before(), 2u);
  EXPECT_EQ(r.line_number(), 3u);
  EXPECT_FALSE(r.next(cells));
}

TEST(CsvRecords, TextAfterClosingQuoteIsAnError) {
  CsvRecords r("\"a\"b,c\n");
  std::vector<std::string_view> cells;
  EXPECT_THROW(r.next(cells), std::runtime_error);
}

}  // namespace
}  // namespace nrtrack::flightlog
