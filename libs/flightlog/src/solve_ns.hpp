// SPDX-License-Identifier: BSD-3-Clause
// solve_ns.hpp — a logged compute time as RunLog::solve_ns (integer ns, -1 = did not run).
#pragma once

#include <cmath>
#include <cstdint>

namespace nrtrack::flightlog {

// `value` in the file's unit times `to_ns`; NaN, negative or absurd values become -1 (no
// measurement) rather than undefined integer conversions.
inline int64_t solve_ns_from(double value, double to_ns) {
  const double ns = value * to_ns;
  if (!std::isfinite(ns) || ns < 0 || ns > 9.0e18) return -1;
  return static_cast<int64_t>(std::llround(ns));
}

}  // namespace nrtrack::flightlog
