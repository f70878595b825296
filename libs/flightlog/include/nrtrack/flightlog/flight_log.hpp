// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/flightlog/flight_log.hpp — a flight (or simulation) log read from any supported
// format, as a RunLog plus what `replay` needs to analyse it the way its producer would.
#pragma once

#include <nrtrack/runlog/run_log.hpp>

#include <string>
#include <vector>

namespace nrtrack::flightlog {

// A column of the file kept as logged (units as in the file), for analyses that must use the
// producer's own numbers, e.g. the paper's compute times from `solve_time` or `nr_time`.
struct ExtraColumn {
  std::string name;
  std::string unit;  // "ns", "s", ...
  std::vector<double> values;
};

struct FlightLog {
  std::string path;
  std::string format;      // "blimp-csv", "quad-nr-csv", "quad-mpc-csv", "nrtrack", "mapped-csv", "ulog"
  std::string vehicle;     // "blimp", "quadrotor"; "" when the log does not say
  std::string controller;  // "nr", "nmpc", "fbl", ...; "" when unknown
  std::string platform;    // "hardware", "sim"; "" when unknown

  // States, inputs, reference and solve_ns as logged. Quadrotor CSV logs hold only x, y, z, yaw
  // as state and their throttle with a positive sign (see throttle_sign).
  runlog::RunLog log;

  // The logged reference row r is r(t_r + reference_lead_s): the quadrotor loggers record the
  // lookahead target (0.8 s NR, 3.0 s NMPC), not the reference at the row's time.
  double reference_lead_s = 0;
  // Controller period in s from the log (blimp dT, quadrotor 0.01); 0 when unknown.
  double period_s = 0;
  // -1 when the file logged negative throttle (PX4 thrust_body convention), +1 otherwise.
  int throttle_sign = 1;

  // Empty when the log has a reference; otherwise why not (tracking metrics are then skipped).
  std::string no_reference;

  std::vector<std::string> notes;     // the log's own metadata strings, in order
  std::vector<std::string> warnings;  // things worth telling the user (e.g. row-count mismatch)
  std::vector<ExtraColumn> extra;     // columns kept as logged
  // Which extra column holds the controller's own compute time, and its factor to ms.
  std::string compute_column;
  double compute_column_to_ms = 0;

  const ExtraColumn* find_extra(const std::string& name) const;
};

}  // namespace nrtrack::flightlog
