// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/metrics/paper.hpp — the paper's own analysis of its logs, reproduced exactly, so a
// replay of the published logs prints the published numbers.
//
// Blimp (docs/replay.md#blimp-rmse-rule): one combined RMSE of (x, y, z, psi) over every row, psi unwrapped
// as logged, no clipping; compute time as mean ± sample std of the per-row solve time over all
// rows but the first 4 (the JIT/warm-up rows).
// Quadrotor (docs/replay.md#quadrotor-rmse-rule, the data set's utilities): optionally clip the hover
// segments, pair each reference with the first state at least `lookahead` later, zero the
// logged yaw where the yaw reference is 0 (NR only), weight yaw by 0.18.
#pragma once

#include <nrtrack/runlog/run_log.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace nrtrack::metrics {

struct MeanStd {
  size_t samples = 0;
  double mean = 0, std = 0;  // std: sample standard deviation (n - 1); 0 for fewer than 2
};

// Over values[skip_first..]; non-finite values are left out (and not counted).
MeanStd mean_std(const std::vector<double>& values, size_t skip_first = 0);

// sqrt(mean over all rows of ex^2 + ey^2 + ez^2 + (yaw - yaw_ref)^2), raw yaw difference; rows
// with a non-finite cell left out. NaN (no figure) without a finite row. Throws runlog::LogError on an inconsistent log.
double paper_blimp_rmse(const runlog::RunLog& log);

struct QuadRule {
  double lookahead_s = 0.8;             // 0.8 NR, 3.0 NMPC
  bool clip = true;                     // true: "clipped transients"; false: "with transients"
  bool zero_yaw_where_ref_zero = true;  // the NR utility does, the NMPC one does not
  double yaw_weight = 0.18;
};

struct QuadRmse {
  bool defined = false;  // false: no trajectory segment or no pair; `why` says which
  std::string why;
  double rmse = 0;
  size_t pairs = 0;
  size_t begin_row = 0, end_row = 0;  // the rows used, [begin_row, end_row)
};

// The rule, step by step:
//  1. clip: begin = first row with x_ref != 0 or y_ref != 0, end = the last such row
//     (exclusive, as the utility slices); no clip: rows [0, rows - 1) (the utility's [0:-1]).
//  2. within those rows, pair row i's reference with the state of the first row j (in row
//     order) with t_j >= t_i + lookahead; rows without such j are dropped.
//  3. yaw_state = 0 where yaw_ref == 0 (when zero_yaw_where_ref_zero); both yaws times yaw_weight.
//  4. sqrt(mean over pairs of the summed squared errors of x, y, z, weighted yaw).
QuadRmse paper_quad_rmse(const runlog::RunLog& log, const QuadRule& rule);

// For each row i of [begin, end), the first row j in [begin, end) with t_j >= t_i + lead_s, or
// end when there is none. Exact for any time column (monotonic or not); linear for monotonic.
std::vector<size_t> lookahead_pairs(const std::vector<double>& t, size_t begin, size_t end,
                                    double lead_s);

}  // namespace nrtrack::metrics
