// SPDX-License-Identifier: BSD-3-Clause
// csv_errors_test.cpp — a damaged nrtrack log gives an error naming the file and the row.
#include "sample_log.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace nrtrack::runlog {
namespace {

using testing::sample_log;
using testing::TempDir;

std::string written_text(size_t rows) {
  TempDir dir;
  write_csv(sample_log(rows), dir.file("a.csv"));
  std::ifstream in(dir.file("a.csv"), std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Writes `text`, reads it, and returns the LogError message ("" when reading succeeded).
std::string read_error(const std::string& text, std::string* path_out = nullptr) {
  static TempDir dir;
  const std::string path = dir.file("bad.csv");
  std::ofstream(path, std::ios::binary) << text;
  if (path_out) *path_out = path;
  try {
    read_csv(path);
  } catch (const LogError& e) {
    return e.what();
  }
  return "";
}

// The sample has 11 metadata lines and a header: data row k is on line 12 + k.
constexpr int kFirstDataLine = 13;

std::string replace_line(std::string text, int line_number, const std::string& line) {
  size_t begin = 0;
  for (int i = 1; i < line_number; ++i) begin = text.find('\n', begin) + 1;
  const size_t end = text.find('\n', begin);
  return text.replace(begin, end - begin, line);
}

std::string line_of(const std::string& text, int line_number) {
  size_t begin = 0;
  for (int i = 1; i < line_number; ++i) begin = text.find('\n', begin) + 1;
  return text.substr(begin, text.find('\n', begin) - begin);
}

TEST(CsvErrors, SampleLayoutAssumption) {
  const std::string text = written_text(3);
  EXPECT_EQ(line_of(text, kFirstDataLine - 1).rfind("t,x,", 0), 0u);
}

TEST(CsvErrors, MissingFile) {
  try {
    read_csv("/nonexistent/run.csv");
    FAIL();
  } catch (const LogError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/run.csv"), std::string::npos);
  }
}

TEST(CsvErrors, EmptyFile) {
  std::string path;
  const std::string e = read_error("", &path);
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("empty file"), std::string::npos) << e;
}

TEST(CsvErrors, NotAnNrtrackLog) {
  EXPECT_NE(read_error("time,x\n1,2\n").find("not an nrtrack log"), std::string::npos);
  EXPECT_NE(read_error("# format: nrtrack-log 2\n").find("unsupported"), std::string::npos);
}

// `row` with its cell number `column` (0-based) replaced by `cell`.
std::string with_cell(const std::string& row, size_t column, const std::string& cell) {
  std::vector<std::string> cells;
  std::stringstream ss(row);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  cells.at(column) = cell;
  std::string out;
  for (size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
  return out;
}

TEST(CsvErrors, NonNumericCellNamesLineRowAndColumn) {
  std::string text = written_text(4);
  const std::string row = with_cell(line_of(text, kFirstDataLine + 2), 1, "abc");  // data row 3, x
  const std::string e = read_error(replace_line(text, kFirstDataLine + 2, row));
  EXPECT_NE(e.find("line 15 (data row 3), column 2 'x': expected a number, found 'abc'"),
            std::string::npos) << e;
}

TEST(CsvErrors, WrongColumnCountNamesTheRow) {
  std::string text = written_text(4);
  const std::string e = read_error(replace_line(text, kFirstDataLine + 1, "1,2,3"));
  EXPECT_NE(e.find("line 14"), std::string::npos) << e;
  EXPECT_NE(e.find("data row 2 has 3 columns"), std::string::npos) << e;
}

TEST(CsvErrors, TruncatedLastRow) {
  std::string text = written_text(4);
  text.resize(text.size() - 3);  // cut inside the last row
  const std::string e = read_error(text);
  EXPECT_NE(e.find("line 16"), std::string::npos) << e;
  EXPECT_NE(e.find("truncated last row (data row 4)"), std::string::npos) << e;
}

TEST(CsvErrors, EmptyLineInsideRows) {
  std::string text = written_text(4);
  const std::string e = read_error(replace_line(text, kFirstDataLine + 1, ""));
  EXPECT_NE(e.find("line 14: empty line"), std::string::npos) << e;
}

TEST(CsvErrors, BadIntegerColumns) {
  std::string text = written_text(2);
  const std::string row = with_cell(line_of(text, kFirstDataLine), 12, "1.5");
  const std::string e = read_error(replace_line(text, kFirstDataLine, row));
  EXPECT_NE(e.find("column 13 'flags': expected an unsigned integer, found '1.5'"), std::string::npos) << e;
}

TEST(CsvErrors, BadHeader) {
  std::string text = written_text(1);
  const std::string e = read_error(replace_line(text, kFirstDataLine - 1, "t,x,y"));
  EXPECT_NE(e.find("line 12: header has 3 columns"), std::string::npos) << e;
}

TEST(CsvErrors, BadMetadataEscape) {
  const std::string e = read_error("# format: nrtrack-log 1\n# note: a\\q\n");
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
  EXPECT_NE(e.find("escape"), std::string::npos) << e;
}

}  // namespace
}  // namespace nrtrack::runlog
