// SPDX-License-Identifier: BSD-3-Clause
// figure_data.cpp — columns, paired tracking errors, compute times and input units.
#include "figure_data.hpp"

#include <nrtrack/metrics/metrics.hpp>
#include <nrtrack/metrics/paper.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace nrtrack::plot {

std::string metadata(const runlog::RunLog& log, const char* key) {
  const auto it = log.metadata.find(key);
  return it == log.metadata.end() ? "" : it->second;
}

std::string input_unit(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (n == "throttle") return "normalised";
  if (n.rfind("tau", 0) == 0 || n == "mz" || n == "torque") return "N\u00b7m";
  if (n == "fx" || n == "fy" || n == "fz" || n == "thrust" || n == "f") return "N";
  if (n.find("rate") != std::string::npos || n == "p" || n == "q" || n == "r") return "rad/s";
  return "";
}

std::string with_unit(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + " [" + unit + "]";
}

std::string number_text(double v, const char* format) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::vector<double> state_column(const runlog::RunLog& log, int state, double sign) {
  const size_t rows = log.rows(), nx = log.state_names.size();
  std::vector<double> v(rows);
  for (size_t r = 0; r < rows; ++r) v[r] = sign * log.x[r * nx + static_cast<size_t>(state)];
  return v;
}

std::vector<double> reference_column(const runlog::RunLog& log, int k, double sign) {
  const size_t rows = log.rows();
  std::vector<double> v(rows);
  for (size_t r = 0; r < rows; ++r) v[r] = sign * log.ref[r * 4 + static_cast<size_t>(k)];
  return v;
}

TrackingErrors tracking_errors(const runlog::RunLog& log, double lead_s) {
  TrackingErrors e;
  if (log.output_state.size() != 4) return e;
  const size_t rows = log.rows(), nx = log.state_names.size();
  const std::vector<size_t> pair = lead_s > 0 ? metrics::lookahead_pairs(log.t, 0, rows, lead_s)
                                              : std::vector<size_t>();
  const auto state = [&](size_t row, int k) {
    return log.x[row * nx + static_cast<size_t>(log.output_state[static_cast<size_t>(k)])];
  };
  e.t.reserve(rows);
  e.position.reserve(rows);
  e.yaw.reserve(rows);
  for (size_t i = 0; i < rows; ++i) {
    const size_t j = lead_s > 0 ? pair[i] : i;
    if (j >= rows) continue;
    double sum = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = state(j, k) - log.ref[i * 4 + static_cast<size_t>(k)];
      sum += d * d;
    }
    const double dyaw = state(j, 3) - log.ref[i * 4 + 3];
    e.t.push_back(log.t[j]);
    e.position.push_back(std::sqrt(sum));
    e.yaw.push_back(std::isfinite(dyaw) ? metrics::wrap_angle(dyaw) : dyaw);
  }
  return e;
}

void compute_ms(const runlog::RunLog& log, std::vector<double>& t, std::vector<double>& ms) {
  t.clear();
  ms.clear();
  for (size_t r = 0; r < log.rows(); ++r)
    if (log.solve_ns[r] >= 0) {
      t.push_back(log.t[r]);
      ms.push_back(static_cast<double>(log.solve_ns[r]) * 1e-6);
    }
}

}  // namespace nrtrack::plot
