// SPDX-License-Identifier: BSD-3-Clause
// four_output_log.hpp — the layout the metrics tests build their logs on: states x, y, z, yaw
// (the tracked outputs themselves) and one input limited to [-1, 1], no rows yet.
#pragma once

#include <nrtrack/runlog/run_log.hpp>

namespace nrtrack::metrics::testing {

inline runlog::RunLog four_output_log() {
  runlog::RunLog log;
  log.state_names = {"x", "y", "z", "yaw"};
  log.input_names = {"u"};
  log.output_state = {0, 1, 2, 3};
  log.input_lo = {-1};
  log.input_hi = {1};
  return log;
}

}  // namespace nrtrack::metrics::testing
