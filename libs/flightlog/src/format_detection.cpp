// SPDX-License-Identifier: BSD-3-Clause
// format_detection.cpp — which reader a file needs, from its first bytes and header row.
#include <nrtrack/flightlog/csv_table.hpp>
#include <nrtrack/flightlog/readers.hpp>
#ifdef NRTRACK_HAVE_ULOG
#include <nrtrack/flightlog/ulog_flight.hpp>
#endif
#include <nrtrack/runlog/file_text.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>

namespace nrtrack::flightlog {

using runlog::LogError;

std::vector<std::string> format_names() {
  return {"blimp-csv", "quad-nr-csv", "quad-mpc-csv", "nrtrack", "mapped-csv", "ulog"};
}

namespace {

// ULog files start with "ULog" 0x01 0x12 0x35 (PX4 ULog file format, header).
constexpr unsigned char kULogMagic[7] = {'U', 'L', 'o', 'g', 0x01, 0x12, 0x35};

bool has_ulog_magic(std::string_view text) {
  return text.size() >= sizeof kULogMagic && std::memcmp(text.data(), kULogMagic, sizeof kULogMagic) == 0;
}

bool has_all(const std::vector<std::string>& header, std::initializer_list<const char*> names) {
  return std::all_of(names.begin(), names.end(), [&](const char* n) {
    return std::find(header.begin(), header.end(), n) != header.end();
  });
}

std::string detect_from_text(const std::string& path, std::string_view text) {
  if (text.empty()) throw LogError(path + ": empty file");
  if (has_ulog_magic(text)) return "ulog";
  if (text.rfind("ULog", 0) == 0)
    throw LogError(path + ": byte 4: bad ULog magic (the file starts with 'ULog' but not with the "
                   "7-byte ULog signature)");
  if (text.rfind("# format: nrtrack-log", 0) == 0) return "nrtrack";
  // Binary junk is not a CSV: say so instead of listing missing columns.
  const size_t probe = std::min<size_t>(text.size(), 4096);
  for (size_t i = 0; i < probe; ++i)
    if (text[i] == '\0')
      throw LogError(path + ": byte " + std::to_string(i) + ": binary data, not a CSV log or a ULog");
  const std::vector<std::string> header = read_csv_header(path, text);
  if (has_all(header, {"solve_time", "psi_ref", "tauz"})) return "blimp-csv";
  if (has_all(header, {"mpc_time", "throttle"})) return "quad-mpc-csv";
  if (has_all(header, {"nr_time", "throttle"})) return "quad-nr-csv";
  std::string shown;
  for (size_t i = 0; i < header.size() && i < 8; ++i) shown += (i ? "," : "") + header[i];
  if (header.size() > 8) shown += ",...";
  throw LogError(path + ": line 1: unknown log format (header '" + shown +
                 "'). Known: the paper's blimp CSV (needs solve_time, psi_ref, tauz), the "
                 "quadrotor NR / NMPC CSVs (throttle with nr_time or mpc_time), nrtrack logs "
                 "('# format: nrtrack-log 1'), PX4 ULog; any other CSV needs --mapping FILE.yaml");
}

// The format options ask for ("" = detect), refused when it is not a known one.
std::string requested_format(const ReadOptions& options) {
  std::string format = options.format;
  if (format.empty() && !options.mapping_path.empty()) format = "mapped-csv";
  const auto known = format_names();
  if (!format.empty() && std::find(known.begin(), known.end(), format) == known.end()) {
    std::string list;
    for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
    throw LogError("unknown log format '" + format + "'; known: " + list);
  }
  return format;
}

}  // namespace

std::string detect_format(const std::string& path) {
  return detect_from_text(path, runlog::read_file_text(path));
}

FlightLog read_flight_log(const std::string& path, const ReadOptions& options) {
  requested_format(options);  // a bad --format is reported before the file is opened
  return parse_flight_log(path, runlog::read_file_text(path), options);
}

FlightLog parse_flight_log(const std::string& path, std::string_view text, const ReadOptions& options) {
  std::string format = requested_format(options);
  if (format.empty()) format = detect_from_text(path, text);
  if (format == "nrtrack") return read_nrtrack_log(path, text);
  if (format == "ulog") {
#ifdef NRTRACK_HAVE_ULOG
    ULogReadOptions ulog_options;
    ulog_options.allow_damaged = options.allow_damaged;
    return read_ulog_flight(path, text, ulog_options);
#else
    throw LogError(path + ": a PX4 ULog, and this build has no ULog reader");
#endif
  }
  if (format == "blimp-csv") return read_blimp_csv(path, text);
  if (format == "quad-nr-csv" || format == "quad-mpc-csv") {
    FlightLog log = read_quad_csv(path, text);
    if (log.format != format)
      throw LogError(path + ": --format " + format + " was asked for, but the file is a " + log.format +
                     " log (its timing column says so)");
    return log;
  }
  if (options.mapping_path.empty())
    throw LogError(path + ": format mapped-csv needs a column mapping (--mapping FILE.yaml)");
  return read_mapped_csv(path, text, options.mapping_path);
}

}  // namespace nrtrack::flightlog
