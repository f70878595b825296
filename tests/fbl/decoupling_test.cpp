// SPDX-License-Identifier: BSD-3-Clause
// decoupling_test.cpp — A(x) and B(x) of sigma-double-dot = A + B u against central finite
// differences of the model's own output rate sigma-dot = C f(x, .) along the flow, and the
// affine split f(x, u) = f(x, 0) + G u that the derivation relies on.
#include "in_process_vehicles.hpp"
#include "output_decoupling.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace nrtrack::fbl {
namespace {

using testing::BlimpVehicle;

// A state away from every symmetry: moving, rolled, pitched and yawed.
std::array<double, 12> random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> v(-0.3, 0.3), w(-0.5, 0.5), ang(-0.4, 0.4),
      pos(-2.0, 2.0), yaw(-7.0, 7.0);
  return {v(rng), v(rng), v(rng), w(rng), w(rng), w(rng), pos(rng), pos(rng), pos(rng),
          ang(rng), ang(rng), yaw(rng)};
}

std::array<double, 4> random_input(std::mt19937& rng) {
  std::uniform_real_distribution<double> f(-0.05, 0.05), tau(-0.002, 0.002);
  return {f(rng), f(rng), f(rng), tau(rng)};
}

struct Linearisation {
  std::vector<double> f0 = std::vector<double>(12), jx = std::vector<double>(144),
                      g = std::vector<double>(48);
  ModelDerivatives view(const double* x) { return {12, x, f0.data(), jx.data(), g.data()}; }
};

// d/dt of sigma-dot = C f(x, 0) along x' = f(x, u), by a central difference in time.
Eigen::Vector4d output_acceleration_fd(const vehicles::BlimpModel& m, std::array<double, 12> x,
                                       const std::array<double, 4>& u) {
  const std::array<int, 4> out{6, 7, 8, 11};
  const double zero[4] = {0, 0, 0, 0};
  double xdot[12], fp[12], fm[12];
  m.f<double>(x.data(), u.data(), xdot);
  const double h = 1e-5;
  std::array<double, 12> xp = x, xm = x;
  for (int i = 0; i < 12; ++i) {
    xp[i] += h * xdot[i];
    xm[i] -= h * xdot[i];
  }
  m.f<double>(xp.data(), zero, fp);
  m.f<double>(xm.data(), zero, fm);
  Eigen::Vector4d acc;
  for (int i = 0; i < 4; ++i) acc[i] = (fp[out[i]] - fm[out[i]]) / (2 * h);
  return acc;
}

TEST(FblDecoupling, ModelIsAffineInTheInputExactly) {
  BlimpVehicle blimp;
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const auto x = random_state(rng);
    const auto u = random_input(rng);
    Linearisation lin;
    const double zero[4] = {0, 0, 0, 0};
    blimp.vehicle().jacobian(x.data(), zero, lin.f0.data(), lin.jx.data(), lin.g.data());
    double fu[12];
    blimp.model.f<double>(x.data(), u.data(), fu);
    for (int i = 0; i < 12; ++i) {
      double affine = lin.f0[i];
      for (int k = 0; k < 4; ++k) affine += lin.g[k * 12 + i] * u[k];
      EXPECT_NEAR(fu[i], affine, 1e-13 * (1.0 + std::fabs(fu[i]))) << "row " << i;
    }
    // The output rows and the angle rows (phi, theta) do not depend on u at all.
    for (int row : {6, 7, 8, 9, 10, 11})
      for (int k = 0; k < 4; ++k) EXPECT_EQ(lin.g[k * 12 + row], 0.0) << row << "," << k;
  }
}

TEST(FblDecoupling, AAndBMatchFiniteDifferencesOfTheOutputRate) {
  BlimpVehicle blimp;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const auto x = random_state(rng);
    Linearisation lin;
    const double zero[4] = {0, 0, 0, 0};
    blimp.vehicle().jacobian(x.data(), zero, lin.f0.data(), lin.jx.data(), lin.g.data());
    OutputDecoupling d;
    decouple_outputs(lin.view(x.data()), {6, 7, 8, 11}, d);

    const Eigen::Vector4d a_fd = output_acceleration_fd(blimp.model, x, {0, 0, 0, 0});
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(d.a[i], a_fd[i], 1e-7 * (1 + std::fabs(a_fd[i])));
    // B column k: the change of sigma-double-dot per unit of input k (exact for affine f, so a
    // unit step is as good as an infinitesimal one).
    for (int k = 0; k < 4; ++k) {
      std::array<double, 4> u{0, 0, 0, 0};
      u[k] = k == 3 ? 1e-3 : 0.05;
      const Eigen::Vector4d col = (output_acceleration_fd(blimp.model, x, u) - a_fd) / u[k];
      for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(d.b(i, k), col[i], 1e-5 * (1 + d.b.col(k).cwiseAbs().maxCoeff()))
            << "B(" << i << "," << k << ")";
    }
    // sigma and sigma-dot are the state and the model's own rates.
    EXPECT_EQ(d.sigma[3], x[11]);
    EXPECT_EQ(d.sigma_dot[0], lin.f0[6]);
  }
}

// At hover B has the closed-form entries the original hard-codes (docs/original-code.md#fbl-decoupling): the yaw
// row is 1/I_z and the z row 1/m_z; x and y couple through the pendulum (M^-1 entries).
TEST(FblDecoupling, HoverDecouplingMatchesTheMassMatrix) {
  BlimpVehicle blimp;
  std::array<double, 12> x{};
  x[8] = -1.3;
  Linearisation lin;
  const double zero[4] = {0, 0, 0, 0};
  blimp.vehicle().jacobian(x.data(), zero, lin.f0.data(), lin.jx.data(), lin.g.data());
  OutputDecoupling d;
  decouple_outputs(lin.view(x.data()), {6, 7, 8, 11}, d);
  const auto& minv = blimp.model.mass_matrix_inverse();
  const double l = blimp.model.params().thrust_lever;
  EXPECT_NEAR(d.b(2, 2), minv[2][2], 1e-12);  // 1 / m_z = 5.57413601
  EXPECT_NEAR(d.b(3, 3), minv[5][5], 1e-12);  // 1 / I_z = 171.79178835
  EXPECT_NEAR(d.b(0, 0), minv[0][0] + minv[0][4] * l, 1e-12);
  EXPECT_NEAR(d.b(1, 1), minv[1][1] - minv[1][3] * l, 1e-12);
  EXPECT_NEAR(d.a.norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace nrtrack::fbl
