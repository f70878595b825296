// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/runlog/csv_lines.hpp — lines and comma-separated cells over an in-memory text, as views.
//
// Shared by every CSV log reader so they agree on line breaks (LF or CRLF), line numbering and
// what a truncated file looks like (a last line with no line break).
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace nrtrack::runlog {

class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  // The next line without its line break (and without a trailing '\r'); false at the end.
  bool next(std::string_view& line);
  // 1-based number of the line last returned by next().
  size_t line_number() const { return line_number_; }
  // Byte offset of the start of the line last returned.
  size_t line_offset() const { return line_offset_; }
  // True when the line last returned ended the file without a line break: a writer that stops
  // mid-row leaves exactly this, so readers treat it as a truncated row.
  bool unterminated() const { return unterminated_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  size_t line_number_ = 0;
  size_t line_offset_ = 0;
  bool unterminated_ = false;
};

// Splits `line` at commas into `cells` (cleared first; its capacity is reused, so a reader that
// keeps one vector allocates nothing per row). No quoting: log cells are numbers or plain words.
void split_cells(std::string_view line, std::vector<std::string_view>& cells);

// `cell` without leading and trailing spaces and tabs.
std::string_view trimmed(std::string_view cell);

}  // namespace nrtrack::runlog
