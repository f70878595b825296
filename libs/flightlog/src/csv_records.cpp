// SPDX-License-Identifier: BSD-3-Clause
// csv_records.cpp — the quote-aware record splitter.
#include <nrtrack/flightlog/csv_records.hpp>

#include <stdexcept>

namespace nrtrack::flightlog {

bool CsvRecords::next(std::vector<std::string_view>& cells) {
  cells.clear();
  blank_before_ = 0;
  // Skip blank lines (LF or CRLF); remember the first so callers can refuse gaps inside data.
  while (pos_ < text_.size()) {
    if (text_[pos_] == '\n') {
      if (!blank_before_) blank_before_ = next_line_;
      ++pos_;
      ++next_line_;
    } else if (text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n') {
      if (!blank_before_) blank_before_ = next_line_;
      pos_ += 2;
      ++next_line_;
    } else {
      break;
    }
  }
  if (pos_ >= text_.size()) return false;

  line_ = next_line_;
  offset_ = pos_;
  unterminated_ = true;
  const size_t n = text_.size();
  size_t cell_start = pos_;
  while (pos_ < n) {
    const char c = text_[pos_];
    if (c == '"' && pos_ == cell_start) {
      // Quoted cell: runs to the closing quote; "" inside is an escaped quote.
      const size_t open_line = next_line_;
      size_t i = pos_ + 1;
      while (true) {
        const size_t q = text_.find('"', i);
        if (q == std::string_view::npos)
          throw std::runtime_error("line " + std::to_string(open_line) +
                                   ": a quoted cell is never closed (the file ends inside it)");
        for (size_t k = i; k < q; ++k)
          if (text_[k] == '\n') ++next_line_;
        if (q + 1 < n && text_[q + 1] == '"') {
          i = q + 2;
          continue;
        }
        cells.push_back(text_.substr(pos_ + 1, q - pos_ - 1));
        pos_ = q + 1;
        break;
      }
      // After the closing quote: the cell must end here.
      if (pos_ < n && text_[pos_] == '\r' && pos_ + 1 < n && text_[pos_ + 1] == '\n') ++pos_;
      if (pos_ >= n) return true;
      if (text_[pos_] == ',') {
        ++pos_;
        cell_start = pos_;
        if (pos_ >= n) {  // a trailing comma at the very end: one more, empty, cell
          cells.emplace_back();
          return true;
        }
        continue;
      }
      if (text_[pos_] == '\n') {
        ++pos_;
        ++next_line_;
        unterminated_ = false;
        return true;
      }
      throw std::runtime_error("line " + std::to_string(next_line_) +
                               ": text after the closing quote of a quoted cell");
    }
    if (c == ',') {
      cells.push_back(text_.substr(cell_start, pos_ - cell_start));
      ++pos_;
      cell_start = pos_;
      continue;
    }
    if (c == '\n') {
      size_t end = pos_;
      if (end > cell_start && text_[end - 1] == '\r') --end;
      cells.push_back(text_.substr(cell_start, end - cell_start));
      ++pos_;
      ++next_line_;
      unterminated_ = false;
      return true;
    }
    ++pos_;
  }
  size_t end = n;
  if (end > cell_start && text_[end - 1] == '\r') --end;
  cells.push_back(text_.substr(cell_start, end - cell_start));
  return true;
}

std::string unquoted(std::string_view cell) {
  std::string out;
  out.reserve(cell.size());
  for (size_t i = 0; i < cell.size(); ++i) {
    out += cell[i];
    if (cell[i] == '"' && i + 1 < cell.size() && cell[i + 1] == '"') ++i;
  }
  return out;
}

}  // namespace nrtrack::flightlog
