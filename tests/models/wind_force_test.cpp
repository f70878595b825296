// SPDX-License-Identifier: BSD-3-Clause
// The external world-frame force (wind) inside each model's one f: f with a force equals f
// without it plus the force's analytic effect, and the vtable's f_ext is that same f.
#include <blimp_model.hpp>
#include <quadrotor_model.hpp>
#include <nrtrack/sdk/vehicle.hpp>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

using nrtrack::vehicles::BlimpModel;
using nrtrack::vehicles::QuadrotorModel;
using nrtrack::vehicles::QuadrotorParams;

template <int N>
void random_fill(std::mt19937_64& rng, double (&v)[N], double span) {
  std::uniform_real_distribution<double> d(-span, span);
  for (double& e : v) e = d(rng);
}

// Body from world: R(phi, theta, psi)^T with R = Rz(psi) Ry(theta) Rx(phi), built independently
// of the models' hand-expanded rotations.
Eigen::Vector3d to_body(double phi, double theta, double psi, const double* F) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return R.transpose() * Eigen::Vector3d(F[0], F[1], F[2]);
}

TEST(WindForce, BlimpAddsTheInverseMassMatrixTimesTheBodyFrameForce) {
  const BlimpModel m;
  const auto& minv = m.mass_matrix_inverse();
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    double x[12], u[4], F[3], still[12], blown[12];
    random_fill(rng, x, 1.0);  // angles within 1 rad
    random_fill(rng, u, 0.2);
    random_fill(rng, F, 0.05);
    m.f(x, u, still);
    m.f(x, u, blown, F);
    // Without a moment: nu' changes by M^-1 [R^T F; 0]; kinematics rows do not change at all.
    const Eigen::Vector3d fb = to_body(x[9], x[10], x[11], F);
    for (int i = 0; i < 6; ++i) {
      const double expected = minv[i][0] * fb[0] + minv[i][1] * fb[1] + minv[i][2] * fb[2];
      EXPECT_NEAR(blown[i] - still[i], expected, 1e-12) << "row " << i << " trial " << trial;
    }
    for (int i = 6; i < 12; ++i) EXPECT_EQ(blown[i], still[i]) << "row " << i;
  }
}

TEST(WindForce, BlimpFacingEastFeelsANorthForceOnItsBodyMinusY) {
  const BlimpModel m;
  double x[12] = {}, u[4] = {}, still[12], blown[12];
  x[11] = M_PI / 2;
  const double F[3] = {0.01, 0, 0};
  m.f(x, u, still);
  m.f(x, u, blown, F);
  const auto& mi = m.mass_matrix_inverse();
  EXPECT_NEAR(blown[1] - still[1], mi[1][1] * -0.01, 1e-12);
  EXPECT_NEAR(blown[0] - still[0], 0.0, 1e-12);
  EXPECT_NEAR(blown[3] - still[3], mi[3][1] * -0.01, 1e-12);  // the CG below the CB rolls it
}

TEST(WindForce, QuadrotorAddsForceOverMassToTheVelocityRows) {
  const QuadrotorModel m(QuadrotorParams{2.0, 9.8});
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 20; ++trial) {
    double x[9], u[4], F[3], still[9], blown[9];
    random_fill(rng, x, 1.0);
    random_fill(rng, u, 5.0);
    random_fill(rng, F, 3.0);
    m.f(x, u, still);
    m.f(x, u, blown, F);
    for (int i = 0; i < 9; ++i) {
      const double expected = i >= 3 && i < 6 ? F[i - 3] / 2.0 : 0.0;
      EXPECT_NEAR(blown[i] - still[i], expected, 1e-14) << "row " << i;
    }
  }
  // Hovering, the wind alone accelerates it.
  double x[9] = {}, u[4] = {19.6, 0, 0, 0}, xd[9];
  const double F[3] = {1.0, -2.0, 0.5};
  m.f(x, u, xd, F);
  EXPECT_NEAR(xd[3], 0.5, 1e-12);
  EXPECT_NEAR(xd[4], -1.0, 1e-12);
  EXPECT_NEAR(xd[5], 0.25, 1e-12);
}

template <class Model, int NX>
void expect_f_ext_is_f_with_the_force(const Model& m) {
  using Adapter = nrtrack::sdk::VehicleAdapter<Model>;
  const nrtrack_vehicle_vtable* vt = Adapter::vtable();
  ASSERT_NE(vt->f_ext, nullptr);
  std::mt19937_64 rng(13);
  double x[NX], u[4], F[3], direct[NX], through_abi[NX];
  random_fill(rng, x, 0.8);
  random_fill(rng, u, 0.5);
  random_fill(rng, F, 0.1);
  m.f(x, u, direct, F);
  ASSERT_EQ(vt->f_ext(const_cast<Model*>(&m), x, u, F, through_abi), 0);
  for (int i = 0; i < NX; ++i) EXPECT_EQ(through_abi[i], direct[i]) << "row " << i;
}

TEST(WindForce, TheVtablesFExtIsTheModelsF) {
  expect_f_ext_is_f_with_the_force<BlimpModel, 12>(BlimpModel());
  expect_f_ext_is_f_with_the_force<QuadrotorModel, 9>(QuadrotorModel());
}

// A model whose f takes no force: no wind support, f_ext is NULL.
struct Calm {
  static constexpr int nx = 4, nu = 4, ny = 4;
  template <class S>
  void f(const S* x, const S* u, S* xdot) const {
    for (int i = 0; i < 4; ++i) xdot[i] = u[i] - x[i];
  }
  void equilibrium(const double* y, double* x, double* u) const {
    for (int i = 0; i < 4; ++i) x[i] = y[i], u[i] = y[i];
  }
};

TEST(WindForce, AModelWithoutAForceParameterHasNoFExt) {
  EXPECT_EQ(nrtrack::sdk::VehicleAdapter<Calm>::vtable()->f_ext, nullptr);
}

TEST(WindForce, DualNumbersCarryTheForceToo) {
  // f<Dual> with a force: the value is f<double>'s, the tangent the directional derivative of
  // the blown model (the rotation of the force depends on the attitude).
  const BlimpModel m;
  using D = nrtrack::Dual<1>;
  std::mt19937_64 rng(14);
  double x[12], u[4], F[3], dx[12], value[12];
  random_fill(rng, x, 0.8);
  random_fill(rng, u, 0.1);
  random_fill(rng, F, 0.05);
  random_fill(rng, dx, 1.0);
  D xd[12], ud[4], fd[12];
  double dual_value[12], dual_tangent[12];
  nrtrack::load_duals(xd, 12, x, dx);
  nrtrack::load_duals(ud, 4, u, nullptr);
  m.f(xd, ud, fd, F);
  nrtrack::store_duals(fd, 12, dual_value, dual_tangent);
  m.f(x, u, value, F);
  const double e = 1e-6;
  double xp[12], xm[12], fp[12], fm[12];
  for (int i = 0; i < 12; ++i) xp[i] = x[i] + e * dx[i], xm[i] = x[i] - e * dx[i];
  m.f(xp, u, fp, F);
  m.f(xm, u, fm, F);
  for (int i = 0; i < 12; ++i) {
    EXPECT_NEAR(dual_value[i], value[i], 1e-13 * (1 + std::abs(value[i]))) << "row " << i;
    EXPECT_NEAR(dual_tangent[i], (fp[i] - fm[i]) / (2 * e), 1e-6) << "row " << i;
  }
}

}  // namespace
