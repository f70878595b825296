// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/metrics/metrics.hpp — tracking and compute statistics shared by `simulate`, `bench`
// and `replay`, so every number a user sees is computed one way.
#pragma once

#include <nrtrack/runlog/run_log.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace nrtrack::metrics {

// A figure computed from nothing (no rows, an empty clip window, a diverged run) is NaN, never 0:
// JSON writes it as null and tables as "n/a" with the reason below.
struct Tracking {
  double rmse_position_m = 0;          // sqrt(mean |p - p_ref|^2) over all rows
  double rmse_yaw_rad = 0;             // sqrt(mean wrap(yaw - yaw_ref)^2)
  double rmse_combined = 0;            // the paper's blimp figure: sqrt(mean(ex^2+ey^2+ez^2+eyaw^2))
  double rmse_position_clipped_m = 0;  // as rmse_position_m over rows with t in [clip_begin, clip_end]
  double max_position_error_m = 0;
  double saturation_fraction = 0;      // rows with any input at/beyond its limit
  size_t rows = 0;                     // rows the figures are over (finite state and reference)
  size_t clipped_rows = 0;             // of those, rows in the clip window
  size_t non_finite_rows = 0;          // rows left out of every figure: a NaN/inf cell
  std::string why_not;                 // why the figures are NaN ("" when they are not)
  std::string clipped_why_not;         // why rmse_position_clipped_m is NaN
};

// clip_begin/clip_end: the tracked segment without hover cushions (Trajectory::track_begin/end).
// A figure over no rows (empty log, nothing in the clip window) is NaN with the reason; rows with
// a non-finite cell are left out of all figures and counted. Throws runlog::LogError when the
// log's blocks disagree in size or output_state does not name 4 states.
Tracking tracking(const runlog::RunLog& log, double clip_begin, double clip_end);

// Every figure NaN with `why` (e.g. a diverged run: its partial figures are no result).
void mark_undefined(Tracking& t, const std::string& why);

// angle wrapped to (-pi, pi].
double wrap_angle(double angle_rad);

// True when some input of row r is at or beyond its limit: u <= lo + 1e-9*max(1,|lo|) or
// u >= hi - 1e-9*max(1,|hi|). Infinite limits never count.
bool row_saturated(const runlog::RunLog& log, size_t row);

struct Compute {
  size_t samples = 0;
  double mean_us = 0, std_us = 0, median_us = 0, p99_us = 0, max_us = 0;
  size_t deadline_misses = 0;
};

// Statistics of controller compute times in microseconds; a sample over period_us counts as a
// deadline miss (period_us <= 0: none counted). std is the sample standard deviation.
// median is the usual one (mean of the two middle values for an even count); p99 is by nearest
// rank on the sorted samples. No samples: the statistics are NaN (std also for one sample).
Compute compute(std::vector<double> samples_us, double period_us);

// Nearest-rank percentile of sorted values: sorted[ceil(p/100 * n) - 1], p in [0, 100]
// (p = 0 gives the minimum). Empty input: 0.
double percentile_nearest_rank(const std::vector<double>& sorted, double p);

// The solve_ns column in microseconds, rows where the controller ran (solve_ns >= 0) only.
std::vector<double> solve_times_us(const runlog::RunLog& log);

}  // namespace nrtrack::metrics
