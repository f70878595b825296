// SPDX-License-Identifier: BSD-3-Clause
// figure_data.hpp — what the run figure and the suite report both read out of a RunLog: columns,
// tracking errors paired the paper's way, compute times, and the units of the usual inputs.
#pragma once

#include <nrtrack/runlog/run_log.hpp>

#include <string>
#include <vector>

namespace nrtrack::plot {

// The metadata value, or "" when the key is absent.
std::string metadata(const runlog::RunLog& log, const char* key);

// Units of the usual input names ("fx" -> "N", "tau_z" -> "N·m"); unknown names get none rather
// than a wrong one.
std::string input_unit(const std::string& name);
// "name [unit]", or just the name without a unit.
std::string with_unit(const std::string& name, const std::string& unit);
// snprintf into a std::string.
std::string number_text(double v, const char* format);

// sign * state[state] for every row.
std::vector<double> state_column(const runlog::RunLog& log, int state, double sign = 1);
// sign * ref[k] (k: 0 x, 1 y, 2 z, 3 yaw) for every row.
std::vector<double> reference_column(const runlog::RunLog& log, int k, double sign = 1);

// Tracking errors against the reference for the same instant: with a leading reference
// (the logged row is r(t + lead)), reference row i pairs with the first state at least `lead_s`
// later (the paper's pairing). Needs log.output_state (4 indices). `t` is the state's time.
struct TrackingErrors {
  std::vector<double> t;
  std::vector<double> position;  // |p - p_ref| [m]
  std::vector<double> yaw;       // wrap(yaw - yaw_ref) to (-pi, pi] [rad]
};
TrackingErrors tracking_errors(const runlog::RunLog& log, double lead_s);

// The rows where the controller ran: time and compute time in milliseconds.
void compute_ms(const runlog::RunLog& log, std::vector<double>& t, std::vector<double>& ms);

}  // namespace nrtrack::plot
