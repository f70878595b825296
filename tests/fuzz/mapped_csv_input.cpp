// SPDX-License-Identifier: BSD-3-Clause
// mapped_csv_input.cpp — `nrtrack replay LOG --mapping MAP.yaml`: the column mapping and the CSV
// it maps come in one input, the mapping first, split at kSeparator.
#include "flight_checks.hpp"
#include "inputs.hpp"

#include <nrtrack/flightlog/column_mapping.hpp>
#include <nrtrack/flightlog/readers.hpp>

namespace nrtrack::fuzz {

void mapped_csv_input(Bytes input) {
  const auto [mapping_text, csv] = split_input(input);
  flightlog::FlightLog log;
  try {
    const flightlog::ColumnMapping mapping = flightlog::parse_column_mapping("fuzz-mapping.yaml", mapping_text);
    log = flightlog::read_mapped_csv("fuzz.csv", csv, mapping);
  } catch (const runlog::LogError&) {
    return;
  }
  check_and_analyse(log);
}

}  // namespace nrtrack::fuzz
