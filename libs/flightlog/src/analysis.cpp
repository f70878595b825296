// SPDX-License-Identifier: BSD-3-Clause
// analysis.cpp — the replay report's numbers.
#include <nrtrack/flightlog/analysis.hpp>

#include <cmath>
#include <limits>

namespace nrtrack::flightlog {

namespace {
bool finite_reference(const runlog::RunLog& log, size_t row) {
  for (size_t k = 0; k < 4; ++k)
    if (!std::isfinite(log.ref[row * 4 + k])) return false;
  return true;
}
}  // namespace

runlog::RunLog aligned_for_tracking(const FlightLog& flight) {
  const runlog::RunLog& in = flight.log;
  runlog::check_shape(in);
  const size_t rows = in.rows(), nx = in.state_names.size(), nu = in.input_names.size();
  bool all_finite = true;
  for (size_t r = 0; r < rows && all_finite; ++r) all_finite = finite_reference(in, r);
  if (!(flight.reference_lead_s > 0) && all_finite) return in;
  std::vector<size_t> pair;
  if (flight.reference_lead_s > 0) pair = metrics::lookahead_pairs(in.t, 0, rows, flight.reference_lead_s);
  else
    for (size_t i = 0; i < rows; ++i) pair.push_back(i);
  runlog::RunLog out;
  out.metadata = in.metadata;
  out.state_names = in.state_names;
  out.input_names = in.input_names;
  out.output_state = in.output_state;
  out.input_lo = in.input_lo;
  out.input_hi = in.input_hi;
  out.reserve(rows);
  for (size_t i = 0; i < rows; ++i) {
    const size_t j = pair[i];
    if (j >= rows || !finite_reference(in, i)) continue;
    out.t.push_back(in.t[j]);
    out.x.insert(out.x.end(), in.x.begin() + j * nx, in.x.begin() + (j + 1) * nx);
    out.u.insert(out.u.end(), in.u.begin() + j * nu, in.u.begin() + (j + 1) * nu);
    out.ref.insert(out.ref.end(), in.ref.begin() + i * 4, in.ref.begin() + (i + 1) * 4);
    out.solve_ns.push_back(in.solve_ns[j]);
    out.flags.push_back(in.flags[j]);
  }
  return out;
}

std::pair<double, double> tracked_window(const runlog::RunLog& log, const std::string& vehicle) {
  if (log.rows() == 0) return {0.0, 0.0};
  std::pair<double, double> whole{log.t.front(), log.t.back()};
  if (vehicle != "quadrotor") return whole;
  std::optional<size_t> first, last;
  for (size_t r = 0; r < log.rows(); ++r)
    if (log.ref[r * 4] != 0.0 || log.ref[r * 4 + 1] != 0.0) {
      if (!first) first = r;
      last = r;
    }
  if (!first) return whole;
  return {log.t[*first], log.t[*last]};
}

namespace {
// The producer's compute column in ms; rows without a measurement (nrtrack's -1) become NaN so
// mean_std leaves them out.
std::vector<double> compute_column_ms(const FlightLog& flight) {
  std::vector<double> out;
  const ExtraColumn* column = flight.find_extra(flight.compute_column);
  if (!column) return out;
  out.reserve(column->values.size());
  const bool minus_one_is_missing = flight.format == "nrtrack";
  for (double v : column->values)
    out.push_back(minus_one_is_missing && v < 0 ? std::numeric_limits<double>::quiet_NaN()
                                                : v * flight.compute_column_to_ms);
  return out;
}
}  // namespace

PaperBlock paper_block(const FlightLog& flight) {
  PaperBlock p;
  p.compute_column = flight.compute_column;
  p.compute_ms = metrics::mean_std(compute_column_ms(flight), PaperBlock::kSkippedRows);
  if (!flight.no_reference.empty()) {
    p.why_not = flight.no_reference;
  } else if (flight.format == "ulog") {
    p.why_not = "the paper's rules are those of its own loggers (blimp and quadrotor CSVs), not PX4 logs";
  } else if (flight.vehicle.empty()) {
    p.why_not = "the log does not say which vehicle flew (blimp or quadrotor), so no paper rule applies";
  } else if (flight.vehicle != "blimp" && flight.vehicle != "quadrotor") {
    p.why_not = "the paper analysed blimp and quadrotor logs only";
  } else if (flight.log.rows() == 0) {
    p.why_not = "the log has no data rows";
  } else if (flight.vehicle == "blimp") {
    p.rule = "blimp";
    if (const double rmse = metrics::paper_blimp_rmse(flight.log); std::isfinite(rmse)) p.rmse_blimp = rmse;
    else p.why_not = "no row with a finite state and reference";
  } else if (flight.vehicle == "quadrotor") {
    p.rule = "quadrotor";
    p.quad_rule.lookahead_s = flight.reference_lead_s;
    // The data set's NR utility zeroes yaw on non-yawing references; its NMPC utility does not.
    p.quad_rule.zero_yaw_where_ref_zero = flight.controller == "nr";
    metrics::QuadRule rule = p.quad_rule;
    rule.clip = true;
    p.quad_clipped = metrics::paper_quad_rmse(flight.log, rule);
    rule.clip = false;
    p.quad_with_transients = metrics::paper_quad_rmse(flight.log, rule);
  }
  return p;
}

Report analyse(const FlightLog& flight) {
  Report r;
  if (flight.no_reference.empty()) {
    const runlog::RunLog aligned = aligned_for_tracking(flight);
    std::tie(r.clip_begin_s, r.clip_end_s) = tracked_window(aligned, flight.vehicle);
    r.tracking = metrics::tracking(aligned, r.clip_begin_s, r.clip_end_s);
    r.tracking_rows = aligned.rows();
    r.has_tracking = r.tracking_rows > 0;
  }
  r.compute = metrics::compute(metrics::solve_times_us(flight.log), flight.period_s * 1e6);
  r.paper = paper_block(flight);
  return r;
}

}  // namespace nrtrack::flightlog
