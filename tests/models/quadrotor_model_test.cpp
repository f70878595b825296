// SPDX-License-Identifier: BSD-3-Clause
// Quadrotor model against docs/models.md#quadrotor-model.
#include <quadrotor_model.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using nrtrack::vehicles::QuadrotorModel;
using nrtrack::vehicles::QuadrotorParams;

TEST(QuadrotorModel, HoverIsEquilibrium) {
  for (double mass : {1.5, 1.75}) {
    const QuadrotorModel m(QuadrotorParams{mass, 9.806});
    double y[4] = {0, 0, -0.6, 0.4}, x[9], u[4], xd[9];
    m.equilibrium(y, x, u);
    EXPECT_NEAR(u[0], mass * 9.806, 1e-12);
    m.f(x, u, xd);
    for (double v : xd) EXPECT_NEAR(v, 0.0, 1e-12);
  }
}

TEST(QuadrotorModel, MatchesTheEquationsAtAGeneralPoint) {
  const QuadrotorModel m;  // 1.5 kg, 9.806
  const double phi = 0.05, th = -0.04, psi = 0.3, F = 15.5;
  double x[9] = {0.1, -0.2, -0.7, 0.3, -0.1, 0.05, phi, th, psi}, u[4] = {F, 0.1, -0.2, 0.3};
  double xd[9];
  m.f(x, u, xd);
  const double a = F / 1.5;
  EXPECT_NEAR(xd[0], 0.3, 1e-15);
  EXPECT_NEAR(xd[3], -a * (std::sin(phi) * std::sin(psi) + std::cos(phi) * std::cos(psi) * std::sin(th)), 1e-12);
  EXPECT_NEAR(xd[4], -a * (std::cos(phi) * std::sin(psi) * std::sin(th) - std::cos(psi) * std::sin(phi)), 1e-12);
  EXPECT_NEAR(xd[5], 9.806 - a * std::cos(phi) * std::cos(th), 1e-12);
  // Body rates to Euler rates through W(phi, theta).
  EXPECT_NEAR(xd[6], 0.1 + std::sin(phi) * std::tan(th) * -0.2 + std::cos(phi) * std::tan(th) * 0.3, 1e-12);
  EXPECT_NEAR(xd[7], std::cos(phi) * -0.2 - std::sin(phi) * 0.3, 1e-12);
  EXPECT_NEAR(xd[8], (std::sin(phi) * -0.2 + std::cos(phi) * 0.3) / std::cos(th), 1e-12);
}

}  // namespace
