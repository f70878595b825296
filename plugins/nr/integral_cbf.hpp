// SPDX-License-Identifier: BSD-3-Clause
// integral_cbf.hpp — the integral control barrier function that keeps each input in [lo, hi]:
// the C core's barrier (core/nr_core.c) for C++ callers (paper eq. (21); the originals: docs/original-code.md#blimp-nr-tick step 9,
// docs/original-code.md#quadrotor-i-cbf).
//
// The NR flow proposes a rate phi for input u. With the barrier h = hi - u (or u - lo), the rule
// asks for h' >= -gamma h, i.e. u' <= gamma (hi - u) (or u' >= gamma (lo - u)), and corrects phi
// by the smallest v that satisfies it:
//   u >= switch:  v = min(0, gamma (hi - u) - phi)   (only the upper bound is watched)
//   u <  switch:  v = max(0, gamma (lo - u) - phi)   (only the lower bound is watched)
// Only one bound is watched at a time, as in the originals, so a large phi of the opposite sign
// can carry u past the far bound in a single tick (docs/original-code.md#blimp-i-cbf-sides); `both_bounds` watches both
// and never lets that happen (u' is clamped to [gamma (lo - u), gamma (hi - u)]).
// From inside the bounds and with gamma dt <= 1 the watched bound is approached geometrically:
// hi - u+ = (1 - gamma dt)(hi - u) when the barrier is active.
#pragma once

#include "prediction.hpp"

namespace nrtrack::nr {

struct IntegralCbfSettings {
  ChannelVector lower, upper;  // bounds per input, input units
  ChannelVector gamma;         // barrier gain per input, 1/s
  ChannelVector switch_value;  // side selector per input, input units
  bool both_bounds = false;
};

class IntegralCbf {
 public:
  explicit IntegralCbf(const IntegralCbfSettings& settings) : s_(settings) {}

  // v for the current inputs u and proposed rates phi (nu each). Returns true if any channel
  // was corrected.
  bool correct(const double* u, const ChannelVector& phi, ChannelVector& v) const;

  const IntegralCbfSettings& settings() const { return s_; }

 private:
  IntegralCbfSettings s_;
};

}  // namespace nrtrack::nr
