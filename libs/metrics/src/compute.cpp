// SPDX-License-Identifier: BSD-3-Clause
// compute.cpp — statistics of controller compute times.
#include <nrtrack/metrics/metrics.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace nrtrack::metrics {

double percentile_nearest_rank(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0.0;
  const double n = static_cast<double>(sorted.size());
  // p * n first, then / 100: exact for integer p and n, where p / 100 * n can land just above an
  // integer and push the rank one too far.
  const double rank = std::ceil(std::clamp(p, 0.0, 100.0) * n / 100.0);
  const size_t index = rank < 1.0 ? 0 : static_cast<size_t>(rank) - 1;
  return sorted[std::min(index, sorted.size() - 1)];
}

Compute compute(std::vector<double> samples_us, double period_us) {
  Compute out;
  out.samples = samples_us.size();
  if (samples_us.empty()) {
    // No step measured: no statistic (NaN, null in JSON), not a zero time.
    out.mean_us = out.std_us = out.median_us = out.p99_us = out.max_us =
        std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  std::sort(samples_us.begin(), samples_us.end());
  const size_t n = samples_us.size();

  double sum = 0;
  for (double v : samples_us) sum += v;
  out.mean_us = sum / static_cast<double>(n);
  // Two-pass variance: exact enough for microsecond samples, no cancellation.
  double sq = 0;
  for (double v : samples_us) sq += (v - out.mean_us) * (v - out.mean_us);
  out.std_us = n > 1 ? std::sqrt(sq / static_cast<double>(n - 1)) : std::numeric_limits<double>::quiet_NaN();
  out.median_us = n % 2 ? samples_us[n / 2] : 0.5 * (samples_us[n / 2 - 1] + samples_us[n / 2]);
  out.p99_us = percentile_nearest_rank(samples_us, 99.0);
  out.max_us = samples_us.back();
  if (period_us > 0)
    out.deadline_misses = static_cast<size_t>(
        std::count_if(samples_us.begin(), samples_us.end(), [&](double v) { return v > period_us; }));
  return out;
}

std::vector<double> solve_times_us(const runlog::RunLog& log) {
  std::vector<double> out;
  out.reserve(log.solve_ns.size());
  for (int64_t ns : log.solve_ns)
    if (ns >= 0) out.push_back(static_cast<double>(ns) * 1e-3);
  return out;
}

}  // namespace nrtrack::metrics
