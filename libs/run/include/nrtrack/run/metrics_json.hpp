// SPDX-License-Identifier: BSD-3-Clause
// metrics_json.hpp — the tracking and compute statistics as JSON fields, written the same way by
// `simulate --json` and `replay --json` (docs/simulate.md and docs/replay.md list the keys).
#pragma once

#include "json_writer.hpp"

#include <nrtrack/metrics/metrics.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace nrtrack::cli {

// A figure for a table: five decimals, or scientific where that would print dozens of digits (a
// log's garbage cell of 1e300 m gives an honest 1e298-sized RMSE, not a line of 300 digits).
inline std::string figure_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, std::fabs(v) < 1e7 ? "%.5f" : "%.5e", v);
  return buf;
}

// The fields of metrics::Tracking, into the object currently open.
// NaN figures (computed from nothing) come out as null, with the reason.
inline void write_tracking_fields(JsonWriter& j, const metrics::Tracking& m) {
  j.field("rmse_position_m", m.rmse_position_m)
      .field("rmse_yaw_rad", m.rmse_yaw_rad)
      .field("rmse_combined", m.rmse_combined)
      .field("rmse_position_clipped_m", m.rmse_position_clipped_m)
      .field("max_position_error_m", m.max_position_error_m)
      .field("saturation_fraction", m.saturation_fraction)
      .field("rows", m.rows)
      .field("non_finite_rows", m.non_finite_rows);
  if (!m.why_not.empty()) j.field("reason", m.why_not);
  else if (!m.clipped_why_not.empty()) j.field("clipped_reason", m.clipped_why_not);
}

// The tracking block of the `simulate` and `replay` tables; a figure computed from nothing reads
// "n/a (reason)", never a number.
inline void print_tracking_figures(const metrics::Tracking& m, const std::string& clipped_note,
                                   const std::string& combined_note, const char* rows_word) {
  auto figure = [](const char* label, double v, const char* unit, const std::string& why,
                   const std::string& note) {
    if (std::isnan(v)) std::printf("    %-18s n/a (%s)\n", label, why.c_str());
    else std::printf("    %-18s %10s %-3s%s\n", label, figure_text(v).c_str(), unit, note.c_str());
  };
  figure("position RMSE", m.rmse_position_m, "m", m.why_not, "");
  figure("position RMSE", m.rmse_position_clipped_m, "m",
         m.clipped_why_not.empty() ? m.why_not : m.clipped_why_not, "  (" + clipped_note + ")");
  figure("yaw RMSE", m.rmse_yaw_rad, "rad", m.why_not, "");
  figure("combined RMSE", m.rmse_combined, "", m.why_not, "  (" + combined_note + ")");
  figure("max position error", m.max_position_error_m, "m", m.why_not, "");
  if (std::isnan(m.saturation_fraction)) std::printf("    input saturated    n/a (%s)\n", m.why_not.c_str());
  else std::printf("    input saturated    %9.2f %%   of %s\n", 100.0 * m.saturation_fraction, rows_word);
  if (m.non_finite_rows)
    std::printf("    left out           %zu %s with a non-finite state or reference\n", m.non_finite_rows,
                rows_word);
}

// The fields of metrics::Compute, into the object currently open.
inline void write_compute_fields(JsonWriter& j, const metrics::Compute& c) {
  j.field("samples", c.samples)
      .field("mean_us", c.mean_us)
      .field("std_us", c.std_us)
      .field("median_us", c.median_us)
      .field("p99_us", c.p99_us)
      .field("max_us", c.max_us)
      .field("deadline_misses", c.deadline_misses);
}

}  // namespace nrtrack::cli
