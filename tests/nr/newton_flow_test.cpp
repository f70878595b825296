// SPDX-License-Identifier: BSD-3-Clause
// The Newton-Raphson flow on a memoryless plant y = g(u): with J = dg/du exact, the output error
// obeys e' = -alpha e, so V = |r - g(u)|^2 / 2 decays like exp(-2 alpha t).
#include "newton_flow.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace nrtrack::nr {
namespace {

// g(u) = A u + 0.1 sin(u): smooth, nonlinear, invertible near the origin.
struct MemorylessPlant {
  ChannelMatrix A;
  MemorylessPlant() {
    A.resize(4, 4);
    A << 2.0, 0.3, -0.2, 0.1,  //
        -0.1, 1.5, 0.4, 0.0,   //
        0.2, -0.3, 3.0, 0.5,   //
        0.0, 0.1, -0.4, 1.2;
  }
  void predict(const double* u, Prediction& p) const {
    const Eigen::Map<const Eigen::Vector4d> uu(u);
    p.y = A * uu + 0.1 * uu.array().sin().matrix();
    p.J = A;
    p.J.diagonal() += 0.1 * uu.array().cos().matrix();
    p.rate.setZero(4);
  }
};

NewtonFlowSettings flow_settings(AlphaOn on, const ChannelVector& alpha, double dt) {
  NewtonFlowSettings s;
  s.alpha = alpha;
  s.alpha_on = on;
  s.dt = dt;
  s.output_is_angle.setConstant(4, false);
  return s;
}

double lyapunov(const Prediction& p, const double* r) {
  double v = 0.0;
  for (int i = 0; i < 4; ++i) v += 0.5 * (r[i] - p.y(i)) * (r[i] - p.y(i));
  return v;
}

void expect_exponential_decay(AlphaOn on) {
  const double alpha = 2.0, dt = 1e-4;
  NewtonFlow flow(flow_settings(on, ChannelVector::Constant(4, alpha), dt));
  MemorylessPlant plant;
  const double r[4] = {0.5, -0.3, 0.8, 0.2};
  double u[4] = {0.0, 0.0, 0.0, 0.0};
  Prediction p;
  p.resize(4, 4);
  plant.predict(u, p);
  const double v0 = lyapunov(p, r);
  for (int n = 1; n <= 20000; ++n) {  // 2 s
    flow.advance(p, r, nullptr, u);
    plant.predict(u, p);
    if (n % 2000 == 0) {
      const double t = n * dt;
      // Forward Euler of e' = -alpha e contracts by (1 - alpha dt) per step: log V deviates
      // from -2 alpha t by about alpha^2 dt t, 8e-4 at the end.
      EXPECT_NEAR(std::log(lyapunov(p, r) / v0), -2.0 * alpha * t, 2e-3) << "t = " << t;
    }
  }
}

TEST(NewtonFlow, MemorylessPlantDecaysExponentiallyAlphaOnOutputs) {
  expect_exponential_decay(AlphaOn::kOutputs);
}

TEST(NewtonFlow, MemorylessPlantDecaysExponentiallyAlphaOnInputs) {
  expect_exponential_decay(AlphaOn::kInputs);
}

TEST(NewtonFlow, EachOutputDecaysAtItsOwnAlpha) {
  ChannelVector alpha(4);
  alpha << 1.0, 2.0, 3.0, 4.0;
  const double dt = 1e-4;
  NewtonFlow flow(flow_settings(AlphaOn::kOutputs, alpha, dt));
  MemorylessPlant plant;
  const double r[4] = {0.5, -0.3, 0.8, 0.2};
  double u[4] = {};
  Prediction p;
  p.resize(4, 4);
  plant.predict(u, p);
  double e0[4];
  for (int i = 0; i < 4; ++i) e0[i] = r[i] - p.y(i);
  for (int n = 0; n < 10000; ++n) {  // 1 s
    flow.advance(p, r, nullptr, u);
    plant.predict(u, p);
  }
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(std::log((r[i] - p.y(i)) / e0[i]), -alpha(i), 5e-3) << i;
}

TEST(NewtonFlow, RateTermTracksAMovingReferenceWithoutLag) {
  // y = g(u) with r moving at constant speed: edot = rdot - 0 feeds the motion forward, so the
  // error still decays to zero instead of settling at the ramp lag rdot / alpha.
  const double alpha = 5.0, dt = 1e-4;
  NewtonFlowSettings s = flow_settings(AlphaOn::kOutputs, ChannelVector::Constant(4, alpha), dt);
  s.rate_term = true;
  NewtonFlow flow(s);
  MemorylessPlant plant;
  const double speed[4] = {0.1, -0.2, 0.05, 0.3};
  double u[4] = {}, r[4];
  Prediction p;
  p.resize(4, 4);
  for (int n = 0; n < 30000; ++n) {  // 3 s
    for (int i = 0; i < 4; ++i) r[i] = 0.2 + speed[i] * n * dt;
    plant.predict(u, p);
    flow.advance(p, r, speed, u);
  }
  plant.predict(u, p);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r[i], p.y(i), 1e-4) << i;
}

TEST(NewtonFlow, YawErrorTakesTheShortWayRound) {
  NewtonFlowSettings s = flow_settings(AlphaOn::kOutputs, ChannelVector::Constant(4, 1.0), 0.01);
  s.output_is_angle << false, false, false, true;
  NewtonFlow flow(s);
  Prediction p;
  p.resize(4, 4);
  p.J.setIdentity();
  p.y << 0, 0, 0, 3.0;
  const double r[4] = {0, 0, 0, -3.0};  // 6 rad apart, 2 pi - 6 = 0.283 the other way
  double u[4] = {};
  flow.advance(p, r, nullptr, u);
  EXPECT_NEAR(flow.error()(3), 2.0 * std::numbers::pi - 6.0, 1e-12);
}

TEST(WrapAngle, MapsToHalfOpenInterval) {
  const double pi = std::numbers::pi;
  EXPECT_DOUBLE_EQ(wrap_angle(pi), pi);
  EXPECT_DOUBLE_EQ(wrap_angle(-pi), pi);
  EXPECT_NEAR(wrap_angle(3 * pi + 0.1), -pi + 0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(-0.5), -0.5, 1e-15);
  EXPECT_NEAR(wrap_angle(20.0), 20.0 - 6 * pi, 1e-12);
}

}  // namespace
}  // namespace nrtrack::nr
