// metrics_json.hpp — the tracking and compute statistics as JSON fields, written the same way by
// `simulate --json` and `replay --json` (docs/simulate.md and docs/replay.md list the keys).
#pragma once

#include "json_writer.hpp"

#include <nrtrack/metrics/metrics.hpp>

namespace nrtrack::cli {

// The fields of metrics::Tracking, into the object currently open.
inline void write_tracking_fields(JsonWriter& j, const metrics::Tracking& m) {
  j.field("rmse_position_m", m.rmse_position_m)
      .field("rmse_yaw_rad", m.rmse_yaw_rad)
      .field("rmse_combined", m.rmse_combined)
      .field("rmse_position_clipped_m", m.rmse_position_clipped_m)
      .field("max_position_error_m", m.max_position_error_m)
      .field("saturation_fraction", m.saturation_fraction);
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
