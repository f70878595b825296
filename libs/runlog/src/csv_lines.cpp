// SPDX-License-Identifier: BSD-3-Clause
// csv_lines.cpp — LineReader and split_cells.
#include <nrtrack/runlog/csv_lines.hpp>

namespace nrtrack::runlog {

bool LineReader::next(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  line_offset_ = pos_;
  const size_t end = text_.find('\n', pos_);
  ++line_number_;
  if (end == std::string_view::npos) {
    line = text_.substr(pos_);
    pos_ = text_.size();
    unterminated_ = true;
  } else {
    line = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    unterminated_ = false;
  }
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return true;
}

void split_cells(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      cells.push_back(line.substr(start));
      return;
    }
    cells.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

std::string_view trimmed(std::string_view cell) {
  while (!cell.empty() && (cell.front() == ' ' || cell.front() == '\t')) cell.remove_prefix(1);
  while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\t')) cell.remove_suffix(1);
  return cell;
}

}  // namespace nrtrack::runlog
