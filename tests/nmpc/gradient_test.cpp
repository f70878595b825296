// SPDX-License-Identifier: BSD-3-Clause
// gradient_test.cpp — the adjoint gradient of J(U) against central finite differences, on both
// paper models and integrators, with every cost term switched on.
#include "config_loading.hpp"
#include "test_vehicles.hpp"

#include <nmpc_controller.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace nrtrack::test {
namespace {

// A moving, yawing reference whose yaw sits across the +-pi seam from the state (wrapping).
int spiral(double t, double* r, double* rd, double*) {
  r[0] = 0.8 * std::cos(0.3 * t);
  r[1] = 0.8 * std::sin(0.3 * t);
  r[2] = -1.0 - 0.1 * t;
  r[3] = -3.0 + 0.4 * t;
  rd[0] = -0.24 * std::sin(0.3 * t);
  rd[1] = 0.24 * std::cos(0.3 * t);
  rd[2] = -0.1;
  rd[3] = 0.4;
  return 0;
}

// Relative error between the adjoint gradient and central differences at a random plan.
double gradient_error(nmpc::NmpcController& c, const std::vector<double>& x0, uint32_t seed) {
  FunctionReference ref(&spiral);
  const auto& cfg = c.config();
  const int nu = static_cast<int>(cfg.r_input.size()), n = cfg.horizon_steps * nu;
  EXPECT_TRUE(c.targets().sample(sdk::Reference(ref.c), 0.5));
  c.shooting().set_initial_state(x0.data());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-0.9, 0.9);
  std::vector<double> U(n), g(n), Up(n);
  for (int i = 0; i < n; ++i) {
    const int k = i % nu;
    const double lo = cfg.input_lower[k], hi = cfg.input_upper[k];
    U[i] = 0.5 * (lo + hi) + 0.5 * (hi - lo) * unit(rng);
  }
  c.shooting().evaluate(U.data(), g.data());
  double num = 0.0, den = 0.0;
  for (int i = 0; i < n; ++i) {
    const int k = i % nu;
    const double eps = 1e-6 * (cfg.input_upper[k] - cfg.input_lower[k]);
    Up = U;
    Up[i] += eps;
    const double jp = c.shooting().evaluate(Up.data(), nullptr);
    Up[i] -= 2 * eps;
    const double jm = c.shooting().evaluate(Up.data(), nullptr);
    const double fd = (jp - jm) / (2 * eps);
    // Compare in scaled units so tiny-range inputs (blimp torque) weigh like the others.
    const double s = cfg.input_upper[k] - cfg.input_lower[k];
    num += (fd - g[i]) * (fd - g[i]) * s * s;
    den += fd * fd * s * s;
  }
  return std::sqrt(num / den);
}

const std::vector<double> kBlimpState = {0.05, -0.03, 0.02, 0.1, -0.08, 0.2,
                                         0.7,  0.1,   -1.2, 0.05, -0.04, 3.0};
const std::vector<double> kQuadState = {0.5, 0.2, -0.9, 0.3, -0.2, 0.1, 0.1, -0.15, 3.0};

TEST(NmpcGradient, BlimpEulerAllTermsMatchesFiniteDifferences) {
  auto v = make_blimp();
  nmpc::NmpcController c(
      load_nmpc_config("nmpc-blimp", v.vehicle(), {"q_state=5", "terminal_scale=3"}),
      v.vehicle());
  EXPECT_LT(gradient_error(c, kBlimpState, 1), 1e-6);
}

TEST(NmpcGradient, BlimpOriginalBodyRatesMatchesFiniteDifferences) {
  auto v = make_blimp();
  nmpc::NmpcController c(load_nmpc_config("nmpc-blimp-original", v.vehicle()), v.vehicle());
  EXPECT_LT(gradient_error(c, kBlimpState, 2), 1e-6);
}

TEST(NmpcGradient, BlimpRk4MatchesFiniteDifferences) {
  auto v = make_blimp();
  nmpc::NmpcController c(load_nmpc_config("nmpc-blimp", v.vehicle(), {"integrator=rk4"}),
                         v.vehicle());
  EXPECT_LT(gradient_error(c, kBlimpState, 3), 1e-6);
}

TEST(NmpcGradient, QuadrotorRk4WithInputDependentRatesMatchesFiniteDifferences) {
  auto v = make_quadrotor();
  // psi-dot depends on the rate inputs through W(phi, theta): exercises the B rows of the
  // output-rate term, at the stages and at the terminal node.
  nmpc::NmpcController c(load_nmpc_config("nmpc-quadrotor", v.vehicle(),
                                          {"q_output_rate=100,100,100,50", "terminal_scale=2"}),
                         v.vehicle());
  EXPECT_LT(gradient_error(c, kQuadState, 4), 1e-6);
}

TEST(NmpcGradient, QuadrotorOriginalMatchesFiniteDifferences) {
  auto v = make_quadrotor();
  nmpc::NmpcController c(load_nmpc_config("nmpc-quadrotor-original", v.vehicle()), v.vehicle());
  EXPECT_LT(gradient_error(c, kQuadState, 5), 1e-6);
}

TEST(NmpcGradient, QuadrotorEulerMatchesFiniteDifferences) {
  auto v = make_quadrotor();
  nmpc::NmpcController c(
      load_nmpc_config("nmpc-quadrotor", v.vehicle(), {"integrator=euler", "step_s=0.05"}),
      v.vehicle());
  EXPECT_LT(gradient_error(c, kQuadState, 6), 1e-6);
}

}  // namespace
}  // namespace nrtrack::test
