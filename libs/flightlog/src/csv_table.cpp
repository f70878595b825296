// SPDX-License-Identifier: BSD-3-Clause
// csv_table.cpp — read_csv_table: one pass, numbers parsed with from_chars straight into columns.
#include <nrtrack/flightlog/csv_records.hpp>
#include <nrtrack/flightlog/csv_table.hpp>
#include <nrtrack/runlog/csv_lines.hpp>
#include <nrtrack/runlog/number_text.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <algorithm>
#include <stdexcept>

namespace nrtrack::flightlog {

using runlog::LogError;

std::optional<size_t> CsvTable::find(std::string_view name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return std::nullopt;
}

const std::vector<double>& CsvTable::column(std::string_view name) const {
  const auto index = find(name);
  if (!index || numbers[*index].size() != rows)
    throw LogError(path + ": column '" + std::string(name) + "' was not read");
  return numbers[*index];
}

namespace {
std::vector<std::string> header_of(const std::string& path, CsvRecords& records) {
  std::vector<std::string_view> cells;
  bool any = false;
  try {
    any = records.next(cells);
  } catch (const std::runtime_error& e) {
    throw LogError(path + ": " + e.what());
  }
  if (!any) throw LogError(path + ": empty file");
  std::vector<std::string> header;
  header.reserve(cells.size());
  for (std::string_view cell : cells) header.emplace_back(runlog::trimmed(cell));
  return header;
}
}  // namespace

std::vector<std::string> read_csv_header(const std::string& path, std::string_view text) {
  CsvRecords records(text);
  return header_of(path, records);
}

CsvTable read_csv_table(const std::string& path, std::string_view text,
                        const std::vector<std::string>& numeric, std::string_view text_column,
                        std::string_view format_name) {
  CsvRecords records(text);
  CsvTable table;
  table.path = path;
  table.header = header_of(path, records);
  const size_t columns = table.header.size();
  table.numbers.resize(columns);

  std::vector<bool> wanted(columns, false);
  for (const std::string& name : numeric) {
    const auto index = table.find(name);
    if (!index)
      throw LogError(path + ": line 1 (header): missing required column '" + name + "' for the " +
                     std::string(format_name) + " format");
    wanted[*index] = true;
  }
  const auto text_index = text_column.empty() ? std::nullopt : table.find(text_column);

  std::vector<std::string_view> cells;
  cells.reserve(columns);
  size_t row = 0;
  bool reserved = false;
  while (true) {
    bool more = false;
    try {
      more = records.next(cells);
    } catch (const std::runtime_error& e) {
      throw LogError(path + ": " + e.what() + " (data row " + std::to_string(row + 1) + ")");
    }
    if (!more) break;
    // Built only on error: the happy path allocates nothing per row.
    const auto where = [&] {
      return "line " + std::to_string(records.line_number()) + " (data row " +
             std::to_string(row + 1) + ")";
    };
    if (records.blank_line_before() && row > 0)
      throw LogError(path + ": line " + std::to_string(records.blank_line_before()) +
                     ": empty line inside the data rows (before data row " +
                     std::to_string(row + 1) + ")");
    if (records.unterminated())
      throw LogError(path + ": " + where() +
                     ": truncated last row: the file ends without a line break");
    if (cells.size() != columns)
      throw LogError(path + ": " + where() + ": " + std::to_string(cells.size()) +
                     " cells, the header has " + std::to_string(columns) + " columns");
    if (!reserved) {
      // Rows are of similar length: size the columns once from the first row and the file size.
      const size_t row_bytes = std::max<size_t>(records.end_offset() - records.byte_offset(), 1);
      const size_t estimate = (text.size() - records.byte_offset()) / row_bytes + 1;
      for (size_t c = 0; c < columns; ++c)
        if (wanted[c]) table.numbers[c].reserve(estimate);
      reserved = true;
    }
    for (size_t c = 0; c < columns; ++c) {
      if (!wanted[c]) continue;
      double v = 0;
      const std::string_view cell = runlog::trimmed(cells[c]);
      if (!runlog::parse_double(cell, v))
        throw LogError(path + ": " + where() + ", column " + std::to_string(c + 1) + " '" +
                       table.header[c] + "': expected a number, found '" + std::string(cell) + "'");
      table.numbers[c].push_back(v);
    }
    if (text_index) {
      const std::string_view cell = runlog::trimmed(cells[*text_index]);
      if (!cell.empty() && cell != "0") table.text.push_back({row, unquoted(cell)});
    }
    ++row;
  }
  table.rows = row;
  return table;
}

}  // namespace nrtrack::flightlog
