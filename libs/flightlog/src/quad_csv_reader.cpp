// SPDX-License-Identifier: BSD-3-Clause
// quad_csv_reader.cpp — the quadrotor NR and NMPC loggers (docs/replay.md#quadrotor-log-formats).
//
// Columns: time (s), x y z yaw (NED m, unwrapped rad), throttle (normalised, negative in the
// hardware and MPC logs), roll/pitch/yaw rate commands (rad/s), the reference the controller
// aimed at (r(t + 0.8 s) for NR, r(t + 3.0 s) for NMPC), then compute times in s and metadata.
#include <nrtrack/flightlog/csv_table.hpp>
#include <nrtrack/flightlog/readers.hpp>
#include <nrtrack/flightlog/throttle_map.hpp>
#include <nrtrack/runlog/number_text.hpp>

#include "solve_ns.hpp"

#include <algorithm>

namespace nrtrack::flightlog {

namespace {

const std::vector<std::string> kStates = {"x", "y", "z", "yaw"};
const std::vector<std::string> kInputs = {"throttle", "roll_rate", "pitch_rate", "yaw_rate"};
const std::vector<std::string> kReference = {"x_ref", "y_ref", "z_ref", "yaw_ref"};
// Timing columns that some versions of the loggers add; kept as logged when present.
const std::vector<std::string> kOptionalTimes = {"pred_time", "ctrl_callback_time",
                                                 "ctrl_callback_time_history"};

constexpr double kNrLookahead = 0.8;   // NR logs r(t + 0.8 s) (docs/replay.md#quadrotor-log-formats)
constexpr double kMpcHorizon = 3.0;    // and NMPC r(t + 3.0 s)
constexpr double kRateLimit = 0.8;     // rad/s, every version (docs/original-code.md#quadrotor-limits-and-rates)
constexpr double kMaxThrust = 27.0;    // N
constexpr double kNrMinThrust = 0.5;   // N (TCST-NR; MPC allows 0)

// "Horizon:3.0" in the MPC metadata.
double horizon_from_notes(const std::vector<std::string>& notes) {
  for (const std::string& n : notes) {
    if (n.rfind("Horizon:", 0) != 0) continue;
    double h = 0;
    if (runlog::parse_double(std::string_view(n).substr(8), h) && h > 0) return h;
  }
  return kMpcHorizon;
}

}  // namespace

FlightLog read_quad_csv(const std::string& path, std::string_view text) {
  const std::vector<std::string> header = read_csv_header(path, text);
  const auto has = [&](const std::string& name) {
    return std::find(header.begin(), header.end(), name) != header.end();
  };
  const bool mpc = has("mpc_time");
  const std::string time_column = mpc ? "mpc_time" : "nr_time";
  std::vector<std::string> numeric = {"time"};
  for (const auto* block : {&kStates, &kInputs, &kReference})
    numeric.insert(numeric.end(), block->begin(), block->end());
  numeric.push_back(time_column);
  for (const std::string& name : kOptionalTimes)
    if (has(name)) numeric.push_back(name);
  const CsvTable table =
      read_csv_table(path, text, numeric, "metadata", mpc ? "quad-mpc-csv" : "quad-nr-csv");

  FlightLog out;
  out.path = path;
  out.format = mpc ? "quad-mpc-csv" : "quad-nr-csv";
  out.vehicle = "quadrotor";
  out.controller = mpc ? "nmpc" : "nr";
  out.period_s = 0.01;  // the 100 Hz ROS timer of every version
  for (const TextCell& cell : table.text) out.notes.push_back(cell.value);
  if (!out.notes.empty()) {
    if (out.notes[0] == "Hardware") out.platform = "hardware";
    else if (out.notes[0] == "Sim") out.platform = "sim";
  }
  out.reference_lead_s = mpc ? horizon_from_notes(out.notes) : kNrLookahead;

  // Sign convention: the hardware and MPC loggers publish negative throttle (PX4 thrust_body z).
  // The majority sign decides, so a few zero or stray rows cannot flip it.
  const std::vector<double>& throttle = table.column("throttle");
  size_t negative = 0, positive = 0;
  for (double v : throttle) {
    if (v < 0) ++negative;
    else if (v > 0) ++positive;
  }
  out.throttle_sign = negative > positive ? -1 : 1;

  runlog::RunLog& log = out.log;
  log.state_names = kStates;
  log.input_names = kInputs;
  log.output_state = {0, 1, 2, 3};
  // Throttle limits are the thrust limits through the platform's curve (iris when unknown).
  const ThrustMap map = thrust_map_for_platform(out.platform).value_or(ThrustMap::iris_sitl);
  log.input_lo = {throttle_from_thrust(map, mpc ? 0.0 : kNrMinThrust), -kRateLimit, -kRateLimit,
                  -kRateLimit};
  log.input_hi = {throttle_from_thrust(map, kMaxThrust), kRateLimit, kRateLimit, kRateLimit};

  const size_t rows = table.rows;
  log.reserve(rows);
  log.t = table.column("time");
  std::vector<const std::vector<double>*> states, inputs, refs;
  for (const auto& n : kStates) states.push_back(&table.column(n));
  for (const auto& n : kInputs) inputs.push_back(&table.column(n));
  for (const auto& n : kReference) refs.push_back(&table.column(n));
  const std::vector<double>& solve = table.column(time_column);
  const double sign = out.throttle_sign;
  for (size_t r = 0; r < rows; ++r) {
    for (const auto* c : states) log.x.push_back((*c)[r]);
    log.u.push_back(sign * (*inputs[0])[r]);
    for (size_t i = 1; i < inputs.size(); ++i) log.u.push_back((*inputs[i])[r]);
    for (const auto* c : refs) log.ref.push_back((*c)[r]);
    log.solve_ns.push_back(solve_ns_from(solve[r], 1e9));
    log.flags.push_back(runlog::kControllerTick);
  }
  out.extra.push_back({time_column, "s", solve});
  for (const std::string& name : kOptionalTimes)
    if (has(name)) out.extra.push_back({name, "s", table.column(name)});
  out.compute_column = time_column;
  out.compute_column_to_ms = 1e3;

  log.metadata["vehicle"] = out.vehicle;
  log.metadata["controller"] = out.controller;
  if (!out.platform.empty()) log.metadata["platform"] = out.platform;
  log.metadata["dt"] = "0.01";
  log.metadata["throttle_sign"] = out.throttle_sign < 0 ? "negative (flipped on reading)" : "positive";
  log.metadata["thrust_map"] = name_of(map);
  std::string lead;
  runlog::append_number(lead, out.reference_lead_s);
  log.metadata["reference_lead_s"] = lead;
  log.metadata["source_format"] = out.format;
  return out;
}

}  // namespace nrtrack::flightlog
