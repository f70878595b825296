// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/flightlog/csv_records.hpp — CSV records over an in-memory text, with quoted cells.
//
// The paper's loggers write metadata cells such as "[[30]\n [30]\n [30]\n [20]]" (numpy arrays,
// quoted, with line breaks inside), so a record can span several lines. Cells are views into the
// text: a quoted cell is the text between its quotes, still holding any doubled quote ("")
// until unquoted() is called, which only the few metadata cells need.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace nrtrack::flightlog {

class CsvRecords {
 public:
  explicit CsvRecords(std::string_view text) : text_(text) {}

  // The next record's cells (the vector is cleared; its capacity is reused). False at the end.
  // Blank lines are skipped and reported through blank_line_before(). Throws std::runtime_error
  // (without the file name; callers add it) on a quote that is never closed.
  bool next(std::vector<std::string_view>& cells);

  size_t line_number() const { return line_; }      // 1-based line the last record starts on
  size_t byte_offset() const { return offset_; }    // where the last record starts
  size_t end_offset() const { return pos_; }        // just after the last record
  // True when the last record ran to the end of the text without a line break: a writer that
  // stopped mid-row.
  bool unterminated() const { return unterminated_; }
  // Line number of a blank line seen before the last record (0: none).
  size_t blank_line_before() const { return blank_before_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  size_t next_line_ = 1;
  size_t line_ = 0;
  size_t offset_ = 0;
  size_t blank_before_ = 0;
  bool unterminated_ = false;
};

// A quoted cell's text with each doubled quote made single.
std::string unquoted(std::string_view cell);

}  // namespace nrtrack::flightlog
