// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/flightlog/csv_table.hpp — a CSV log with a header row, parsed column by column.
//
// Every flight-log CSV reader does the same thing: find the columns it needs by name, parse
// those as numbers (and nothing else, so junk in a column nobody uses cannot fail a replay),
// and keep one text column (the loggers' `metadata`). Errors name the file, the line, the data
// row and the column.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace nrtrack::flightlog {

struct TextCell {
  size_t row;         // 0-based data row
  std::string value;  // unquoted
};

struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  // One entry per header column: the parsed numbers of a requested column, empty otherwise.
  std::vector<std::vector<double>> numbers;
  // The text column's cells other than "" and "0" (the loggers pad with "0"), in row order.
  std::vector<TextCell> text;
  size_t rows = 0;

  // Index of a header column (exact name, surrounding spaces ignored); nullopt when absent.
  std::optional<size_t> find(std::string_view name) const;
  // The numbers of a column parsed by read_csv_table; throws LogError naming the file when the
  // column is absent (the reader decides which columns are required).
  const std::vector<double>& column(std::string_view name) const;
};

// The header row of a CSV file (first record), for format detection.
std::vector<std::string> read_csv_header(const std::string& path, std::string_view text);

// Parses `text` (the content of `path`). `numeric` names the columns to parse as numbers: a
// missing one is an error naming the file and `format_name`. `text_column` (may be empty or
// absent from the header) is kept as text. Every data row must have as many cells as the header.
CsvTable read_csv_table(const std::string& path, std::string_view text,
                        const std::vector<std::string>& numeric, std::string_view text_column,
                        std::string_view format_name);

}  // namespace nrtrack::flightlog
