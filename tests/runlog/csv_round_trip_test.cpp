// SPDX-License-Identifier: BSD-3-Clause
// csv_round_trip_test.cpp — write_csv then read_csv gives back the same log, bit for bit.
#include "sample_log.hpp"

#include <nrtrack/runlog/file_text.hpp>
#include <nrtrack/runlog/number_text.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <unistd.h>

namespace nrtrack::runlog {
namespace {

using testing::sample_log;
using testing::TempDir;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_doubles(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(same_bits(a[i], b[i])) << i << ": " << a[i] << " vs " << b[i];
}

TEST(CsvRoundTrip, EveryFieldComesBackExactly) {
  TempDir dir;
  const RunLog in = sample_log();
  const std::string path = dir.file("run.csv");
  write_csv(in, path);
  const RunLog out = read_csv(path);

  EXPECT_EQ(out.metadata, in.metadata);
  EXPECT_EQ(out.state_names, in.state_names);
  EXPECT_EQ(out.input_names, in.input_names);
  EXPECT_EQ(out.output_state, in.output_state);
  expect_same_doubles(out.input_lo, in.input_lo);
  expect_same_doubles(out.input_hi, in.input_hi);
  expect_same_doubles(out.t, in.t);
  expect_same_doubles(out.x, in.x);
  expect_same_doubles(out.u, in.u);
  expect_same_doubles(out.ref, in.ref);
  EXPECT_EQ(out.solve_ns, in.solve_ns);
  EXPECT_EQ(out.flags, in.flags);
}

TEST(CsvRoundTrip, NanSurvives) {
  TempDir dir;
  RunLog in = sample_log(2);
  in.x[1] = std::numeric_limits<double>::quiet_NaN();
  write_csv(in, dir.file("nan.csv"));
  const RunLog out = read_csv(dir.file("nan.csv"));
  EXPECT_TRUE(std::isnan(out.x[1]));
}

TEST(CsvRoundTrip, EmptyLogHasHeaderOnly) {
  TempDir dir;
  const RunLog in = sample_log(0);
  write_csv(in, dir.file("empty.csv"));
  const RunLog out = read_csv(dir.file("empty.csv"));
  EXPECT_EQ(out.rows(), 0u);
  EXPECT_EQ(out.state_names, in.state_names);
}

TEST(CsvRoundTrip, LayoutIsTheDocumentedOne) {
  TempDir dir;
  write_csv(sample_log(1), dir.file("layout.csv"));
  const std::string text = read_file_text(dir.file("layout.csv"));
  EXPECT_EQ(text.rfind("# format: nrtrack-log 1\n", 0), 0u);
  EXPECT_NE(text.find("# output_state: 0,1,2,3\n"), std::string::npos);
  EXPECT_NE(text.find("# input_lo: -0.035,-inf\n"), std::string::npos);
  EXPECT_NE(text.find("# input_hi: 0.035,inf\n"), std::string::npos);
  EXPECT_NE(text.find("# note: line one\\nline two: with colon \\\\ and backslash\n"), std::string::npos);
  EXPECT_NE(text.find("# key\\: with colon:   leading spaces\n"), std::string::npos);
  EXPECT_NE(text.find("\nt,x,y,z,yaw,fx,tauz,x_ref,y_ref,z_ref,yaw_ref,solve_ns,flags\n"), std::string::npos);
}

TEST(CsvRoundTrip, CrlfAndTrailingBlankLinesAreAccepted) {
  TempDir dir;
  write_csv(sample_log(3), dir.file("a.csv"));
  std::string text = read_file_text(dir.file("a.csv"));
  std::string crlf;
  for (char c : text) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  crlf += "\r\n\n";
  std::ofstream(dir.file("b.csv"), std::ios::binary) << crlf;
  const RunLog out = read_csv(dir.file("b.csv"));
  EXPECT_EQ(out.rows(), 3u);
  EXPECT_EQ(out.metadata, sample_log(3).metadata);
}

TEST(NumberText, ShortestRoundTrip) {
  for (double v : {0.1, 1.0 / 3.0, -0.0, 5e-324, 1.7976931348623157e308, 123456789.125}) {
    std::string s;
    append_number(s, v);
    double back = 1;
    ASSERT_TRUE(parse_double(s, back)) << s;
    EXPECT_TRUE(same_bits(v, back)) << s;
  }
  double v = 0;
  EXPECT_TRUE(parse_double("+1.5", v));
  EXPECT_EQ(v, 1.5);
  EXPECT_FALSE(parse_double("1.5x", v));
  EXPECT_FALSE(parse_double("", v));
  EXPECT_FALSE(parse_double(" 1", v));
  EXPECT_FALSE(parse_double("+-1", v));
  EXPECT_FALSE(parse_double("1e999", v));
}

TEST(CheckShape, RejectsMismatchedBlocks) {
  RunLog log = sample_log(2);
  log.u.pop_back();
  EXPECT_THROW(check_shape(log), LogError);
  log = sample_log(2);
  log.output_state = {0, 1, 2, 9};
  EXPECT_THROW(check_shape(log), LogError);
}

TEST(CsvWrite, RejectsReservedMetadataAndBadNames) {
  TempDir dir;
  RunLog log = sample_log(1);
  log.metadata["format"] = "mine";
  EXPECT_THROW(write_csv(log, dir.file("r.csv")), LogError);
  log = sample_log(1);
  log.state_names[0] = "a,b";
  EXPECT_THROW(write_csv(log, dir.file("r.csv")), LogError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path));
}

}  // namespace
}  // namespace nrtrack::runlog
