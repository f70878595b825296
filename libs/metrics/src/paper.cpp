// SPDX-License-Identifier: BSD-3-Clause
// paper.cpp — the paper's blimp and quadrotor analyses (see paper.hpp for the rules).
#include <nrtrack/metrics/paper.hpp>
#include <nrtrack/metrics/root_mean_square.hpp>

#include <cmath>
#include <limits>

namespace nrtrack::metrics {

MeanStd mean_std(const std::vector<double>& values, size_t skip_first) {
  MeanStd out;
  double sum = 0;
  for (size_t i = skip_first; i < values.size(); ++i)
    if (std::isfinite(values[i])) {
      sum += values[i];
      ++out.samples;
    }
  if (out.samples == 0) return out;
  out.mean = sum / static_cast<double>(out.samples);
  double sq = 0;
  for (size_t i = skip_first; i < values.size(); ++i)
    if (std::isfinite(values[i])) sq += (values[i] - out.mean) * (values[i] - out.mean);
  out.std = out.samples > 1 ? std::sqrt(sq / static_cast<double>(out.samples - 1)) : 0.0;
  return out;
}

namespace {
void check_outputs(const runlog::RunLog& log) {
  runlog::check_shape(log);
  if (log.output_state.size() != 4)
    throw runlog::LogError("run log: output_state must name 4 states (x, y, z, yaw)");
}
}  // namespace

double paper_blimp_rmse(const runlog::RunLog& log) {
  check_outputs(log);
  const size_t nx = log.state_names.size(), rows = log.rows();
  RootMeanSquare rms;
  for (size_t r = 0; r < rows; ++r) {
    const double* x = &log.x[r * nx];
    const double* ref = &log.ref[r * 4];
    double e[4];
    for (int k = 0; k < 4; ++k) e[k] = x[log.output_state[k]] - ref[k];
    // A row with a NaN or infinite cell is left out, as the metrics block leaves it out.
    if (!std::isfinite(e[0]) || !std::isfinite(e[1]) || !std::isfinite(e[2]) || !std::isfinite(e[3])) continue;
    for (double v : e) rms.add(v);
    rms.next_sample();
  }
  return rms.value();  // NaN (no figure) without a finite row
}

std::vector<size_t> lookahead_pairs(const std::vector<double>& t, size_t begin, size_t end,
                                    double lead_s) {
  std::vector<size_t> out;
  if (end <= begin) return out;
  out.reserve(end - begin);
  bool monotonic = true;
  for (size_t i = begin + 1; i < end; ++i)
    if (!(t[i - 1] <= t[i])) monotonic = false;
  if (monotonic) {
    // The target t_i + lead only grows with i, so the answer only moves forward.
    size_t j = begin;
    for (size_t i = begin; i < end; ++i) {
      while (j < end && !(t[j] >= t[i] + lead_s)) ++j;
      out.push_back(j);
    }
    return out;
  }
  for (size_t i = begin; i < end; ++i) {
    size_t j = begin;
    while (j < end && !(t[j] >= t[i] + lead_s)) ++j;
    out.push_back(j);
  }
  return out;
}

QuadRmse paper_quad_rmse(const runlog::RunLog& log, const QuadRule& rule) {
  check_outputs(log);
  QuadRmse out;
  const size_t rows = log.rows(), nx = log.state_names.size();
  if (rows < 2) {
    out.why = "fewer than 2 rows";
    return out;
  }
  size_t begin = 0, end = rows - 1;
  if (rule.clip) {
    bool found = false;
    for (size_t r = 0; r < rows; ++r) {
      if (log.ref[r * 4] != 0.0 || log.ref[r * 4 + 1] != 0.0) {
        if (!found) begin = r;
        end = r;
        found = true;
      }
    }
    if (!found) {
      out.why = "no trajectory segment: x_ref = y_ref = 0 on every row (a pure hover log)";
      return out;
    }
  }
  out.begin_row = begin;
  out.end_row = end;
  const std::vector<size_t> pair = lookahead_pairs(log.t, begin, end, rule.lookahead_s);
  const int ix = log.output_state[0], iy = log.output_state[1], iz = log.output_state[2],
            iyaw = log.output_state[3];
  RootMeanSquare rms;
  size_t non_finite = 0;
  for (size_t k = 0; k < pair.size(); ++k) {
    const size_t i = begin + k, j = pair[k];
    if (j >= end) continue;
    const double* x = &log.x[j * nx];
    const double* ref = &log.ref[i * 4];
    const double yaw = rule.zero_yaw_where_ref_zero && ref[3] == 0.0 ? 0.0 : x[iyaw];
    const double ex = x[ix] - ref[0], ey = x[iy] - ref[1], ez = x[iz] - ref[2];
    const double eyaw = rule.yaw_weight * yaw - rule.yaw_weight * ref[3];
    if (!std::isfinite(ex) || !std::isfinite(ey) || !std::isfinite(ez) || !std::isfinite(eyaw)) {
      ++non_finite;  // left out, as the metrics block leaves such a row out
      continue;
    }
    for (double e : {ex, ey, ez, eyaw}) rms.add(e);
    rms.next_sample();
    ++out.pairs;
  }
  if (out.pairs == 0) {
    out.why = non_finite ? "no pair with a finite state and reference"
                         : "no state lies " + std::to_string(rule.lookahead_s) + " s after any reference";
    return out;
  }
  out.rmse = rms.value();
  out.defined = true;
  return out;
}

}  // namespace nrtrack::metrics
