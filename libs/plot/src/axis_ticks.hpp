// SPDX-License-Identifier: BSD-3-Clause
// axis_ticks.hpp — "nice" axis ranges and tick labels (1, 2, 5 times a power of ten).
#pragma once

#include <string>
#include <vector>

namespace nrtrack::plot {

struct AxisScale {
  double lo = 0, hi = 1;      // the drawn range, widened to whole ticks
  double step = 0.2;
  std::vector<double> ticks;  // within [lo, hi]
};

// A range covering [data_lo, data_hi] with about `target` ticks. A degenerate or non-finite
// range still gives a usable axis.
AxisScale nice_scale(double data_lo, double data_hi, int target = 5);

// A tick value printed with as many decimals as the step needs ("0.25", "-1.5", "1e-05"),
// with a true minus sign.
std::string tick_label(double value, double step);

}  // namespace nrtrack::plot
