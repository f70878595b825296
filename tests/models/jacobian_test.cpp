// SPDX-License-Identifier: BSD-3-Clause
// Forward-mode Jacobians of both models against central differences of f<double>.
#include <blimp_model.hpp>
#include <quadrotor_model.hpp>
#include <nrtrack/sdk/vehicle.hpp>

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace {

template <class Model>
void check_against_central_differences(const Model& m, std::mt19937_64& rng, double angle_span) {
  using Adapter = nrtrack::sdk::VehicleAdapter<Model>;
  constexpr int nx = Model::nx, nu = Model::nu;
  std::uniform_real_distribution<double> small(-1.0, 1.0), angle(-angle_span, angle_span);
  std::vector<double> x(nx), u(nu), A(nx * nx), B(nx * nu), xdot(nx), fp(nx), fm(nx);
  for (int i = 0; i < nx; ++i) x[i] = small(rng);
  for (int i = nx - 3; i < nx; ++i) x[i] = angle(rng);  // Euler angles are the last three
  for (int i = 0; i < nu; ++i) u[i] = small(rng);
  Adapter::jacobian(const_cast<Model*>(&m), x.data(), u.data(), xdot.data(), A.data(), B.data());
  std::vector<double> f0(nx);
  m.f(x.data(), u.data(), f0.data());
  // Same value up to floating-point contraction differences between the two instantiations.
  for (int i = 0; i < nx; ++i) EXPECT_NEAR(xdot[i], f0[i], 1e-13 * (1 + std::abs(f0[i])));
  const double h = 1e-6;
  for (int j = 0; j < nx + nu; ++j) {
    auto xp = x, xm = x;
    auto up = u, um = u;
    if (j < nx) { xp[j] += h; xm[j] -= h; }
    else { up[j - nx] += h; um[j - nx] -= h; }
    m.f(xp.data(), up.data(), fp.data());
    m.f(xm.data(), um.data(), fm.data());
    for (int i = 0; i < nx; ++i) {
      const double fd = (fp[i] - fm[i]) / (2 * h);
      const double ad = j < nx ? A[j * nx + i] : B[(j - nx) * nx + i];
      EXPECT_NEAR(ad, fd, 1e-6 * (1.0 + std::abs(fd))) << "row " << i << " col " << j;
    }
  }
  // jvp with k random directions equals A dx + B du.
  for (int k : {1, 3, 5, 16}) {
    std::vector<double> dx(nx * k), du(nu * k), out(nx * k);
    for (auto& v : dx) v = small(rng);
    for (auto& v : du) v = small(rng);
    Adapter::jvp(const_cast<Model*>(&m), x.data(), u.data(), k, dx.data(), du.data(), nullptr,
                 out.data());
    for (int c = 0; c < k; ++c)
      for (int i = 0; i < nx; ++i) {
        double expect = 0;
        for (int j = 0; j < nx; ++j) expect += A[j * nx + i] * dx[c * nx + j];
        for (int j = 0; j < nu; ++j) expect += B[j * nx + i] * du[c * nu + j];
        EXPECT_NEAR(out[c * nx + i], expect, 1e-12 * (1 + std::abs(expect)));
      }
  }
}

TEST(Jacobian, BlimpMatchesCentralDifferences) {
  std::mt19937_64 rng(42);
  const nrtrack::vehicles::BlimpModel m;
  for (int trial = 0; trial < 50; ++trial) check_against_central_differences(m, rng, 1.2);
}

TEST(Jacobian, QuadrotorMatchesCentralDifferences) {
  std::mt19937_64 rng(7);
  const nrtrack::vehicles::QuadrotorModel m;
  for (int trial = 0; trial < 50; ++trial) check_against_central_differences(m, rng, 1.2);
}

TEST(Jacobian, RejectsTooManyTangents) {
  const nrtrack::vehicles::QuadrotorModel m;
  using Adapter = nrtrack::sdk::VehicleAdapter<nrtrack::vehicles::QuadrotorModel>;
  double x[9] = {}, u[4] = {}, out[9 * 17];
  EXPECT_NE(Adapter::jvp(const_cast<nrtrack::vehicles::QuadrotorModel*>(&m), x, u, 17, nullptr,
                         nullptr, nullptr, out),
            0);
  EXPECT_NE(Adapter::jvp(const_cast<nrtrack::vehicles::QuadrotorModel*>(&m), x, u, 0, nullptr,
                         nullptr, nullptr, out),
            0);
}

}  // namespace
