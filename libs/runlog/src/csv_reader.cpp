// SPDX-License-Identifier: BSD-3-Clause
// csv_reader.cpp — read_csv: nrtrack CSV (docs/log-format.md) → RunLog.
//
// One pass over one in-memory buffer. Every error names the file and the line (and, for data,
// the data row and column), because a user with a broken log needs to find the bad spot.
#include <nrtrack/runlog/csv_lines.hpp>
#include <nrtrack/runlog/file_text.hpp>
#include <nrtrack/runlog/number_text.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <nrtrack/runlog/csv_names.hpp>
#include "metadata_text.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

namespace nrtrack::runlog {

namespace {

class Reader {
 public:
  Reader(const std::string& path, std::string_view text)
      : path_(path), lines_(text), text_bytes_(text.size()) {}

  RunLog read() {
    std::string_view line;
    if (!lines_.next(line)) fail_file("empty file");
    while (!line.empty() && line.front() == '#') {
      read_metadata_line(line.substr(1));
      if (!lines_.next(line)) fail_file("no header row after the metadata");
    }
    check_preamble();
    read_header(line);
    read_rows();
    return std::move(log_);
  }

 private:
  [[noreturn]] void fail_file(const std::string& what) const {
    throw LogError(path_ + ": " + what);
  }
  [[noreturn]] void fail_line(const std::string& what) const {
    throw LogError(path_ + ": line " + std::to_string(lines_.line_number()) + ": " + what);
  }
  [[noreturn]] void fail_cell(size_t data_row, size_t column, std::string_view cell,
                              const char* expected) const {
    throw LogError(path_ + ": line " + std::to_string(lines_.line_number()) + " (data row " +
                   std::to_string(data_row + 1) + "), column " + std::to_string(column + 1) + " '" +
                   std::string(header_[column]) + "': expected " + expected + ", found '" +
                   std::string(cell) + "'");
  }

  void read_metadata_line(std::string_view body) {
    std::optional<MetadataEntry> entry;
    try {
      entry = parse_metadata_line(body);
    } catch (const std::invalid_argument& e) {
      fail_line(e.what());
    }
    if (!entry) return;  // a comment
    if (entry->key == "format") {
      // Checked at once: a different format's other lines would only give confusing errors.
      format_ = entry->value;
      if (format_ != kFormatTag)
        fail_line("unsupported log format '" + format_ + "' (this build reads '" + kFormatTag + "')");
    } else if (entry->key == "nx") {
      nx_ = count_value(entry->value, "nx");
    } else if (entry->key == "nu") {
      nu_ = count_value(entry->value, "nu");
    } else if (entry->key == "output_state") {
      for (std::string_view cell : list_cells(entry->value)) {
        int64_t index = 0;
        if (!parse_int64(cell, index) || index < 0 || index > 1'000'000)
          fail_line("output_state: not a state index: '" + std::string(cell) + "'");
        log_.output_state.push_back(static_cast<int>(index));
      }
    } else if (entry->key == "input_lo" || entry->key == "input_hi") {
      auto& limits = entry->key == "input_lo" ? log_.input_lo : log_.input_hi;
      for (std::string_view cell : list_cells(entry->value)) {
        double v = 0;
        if (!parse_double(cell, v)) fail_line(entry->key + ": not a number: '" + std::string(cell) + "'");
        limits.push_back(v);
      }
    } else {
      log_.metadata[entry->key] = entry->value;
    }
  }

  std::vector<std::string_view> list_cells(std::string_view value) {
    std::vector<std::string_view> cells;
    if (!value.empty()) split_cells(value, cells);
    return cells;
  }

  size_t count_value(const std::string& value, const char* key) {
    int64_t n = 0;
    if (!parse_int64(value, n) || n < 0 || n > 100'000)
      fail_line(std::string(key) + ": not a count: '" + value + "'");
    return static_cast<size_t>(n);
  }

  void check_preamble() {
    if (format_.empty())
      fail_file("not an nrtrack log: no '# format: " + std::string(kFormatTag) + "' line");
    if (!nx_ || !nu_) fail_file("the metadata lacks the 'nx' or 'nu' line");
    if (log_.input_lo.size() != *nu_ || log_.input_hi.size() != *nu_)
      fail_file("input_lo/input_hi must hold nu = " + std::to_string(*nu_) + " values each");
    for (int index : log_.output_state)
      if (static_cast<size_t>(index) >= *nx_)
        fail_file("output_state index " + std::to_string(index) + " is outside the " +
                  std::to_string(*nx_) + " states");
  }

  void read_header(std::string_view line) {
    split_cells(line, header_);
    const size_t expected = 1 + *nx_ + *nu_ + kTrailingCount;
    if (header_.size() != expected)
      fail_line("header has " + std::to_string(header_.size()) + " columns, expected " +
                std::to_string(expected) + " (t, " + std::to_string(*nx_) + " states, " +
                std::to_string(*nu_) + " inputs, x_ref, y_ref, z_ref, yaw_ref, solve_ns, flags)");
    if (header_[0] != kTimeColumn) fail_line("the first column must be 't'");
    for (int i = 0; i < kTrailingCount; ++i)
      if (header_[1 + *nx_ + *nu_ + i] != kTrailingColumns[i])
        fail_line("column " + std::to_string(2 + *nx_ + *nu_ + i) + " must be '" +
                  kTrailingColumns[i] + "'");
    for (size_t i = 0; i < *nx_; ++i) log_.state_names.emplace_back(header_[1 + i]);
    for (size_t i = 0; i < *nu_; ++i) log_.input_names.emplace_back(header_[1 + *nx_ + i]);
    if (lines_.unterminated()) fail_line("the file ends inside the header row");
  }

  void read_rows() {
    const size_t nx = *nx_, nu = *nu_, columns = header_.size();
    std::vector<std::string_view> cells;
    cells.reserve(columns);
    std::string_view line;
    size_t row = 0;
    size_t blank_line = 0;
    while (lines_.next(line)) {
      // Blank lines are tolerated only at the end (editors add them); inside the rows they mean
      // the file was spliced or damaged.
      if (line.empty()) {
        if (!blank_line) blank_line = lines_.line_number();
        continue;
      }
      if (blank_line)
        throw LogError(path_ + ": line " + std::to_string(blank_line) +
                       ": empty line inside the data rows (before data row " +
                       std::to_string(row + 1) + ")");
      if (lines_.unterminated())
        fail_line("truncated last row (data row " + std::to_string(row + 1) +
                  "): the file does not end with a line break");
      split_cells(line, cells);
      if (cells.size() != columns)
        fail_line("data row " + std::to_string(row + 1) + " has " + std::to_string(cells.size()) +
                  " columns, the header has " + std::to_string(columns));
      if (row == 0) log_.reserve(estimate_rows(line.size()));
      double v = 0;
      if (!parse_double(cells[0], v)) fail_cell(row, 0, cells[0], "a number");
      log_.t.push_back(v);
      for (size_t c = 1; c < 1 + nx + nu + 4; ++c) {
        if (!parse_double(cells[c], v)) fail_cell(row, c, cells[c], "a number");
        if (c <= nx) log_.x.push_back(v);
        else if (c <= nx + nu) log_.u.push_back(v);
        else log_.ref.push_back(v);
      }
      int64_t ns = 0;
      if (!parse_int64(cells[columns - 2], ns)) fail_cell(row, columns - 2, cells[columns - 2], "an integer");
      log_.solve_ns.push_back(ns);
      uint32_t bits = 0;
      if (!parse_uint32(cells[columns - 1], bits))
        fail_cell(row, columns - 1, cells[columns - 1], "an unsigned integer");
      log_.flags.push_back(bits);
      ++row;
    }
  }

  // Rows are about the same length, so file size over the first row's length sizes the blocks
  // once instead of growing them row by row.
  size_t estimate_rows(size_t first_row_length) const {
    return text_bytes_ / std::max<size_t>(first_row_length, 1) + 1;
  }

  const std::string& path_;
  LineReader lines_;
  size_t text_bytes_;
  RunLog log_;
  std::string format_;
  std::optional<size_t> nx_, nu_;
  std::vector<std::string_view> header_;
};

}  // namespace

RunLog read_csv(const std::string& path) {
  const std::string text = read_file_text(path);
  return Reader(path, text).read();
}

RunLog parse_csv(const std::string& path, std::string_view text) { return Reader(path, text).read(); }

}  // namespace nrtrack::runlog
