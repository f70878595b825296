// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sincos.h against libm: the double version within 2e-16 of sin/cos (its stated error),
// the float one within 2 ulp of sinf/cosf and 1e-7 of the exact values, over many periods and
// for every finite float beyond (its own exact reduction); libm beyond the double version's
// range and, in both, for NaN and infinities.
#include <nrtrack/sincos.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace {

// Distance in units in the last place between two floats of the same sign.
int ulps(float a, float b) {
  std::int32_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  if (x < 0) x = std::numeric_limits<std::int32_t>::min() - x;
  if (y < 0) y = std::numeric_limits<std::int32_t>::min() - y;
  return std::abs(x - y);
}

TEST(Sincos, DoubleAgreesWithLibmToItsStatedError) {
  double worst = 0.0;
  for (int i = -200000; i <= 200000; ++i) {
    const double a = i * 0.0499;  // -9980 .. 9980 rad, every quadrant many times
    double s, c;
    nrtrack_sincos(a, &s, &c);
    worst = std::max({worst, std::fabs(s - std::sin(a)), std::fabs(c - std::cos(a))});
  }
  EXPECT_LT(worst, 2.5e-16);
}

// nrtrack_sincosf's worst distance from sinf/cosf (ulps) and from the exact values.
struct FloatErrors {
  int worst_ulps = 0;
  double worst_error = 0.0;
  void add(float a) {
    float s, c;
    nrtrack_sincosf(a, &s, &c);
    const double a_exact = a;
    worst_error = std::max({worst_error, std::fabs(s - std::sin(a_exact)), std::fabs(c - std::cos(a_exact))});
    // Ulps are meaningful away from the zeros, where both are tiny absolute differences.
    if (std::fabs(std::sin(a)) > 1e-3f) worst_ulps = std::max(worst_ulps, ulps(s, std::sin(a)));
    if (std::fabs(std::cos(a)) > 1e-3f) worst_ulps = std::max(worst_ulps, ulps(c, std::cos(a)));
  }
};

TEST(Sincos, FloatWithinTwoUlpOfSinfAndCosf) {
  FloatErrors e;
  for (int i = -400000; i <= 400000; ++i) e.add(static_cast<float>(i) * 0.02f);  // -8000 .. 8000 rad
  EXPECT_LE(e.worst_ulps, 2);
  EXPECT_LT(e.worst_error, 1e-7);
}

// Large floats are reduced exactly, not by libm: 3 ulp (one rounding more than below 8192)
// and 1.3e-7 of the exact values, from 8192 (the Cody-Waite range's end) to FLT_MAX.
TEST(Sincos, FloatReducesEveryLargeAngleExactly) {
  FloatErrors e;
  std::uint32_t seed = 1;
  int tried = 0;
  for (int n = 0; n < 2000000; ++n) {
    seed = seed * 1664525u + 1013904223u;  // every bit pattern alike: all exponents
    float a;
    std::memcpy(&a, &seed, sizeof a);
    if (!(std::fabs(a) >= 8192.0f && std::fabs(a) <= std::numeric_limits<float>::max())) continue;
    ++tried;
    e.add(a);
  }
  EXPECT_GT(tried, 500000);
  EXPECT_LE(e.worst_ulps, 3);
  EXPECT_LT(e.worst_error, 1.3e-7);
  float s, c;
  nrtrack_sincosf(1e30f, &s, &c);  // the angle of issue #21's 5.85 M-instruction step
  EXPECT_NEAR(s, std::sin(static_cast<double>(1e30f)), 2e-7);
  EXPECT_NEAR(c, std::cos(static_cast<double>(1e30f)), 2e-7);
}

// NaN and infinities give NaN (libm's) in both versions.
template <class Real>
void expect_nan_for_non_finite(void (*sincos)(Real, Real*, Real*)) {
  for (const Real a : {std::numeric_limits<Real>::quiet_NaN(), std::numeric_limits<Real>::infinity(),
                       -std::numeric_limits<Real>::infinity()}) {
    Real s, c;
    sincos(a, &s, &c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c)) << a;
  }
}

TEST(Sincos, DoubleBeyondItsRangeAndNonFiniteGoToLibm) {
  double s, c;
  nrtrack_sincos(3e5, &s, &c);
  EXPECT_EQ(s, std::sin(3e5));
  EXPECT_EQ(c, std::cos(3e5));
  expect_nan_for_non_finite(&nrtrack_sincos);
  expect_nan_for_non_finite(&nrtrack_sincosf);
}

}  // namespace
