// SPDX-License-Identifier: BSD-3-Clause
// plan_shift.cpp — linear read-out of a node plan at fractional node positions.
#include "plan_shift.hpp"

#include <cmath>

namespace nrtrack::nmpc {

void shift_plan(const double* prev, int n, int nu, double elapsed_s, double h, double* out) {
  double shift = elapsed_s / h;
  if (!(shift > 0)) shift = 0.0;  // first tick after reset, or time went backwards
  if (shift > n) shift = n;       // a long stall: everything is past the end
  // Ticks land on nodes up to rounding (0.04 / 0.04): snap so the shift is exact there.
  if (std::fabs(shift - std::round(shift)) < 1e-9) shift = std::round(shift);
  for (int i = 0; i < n; ++i) {
    const double pos = i + shift;
    const int lo = static_cast<int>(std::floor(pos));
    const double w = pos - lo;
    const int a = lo < n - 1 ? lo : n - 1;
    const int b = lo + 1 < n - 1 ? lo + 1 : n - 1;
    for (int k = 0; k < nu; ++k)
      out[i * nu + k] = (1.0 - w) * prev[a * nu + k] + w * prev[b * nu + k];
  }
}

}  // namespace nrtrack::nmpc
