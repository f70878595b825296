// SPDX-License-Identifier: BSD-3-Clause
// bad_logs_test.cpp — every damaged CSV log gives a LogError naming the file and the spot.
#include "temp_files.hpp"

#include <nrtrack/flightlog/readers.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <gtest/gtest.h>

namespace nrtrack::flightlog {
namespace {

using testing::data_file;
using testing::slurp;
using testing::TempDir;

// The first `lines` lines of a shipped log (the quad logs have no multi-line cells; the blimp
// ones do in their first rows, so callers count records there).
std::string head_lines(const std::string& relative, size_t lines) {
  const std::string text = slurp(data_file(relative));
  size_t pos = 0;
  for (size_t i = 0; i < lines && pos != std::string::npos; ++i) {
    pos = text.find('\n', pos);
    if (pos != std::string::npos) ++pos;
  }
  return text.substr(0, pos);
}

std::string error_of(const std::string& path, const ReadOptions& options = {}) {
  try {
    read_flight_log(path, options);
  } catch (const runlog::LogError& e) {
    return e.what();
  }
  return "";
}

void expect_contains(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << "message: " << message << "\nexpected: " << part;
}

TEST(BadLogs, EmptyFile) {
  TempDir dir;
  const std::string path = dir.write("empty.log", "");
  const std::string e = error_of(path);
  expect_contains(e, path);
  expect_contains(e, "empty file");
}

TEST(BadLogs, MissingFileAndFolder) {
  expect_contains(error_of("/no/such/file.log"), "/no/such/file.log");
  TempDir dir;
  expect_contains(error_of(dir.path().string()), "is a folder");
}

TEST(BadLogs, TruncatedLastRowQuad) {
  TempDir dir;
  std::string text = head_lines("quad/nr_comp_0_quad_CH.log", 11);  // header + 10 rows
  text.resize(text.size() - 20);                                      // cut inside row 10
  const std::string path = dir.write("cut.log", text);
  const std::string e = error_of(path);
  expect_contains(e, path + ": line 11 (data row 10): truncated last row");
}

TEST(BadLogs, TruncatedLastRowBlimpAfterMultiLineCells) {
  TempDir dir;
  // The NR blimp log's record 3 (data row 3) spans lines 4-7 (a 4-line quoted alpha); line 8 is
  // data row 4. Cut data row 6 (line 10) short.
  std::string text = head_lines("blimp/official_NR_CH.log", 10);
  text.resize(text.size() - 30);
  const std::string e = error_of(dir.write("cut.log", text));
  expect_contains(e, "line 10 (data row 6): truncated last row");
}

TEST(BadLogs, UnclosedQuote) {
  TempDir dir;
  std::string text = head_lines("blimp/official_NR_CH.log", 5);  // stops inside the quoted alpha
  const std::string e = error_of(dir.write("quote.log", text));
  expect_contains(e, "line 4: a quoted cell is never closed");
}

TEST(BadLogs, NonNumericCell) {
  TempDir dir;
  std::string text = head_lines("quad/mpc_CH.log", 6);
  // Data row 3 is line 4; make its 'z' cell (4th column) non-numeric.
  size_t line4 = 0;
  for (int i = 0; i < 3; ++i) line4 = text.find('\n', line4) + 1;
  size_t cell = line4;
  for (int i = 0; i < 3; ++i) cell = text.find(',', cell) + 1;
  text.replace(cell, text.find(',', cell) - cell, "oops");
  const std::string path = dir.write("nan.log", text);
  const std::string e = error_of(path);
  expect_contains(e, path + ": line 4 (data row 3), column 4 'z': expected a number, found 'oops'");
}

TEST(BadLogs, WrongCellCount) {
  TempDir dir;
  std::string text = head_lines("quad/mpc_CH.log", 4) + "1,2,3\n";
  const std::string e = error_of(dir.write("short.log", text));
  expect_contains(e, "line 5 (data row 4): 3 cells, the header has 16 columns");
}

TEST(BadLogs, MissingRequiredColumn) {
  TempDir dir;
  std::string text = head_lines("quad/nr_comp_0_quad_CH.log", 5);
  text.replace(text.find("yaw_ref"), 7, "yaw_rex");
  const std::string e = error_of(dir.write("col.log", text));
  expect_contains(e, "line 1 (header): missing required column 'yaw_ref' for the quad-nr-csv format");
}

TEST(BadLogs, MissingColumnMakesTheFormatUnknown) {
  TempDir dir;
  std::string text = head_lines("blimp/official_FBL_CH.log", 3);
  text.replace(text.find("solve_time"), 10, "solve_tim3");
  const std::string path = dir.write("unknown.log", text);
  const std::string e = error_of(path);
  expect_contains(e, "unknown log format");
  expect_contains(e, "--mapping");
  // Forcing the format names the missing column instead.
  expect_contains(error_of(path, testing::forced_format("blimp-csv")), "missing required column 'solve_time'");
}

TEST(BadLogs, EmptyLineInsideRows) {
  TempDir dir;
  std::string text = head_lines("quad/mpc_CH.log", 3) + "\n" + head_lines("quad/mpc_CH.log", 4).substr(head_lines("quad/mpc_CH.log", 3).size());
  const std::string e = error_of(dir.write("gap.log", text));
  expect_contains(e, "line 4: empty line inside the data rows");
}

TEST(BadLogs, BinaryJunk) {
  TempDir dir;
  const std::string e = error_of(dir.write("junk.bin", std::string("\x7f" "ELF\0\0\0", 7)));
  expect_contains(e, "binary data");
}

TEST(BadLogs, ULogBadMagic) {
  TempDir dir;
  const std::string path = dir.write("bad.ulg", std::string("ULog\x02\x00\x00\x01", 8));
  const std::string e = error_of(path);
  expect_contains(e, path);
  expect_contains(e, "bad ULog magic");
}

TEST(BadLogs, HeaderOnlyIsAnEmptyLogNotACrash) {
  TempDir dir;
  const FlightLog f = read_flight_log(dir.write("header.log", head_lines("quad/mpc_CH.log", 1)));
  EXPECT_EQ(f.log.rows(), 0u);
}

}  // namespace
}  // namespace nrtrack::flightlog
