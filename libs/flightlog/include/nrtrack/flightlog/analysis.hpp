// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/flightlog/analysis.hpp — the numbers `replay` reports for a FlightLog: the `metrics`
// and `compute` blocks of `simulate`, and the `paper` block that redoes the paper's analysis.
#pragma once

#include <nrtrack/flightlog/flight_log.hpp>
#include <nrtrack/metrics/metrics.hpp>
#include <nrtrack/metrics/paper.hpp>

#include <optional>
#include <string>

namespace nrtrack::flightlog {

struct PaperBlock {
  // "blimp" (docs/replay.md#blimp-rmse-rule), "quadrotor" (docs/replay.md#quadrotor-rmse-rule) or "" when no rule applies
  // (unknown vehicle, no reference, a PX4 log), with the reason in `why_not`.
  std::string rule;
  std::string why_not;
  std::optional<double> rmse_blimp;
  std::optional<metrics::QuadRmse> quad_clipped, quad_with_transients;
  metrics::QuadRule quad_rule;  // the parameters used (clip is per figure)
  // Mean ± sample std of the producer's compute column, in ms, over all rows but the first 4.
  std::string compute_column;
  metrics::MeanStd compute_ms;
  static constexpr size_t kSkippedRows = 4;
};

struct Report {
  // False when the log has no reference (FlightLog::no_reference) or no row with one.
  bool has_tracking = false;
  metrics::Tracking tracking;
  double clip_begin_s = 0, clip_end_s = 0;  // the window of rmse_position_clipped_m
  size_t tracking_rows = 0;                 // rows (or reference/state pairs) compared
  metrics::Compute compute;
  PaperBlock paper;
};

// The log as the tracking metrics must see it: each row's state next to the reference for the
// same instant. For logs whose reference leads the state (reference_lead_s > 0, the quadrotor
// loggers), reference row i is paired with the first state at least the lead later, the
// pairing the paper uses. Rows without a reference (NaN, e.g. a PX4 log before its first
// setpoint) are left out.
runlog::RunLog aligned_for_tracking(const FlightLog& flight);

// The part of the run the "clipped" figures use: for quadrotor logs from the first to the last
// row whose reference leaves the hover point (x_ref or y_ref != 0, docs/replay.md#quadrotor-rmse-rule); otherwise
// the whole log.
std::pair<double, double> tracked_window(const runlog::RunLog& aligned, const std::string& vehicle);

PaperBlock paper_block(const FlightLog& flight);

Report analyse(const FlightLog& flight);

}  // namespace nrtrack::flightlog
