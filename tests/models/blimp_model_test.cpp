// SPDX-License-Identifier: BSD-3-Clause
// Blimp model against the numbers of docs/models.md#blimp-model.
#include <blimp_model.hpp>
#include <nrtrack/sdk/vehicle.hpp>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <vector>

namespace {

using nrtrack::vehicles::BlimpModel;
using Adapter = nrtrack::sdk::VehicleAdapter<BlimpModel>;

TEST(BlimpModel, MassMatrixInverseMatchesSpec) {
  const BlimpModel m;
  const auto& mi = m.mass_matrix_inverse();
  EXPECT_NEAR(mi[0][0], 6.05542358, 1e-7);
  EXPECT_NEAR(mi[1][1], 6.05542358, 1e-7);
  EXPECT_NEAR(mi[0][4], -6.16575555, 1e-7);
  EXPECT_NEAR(mi[4][0], -6.16575555, 1e-7);
  EXPECT_NEAR(mi[1][3], 6.16575555, 1e-7);
  EXPECT_NEAR(mi[3][1], 6.16575555, 1e-7);
  EXPECT_NEAR(mi[2][2], 5.57413601, 1e-7);
  EXPECT_NEAR(mi[3][3], 169.32379137, 1e-6);
  EXPECT_NEAR(mi[4][4], 169.32379137, 1e-6);
  EXPECT_NEAR(mi[5][5], 171.79178835, 1e-6);
  int nonzero = 0;
  for (auto& row : mi)
    for (double v : row) nonzero += v != 0.0;
  EXPECT_EQ(nonzero, 10);
}

TEST(BlimpModel, HoverWithPaperInitialInput) {
  // u = [0, 0, -1.4709, 0] at rest: only vz accelerates (no translational gravity).
  const BlimpModel m;
  double x[12] = {}, u[4] = {0, 0, -1.4709, 0}, xd[12];
  m.f(x, u, xd);
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(xd[i], i == 2 ? -8.19900 : 0.0, 1e-5) << i;
}

TEST(BlimpModel, RestIsAnEquilibrium) {
  const BlimpModel m;
  double y[4] = {0.3, -0.2, -1.3, 2.0}, x[12], u[4], xd[12];
  m.equilibrium(y, x, u);
  m.f(x, u, xd);
  for (double v : xd) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(x[6], 0.3);
  EXPECT_EQ(x[11], 2.0);
}

TEST(BlimpModel, HoverLinearisationEigenvalues) {
  // docs/models.md#blimp-reference-values: {0 (x4), -0.2676, -0.1481, -0.0729 (x2), -0.0744 +- 3.2182j (x2)}.
  const BlimpModel m;
  double x[12] = {}, u[4] = {}, A[144], B[48];
  Adapter::jacobian(const_cast<BlimpModel*>(&m), x, u, nullptr, A, B);
  const Eigen::Map<const Eigen::Matrix<double, 12, 12>> Am(A);
  Eigen::EigenSolver<Eigen::Matrix<double, 12, 12>> es(Am);
  std::vector<std::complex<double>> ev(es.eigenvalues().data(), es.eigenvalues().data() + 12);
  std::sort(ev.begin(), ev.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  const std::vector<std::complex<double>> expected = {
      {-0.2676, 0},       {-0.1481, 0},       {-0.0744, -3.2182}, {-0.0744, -3.2182},
      {-0.0744, 3.2182},  {-0.0744, 3.2182},  {-0.0729, 0},       {-0.0729, 0},
      {0, 0},             {0, 0},             {0, 0},             {0, 0}};
  // Sorting by real part interleaves the pairs; compare as multisets with a tolerance.
  for (const auto& e : expected) {
    auto it = std::find_if(ev.begin(), ev.end(), [&](auto v) { return std::abs(v - e) < 2e-4; });
    ASSERT_NE(it, ev.end()) << "missing eigenvalue " << e.real() << " " << e.imag();
    ev.erase(it);
  }
  // The roll/pitch pendulum is at 0.512 Hz.
  EXPECT_NEAR(3.2182 / (2 * M_PI), 0.512, 1e-3);
}

}  // namespace
