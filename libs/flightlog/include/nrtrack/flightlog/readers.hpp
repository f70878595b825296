// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/flightlog/readers.hpp — reading a flight log, with its format detected from its first
// bytes and header row.
//
// Formats:
//   blimp-csv     the paper's blimp logger (docs/replay.md#blimp-log-format): 39 columns ending in
//                 solve_time (CPU ns) and metadata; the derivative and (wrong) error columns are
//                 not read.
//   quad-nr-csv   the quadrotor NR logger (docs/replay.md#quadrotor-log-formats): ..., pred_time, nr_time (s).
//   quad-mpc-csv  the quadrotor NMPC logger: ..., mpc_time, ctrl_callback_time_history (s).
//   nrtrack       nrtrack's own log (docs/log-format.md).
//   mapped-csv    any CSV, through a YAML column mapping (column_mapping.hpp).
// PX4 ULog files are detected (by their magic) so callers can route them to the ULog reader.
//
// Every error is a runlog::LogError naming the file and the line, data row and column.
#pragma once

#include <nrtrack/flightlog/flight_log.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace nrtrack::flightlog {

// "blimp-csv", "quad-nr-csv", "quad-mpc-csv", "nrtrack", "mapped-csv", "ulog".
std::vector<std::string> format_names();

// The format of `path` from its content; throws LogError naming the file and listing what each
// format needs when nothing matches. Never returns "mapped-csv" (that needs a mapping file).
std::string detect_format(const std::string& path);

struct ReadOptions {
  std::string format;          // "" = detect
  std::string mapping_path;    // YAML column mapping; implies mapped-csv
  bool allow_damaged = false;  // ULog: replay the readable part of a damaged file
};

// Reads a log of any format above (ULog only in builds with libs/ulog; otherwise LogError).
FlightLog read_flight_log(const std::string& path, const ReadOptions& options = {});
// The same on the file's content already in memory (`path` only names it in messages); the
// mapping of mapped-csv is still read from options.mapping_path.
FlightLog parse_flight_log(const std::string& path, std::string_view text, const ReadOptions& options = {});

// The single readers, on a file's text already in memory.
FlightLog read_blimp_csv(const std::string& path, std::string_view text);
FlightLog read_quad_csv(const std::string& path, std::string_view text);  // NR and NMPC
FlightLog read_nrtrack_log(const std::string& path, std::string_view text);
FlightLog read_mapped_csv(const std::string& path, std::string_view text,
                          const std::string& mapping_path);
struct ColumnMapping;  // column_mapping.hpp: a mapping already parsed
FlightLog read_mapped_csv(const std::string& path, std::string_view text, const ColumnMapping& mapping);

}  // namespace nrtrack::flightlog
