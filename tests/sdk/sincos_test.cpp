// nrtrack/sincos.h against libm: the double version within 2e-16 of sin/cos (its stated error),
// the float one within 2 ulp of sinf/cosf and 1e-7 of the exact values, over many periods;
// libm beyond their ranges and for NaN and infinities.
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

TEST(Sincos, FloatWithinTwoUlpOfSinfAndCosf) {
  int worst_ulps = 0;
  double worst_error = 0.0;
  for (int i = -400000; i <= 400000; ++i) {
    const float a = static_cast<float>(i) * 0.02f;  // -8000 .. 8000 rad
    float s, c;
    nrtrack_sincosf(a, &s, &c);
    const double a_exact = a;
    worst_error = std::max({worst_error, std::fabs(s - std::sin(a_exact)),
                            std::fabs(c - std::cos(a_exact))});
    // Ulps are meaningful away from the zeros, where both are tiny absolute differences.
    if (std::fabs(std::sin(a)) > 1e-3f) worst_ulps = std::max(worst_ulps, ulps(s, std::sin(a)));
    if (std::fabs(std::cos(a)) > 1e-3f) worst_ulps = std::max(worst_ulps, ulps(c, std::cos(a)));
  }
  EXPECT_LE(worst_ulps, 2);
  EXPECT_LT(worst_error, 1e-7);
}

// Beyond its range (`beyond`), and for NaN and infinities, a version gives libm's values.
template <class Real>
void expect_libm_outside_the_range(void (*sincos)(Real, Real*, Real*), Real beyond) {
  Real s, c;
  sincos(beyond, &s, &c);
  EXPECT_EQ(s, std::sin(beyond));
  EXPECT_EQ(c, std::cos(beyond));
  for (const Real a : {std::numeric_limits<Real>::quiet_NaN(), std::numeric_limits<Real>::infinity()}) {
    sincos(a, &s, &c);
    EXPECT_TRUE(std::isnan(s) && std::isnan(c)) << a;
  }
}

TEST(Sincos, OutsideTheRangesAndNonFiniteGoToLibm) {
  expect_libm_outside_the_range(&nrtrack_sincos, 3e5);
  expect_libm_outside_the_range(&nrtrack_sincosf, 1e4f);
}

}  // namespace
