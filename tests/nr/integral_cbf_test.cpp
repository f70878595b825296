// SPDX-License-Identifier: BSD-3-Clause
// The integral CBF: inputs stay in their bounds from the feasible side, the watched bound is
// approached with the spec's discrete ratio, and the originals' one-sided quirks.
#include "integral_cbf.hpp"
#include "newton_flow.hpp"

#include <gtest/gtest.h>

#include <random>

namespace nrtrack::nr {
namespace {

IntegralCbfSettings blimp_bounds(bool both_bounds = false) {
  IntegralCbfSettings s;
  s.upper.resize(4);
  s.upper << 0.035, 0.035, 0.4, 0.001;
  s.lower = -s.upper;
  s.gamma = ChannelVector::Constant(4, 1.0);
  s.switch_value = ChannelVector::Zero(4);
  s.both_bounds = both_bounds;
  return s;
}

IntegralCbfSettings quadrotor_bounds(double thrust_switch) {
  IntegralCbfSettings s;
  s.lower.resize(4);
  s.upper.resize(4);
  s.lower << 0.5, -0.8, -0.8, -0.8;
  s.upper << 27.0, 0.8, 0.8, 0.8;
  s.gamma = ChannelVector::Constant(4, 1.0);
  s.switch_value = ChannelVector::Zero(4);
  s.switch_value(0) = thrust_switch;
  return s;
}

// u += scale dt (phi + v) for random phi; |scale phi dt| stays below half of each range, so
// no single tick can cross from one watched side past the other bound.
void expect_bounds_hold(const IntegralCbfSettings& s, const ChannelVector& scale, double dt,
                        double phi_limit_factor) {
  IntegralCbf cbf(s);
  std::mt19937 g(11);
  ChannelVector u = 0.5 * (s.lower + s.upper), phi(4), v(4);
  int active = 0;
  for (int n = 0; n < 200000; ++n) {
    for (int i = 0; i < 4; ++i) {
      const double half = 0.5 * (s.upper(i) - s.lower(i));
      const double limit = phi_limit_factor * half / (scale(i) * dt);
      phi(i) = std::uniform_real_distribution<double>(-limit, limit)(g);
      if (n % 1000 < 500) phi(i) = std::abs(phi(i)) * (i % 2 ? -1 : 1);  // long pushes
    }
    active += cbf.correct(u.data(), phi, v) ? 1 : 0;
    u += dt * scale.cwiseProduct(phi + v);
    for (int i = 0; i < 4; ++i) {
      ASSERT_GE(u(i), s.lower(i) - 1e-12) << "tick " << n << " input " << i;
      ASSERT_LE(u(i), s.upper(i) + 1e-12) << "tick " << n << " input " << i;
    }
  }
  EXPECT_GT(active, 1000);  // the barrier really was exercised
}

TEST(IntegralCbf, BlimpFormKeepsInputsInBounds) {
  // gamma dt = 0.025 <= 1.
  expect_bounds_hold(blimp_bounds(), ChannelVector::Constant(4, 1.0), 0.025, 0.9);
}

TEST(IntegralCbf, QuadrotorFormKeepsInputsInBounds) {
  // u' = alpha (phi + v): alpha gamma dt = 0.2 and 0.3 <= 1; thrust switch at the midpoint.
  ChannelVector alpha(4);
  alpha << 20, 30, 30, 30;
  expect_bounds_hold(quadrotor_bounds(13.75), alpha, 0.01, 0.9);
}

TEST(IntegralCbf, BothBoundsHoldForAnyDirection) {
  IntegralCbf cbf(blimp_bounds(true));
  std::mt19937 g(5);
  ChannelVector u = ChannelVector::Zero(4), phi(4), v(4);
  const IntegralCbfSettings& s = cbf.settings();
  for (int n = 0; n < 100000; ++n) {
    for (int i = 0; i < 4; ++i) phi(i) = std::uniform_real_distribution<double>(-1e3, 1e3)(g);
    cbf.correct(u.data(), phi, v);
    u += 0.025 * (phi + v);
    for (int i = 0; i < 4; ++i) {
      ASSERT_GE(u(i), s.lower(i) - 1e-12);
      ASSERT_LE(u(i), s.upper(i) + 1e-12);
    }
  }
}

TEST(IntegralCbf, OneSidedRuleLetsALargeOppositePushJumpPastTheFarBound) {
  // docs/original-code.md#blimp-i-cbf-sides: u < 0 watches only the lower bound, so a big positive phi is not limited.
  IntegralCbf cbf(blimp_bounds());
  ChannelVector u(4), phi(4), v(4);
  u << -0.01, 0, 0, 0;
  phi << 10.0, 0, 0, 0;
  EXPECT_FALSE(cbf.correct(u.data(), phi, v));
  EXPECT_GT(u(0) + 0.025 * (phi(0) + v(0)), 0.035);
  // ... which cbf_both_bounds prevents.
  IntegralCbf both(blimp_bounds(true));
  EXPECT_TRUE(both.correct(u.data(), phi, v));
  EXPECT_NEAR(u(0) + 0.025 * (phi(0) + v(0)), -0.01 + 0.025 * (0.035 + 0.01), 1e-15);
}

TEST(IntegralCbf, BlimpFormApproachRatioIsOneMinusGammaDt) {
  const double dt = 0.033;
  IntegralCbf cbf(blimp_bounds());
  ChannelVector u = ChannelVector::Zero(4), phi = ChannelVector::Constant(4, 50.0), v(4);
  for (int n = 0; n < 100; ++n) {
    const ChannelVector gap = cbf.settings().upper - u;
    cbf.correct(u.data(), phi, v);
    u += dt * (phi + v);
    const ChannelVector new_gap = cbf.settings().upper - u;
    for (int i = 0; i < 4; ++i) ASSERT_NEAR(new_gap(i), (1.0 - dt) * gap(i), 1e-15);
  }
}

TEST(IntegralCbf, QuadrotorFormApproachRatioIsOneMinusAlphaGammaDt) {
  // Through the flow, to check that alpha multiplies after the barrier (docs/original-code.md#quadrotor-i-cbf).
  NewtonFlowSettings s;
  s.alpha.resize(4);
  s.alpha << 20, 30, 30, 30;
  s.alpha_on = AlphaOn::kInputs;
  s.dt = 0.01;
  s.output_is_angle.setConstant(4, false);
  s.cbf = quadrotor_bounds(13.75);
  NewtonFlow flow(s);
  Prediction p;
  p.resize(4, 4);
  p.J.setIdentity();  // phi = e = r - 0
  const double r[4] = {1e3, 1e3, 1e3, 1e3};
  double u[4] = {14.7, 0.0, 0.0, 0.0};
  for (int n = 0; n < 50; ++n) {
    double gap[4];
    for (int i = 0; i < 4; ++i) gap[i] = s.cbf->upper(i) - u[i];
    flow.advance(p, r, nullptr, u);
    for (int i = 0; i < 4; ++i)
      ASSERT_NEAR(s.cbf->upper(i) - u[i], (1.0 - s.alpha(i) * 1.0 * s.dt) * gap[i], 1e-12);
  }
}

TEST(IntegralCbf, ThrustFloorActsOnlyWithTheMidpointSwitch) {
  // docs/original-code.md#quadrotor-i-cbf: with the original's switch at 0 thrust is always on the upper side and a
  // strong downward push goes straight through the 0.5 N floor.
  ChannelVector alpha(4);
  alpha << 20, 30, 30, 30;
  for (double thrust_switch : {0.0, 13.75}) {
    IntegralCbf cbf(quadrotor_bounds(thrust_switch));
    ChannelVector u(4), phi(4), v(4);
    u << 14.7, 0, 0, 0;
    phi << -50.0, 0, 0, 0;
    double lowest = u(0);
    for (int n = 0; n < 200; ++n) {
      cbf.correct(u.data(), phi, v);
      u += 0.01 * alpha.cwiseProduct(phi + v);
      lowest = std::min(lowest, u(0));
    }
    if (thrust_switch == 0.0) {
      EXPECT_LT(lowest, 0.0);  // negative thrust: the floor was dead
    } else {
      EXPECT_GE(lowest, 0.5 - 1e-12);
      EXPECT_NEAR(u(0), 0.5, 1e-6);
    }
  }
}

}  // namespace
}  // namespace nrtrack::nr
