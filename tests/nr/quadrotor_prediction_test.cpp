// SPDX-License-Identifier: BSD-3-Clause
// The quadrotor predictor test vectors of docs/models.md#quadrotor-predictor-test-vectors (TCST-NR ctrl 1: Euler 8 x 0.1 s,
// m 1.5 kg, g 9.806; NEW-NR: RK4 23 x 0.05 s, m 1.95 kg, g 9.8).
#include "forward_sensitivity.hpp"
#include "in_process_vehicle.hpp"
#include "jacobian_inverse.hpp"

#include <gtest/gtest.h>

namespace nrtrack::nr {
namespace {

using testing::Quadrotor;

Prediction predict(const Quadrotor& quad, const Horizon& h, const double* x, const double* u) {
  auto predictor = make_forward_sensitivity(quad.vehicle(), h, RateTerm::kOff);
  Prediction p;
  p.resize(4, 4);
  predictor->predict(x, u, p);
  return p;
}

const double kState[9] = {0.1, -0.2, -0.7, 0.3, -0.1, 0.05, 0.05, -0.04, 0.3};
const double kInput[4] = {15.5, 0.1, -0.2, 0.3};

TEST(QuadrotorPrediction, TcstEulerTestVector) {
  Quadrotor quad;  // 1.5 kg, 9.806 m/s^2
  const Prediction p = predict(quad, {Integrator::kEuler, 0.1, 8}, kState, kInput);
  const double y[4] = {0.494527, -0.012610, -0.788937, 0.528859};
  const double J[4][4] = {{0.009969, -0.209529, -0.537173, -0.021191},
                          {0.017251, 0.536498, -0.203476, 0.020424},
                          {-0.185459, 0.047370, -0.065269, 0.000806},
                          {0.0, -0.063309, 0.046493, 0.810449}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(p.y(i), y[i], 1e-6) << i;
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(p.J(i, j), J[i][j], 1e-6) << i << "," << j;
  }
  EXPECT_EQ(p.rate.norm(), 0.0);
}

TEST(QuadrotorPrediction, TcstEulerAtHover) {
  Quadrotor quad;
  const double x[9] = {};
  const double u[4] = {1.5 * 9.806, 0, 0, 0};
  const Prediction p = predict(quad, {Integrator::kEuler, 0.1, 8}, x, u);
  EXPECT_NEAR(p.J(0, 2), -0.549136, 1e-6);  // dx/dq = -g h^3 ...
  EXPECT_NEAR(p.J(1, 1), 0.549136, 1e-6);   // dy/dp
  EXPECT_NEAR(p.J(2, 0), -0.28 / 1.5, 1e-9);  // dz/dF = -h^2 N (N-1) / (2 m)
  EXPECT_NEAR(p.J(3, 3), 0.8, 1e-12);       // dpsi/dr = T
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(p.y(i), 0.0, 1e-12);

  // Its inverse (docs/models.md#quadrotor-predictor-test-vectors): F/z -5.357143, p/y 1.821043, q/x -1.821043, r/psi 1.25.
  JacobianInverse inverse({});
  ChannelVector b(4), phi(4);
  b << 1, 0, 0, 0;
  EXPECT_FALSE(inverse.apply(p.J, b, phi));
  EXPECT_NEAR(phi(2), -1.821043, 1e-6);
  b << 0, 1, 0, 0;
  inverse.apply(p.J, b, phi);
  EXPECT_NEAR(phi(1), 1.821043, 1e-6);
  b << 0, 0, 1, 0;
  inverse.apply(p.J, b, phi);
  EXPECT_NEAR(phi(0), -5.357143, 1e-6);
  b << 0, 0, 0, 1;
  inverse.apply(p.J, b, phi);
  EXPECT_NEAR(phi(3), 1.25, 1e-12);
}

TEST(QuadrotorPrediction, NewNrRk4TestVector) {
  Quadrotor quad({1.95, 9.8});
  // 23 steps: NEW-NR's truncated 1.2 / 0.05 (nr itself would round to 24).
  const Prediction p = predict(quad, {Integrator::kRk4, 0.05, 23}, kState, kInput);
  const double y[4] = {0.862311, 0.332370, 0.648124, 0.629173};
  const double J[4][4] = {{0.026923, -0.764584, -1.840855, -0.101207},
                          {0.041766, 1.841378, -0.731823, 0.079867},
                          {-0.334815, 0.207084, -0.317052, 0.001632},
                          {0.0, -0.150661, 0.046023, 1.188831}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(p.y(i), y[i], 1e-6) << i;
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(p.J(i, j), J[i][j], 1e-6) << i << "," << j;
  }
}

TEST(QuadrotorPrediction, NewNrRk4AtHover) {
  Quadrotor quad({1.95, 9.8});
  const double x[9] = {};
  const double u[4] = {1.95 * 9.8, 0, 0, 0};
  const Prediction p = predict(quad, {Integrator::kRk4, 0.05, 23}, x, u);
  EXPECT_NEAR(p.J(0, 2), -2.484096, 1e-6);
  EXPECT_NEAR(p.J(3, 3), 1.15, 1e-12);
  EXPECT_NEAR(p.J(2, 0), -0.339103, 1e-6);
}

}  // namespace
}  // namespace nrtrack::nr
