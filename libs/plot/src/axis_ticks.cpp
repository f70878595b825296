// SPDX-License-Identifier: BSD-3-Clause
// axis_ticks.cpp — nice_scale and tick_label.
#include "axis_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nrtrack::plot {

namespace {
double nice_step(double raw) {
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / power;
  // Nearest nice step (not the next larger): the tick count stays close to the target.
  const double nice = fraction < 1.5 ? 1.0 : fraction < 2.25 ? 2.0 : fraction < 3.5 ? 2.5
                    : fraction < 7.5 ? 5.0 : 10.0;
  return nice * power;
}
}  // namespace

AxisScale nice_scale(double lo, double hi, int target) {
  AxisScale s;
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = 0;
    hi = 1;
  }
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo < 1e-12 * std::max(1.0, std::fabs(hi))) {
    // A constant signal: centre it in a small band instead of dividing by zero.
    const double pad = std::max(std::fabs(lo) * 0.1, 1e-3);
    lo -= pad;
    hi += pad;
  }
  s.step = nice_step((hi - lo) / std::max(target, 2));
  s.lo = std::floor(lo / s.step + 1e-9) * s.step;
  s.hi = std::ceil(hi / s.step - 1e-9) * s.step;
  const int n = static_cast<int>(std::llround((s.hi - s.lo) / s.step));
  for (int i = 0; i <= n && i <= 50; ++i) {
    double v = s.lo + i * s.step;
    if (std::fabs(v) < s.step * 1e-9) v = 0.0;  // no "-0" or "1e-17" labels
    s.ticks.push_back(v);
  }
  return s;
}

std::string tick_label(double value, double step) {
  char buf[48];
  const double mag = std::max(std::fabs(value), step);
  if (mag >= 1e6 || step < 1e-5) {
    std::snprintf(buf, sizeof buf, "%.3g", value);
  } else {
    int decimals = 0;
    while (decimals < 8) {
      const double scaled = step * std::pow(10.0, decimals);
      if (std::fabs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
      ++decimals;
    }
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  }
  std::string out = buf;
  if (!out.empty() && out[0] == '-') out.replace(0, 1, "\u2212");
  return out;
}

}  // namespace nrtrack::plot
