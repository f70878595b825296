// SPDX-License-Identifier: BSD-3-Clause
// The SDK's explicit integrator (nrtrack/sdk/integrator.hpp): steps against the analytic solution
// of a linear system, tangents against the exact sensitivity and against finite differences,
// and the adjoint against the tangents.
#include <nrtrack/sdk/integrator.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace {

using nrtrack::sdk::ExplicitIntegrator;
using nrtrack::sdk::Integrator;
using nrtrack::sdk::kDynamicSize;

// x' = a x + b: x(t) = e^{at} x0 + b (e^{at} - 1) / a.
constexpr double kA = -1.3, kB = 0.7, kX0 = 0.4;

double exact(double t) { return std::exp(kA * t) * kX0 + kB * std::expm1(kA * t) / kA; }

// One step of length h from kX0, state only.
double one_step(Integrator integrator, double h) {
  ExplicitIntegrator<1> step;
  double x = kX0;
  step.step(integrator, h, &x, [](int, const double* z, double* dz) { dz[0] = kA * z[0] + kB; });
  return x;
}

TEST(ExplicitIntegrator, Rk4OnALinearSystemIsTheFourthOrderTaylorPolynomial) {
  // For x' = a x + b, RK4 is exactly x0 + h (a x0 + b) (1 + z/2 + z^2/6 + z^3/24), z = a h.
  for (double h : {0.5, 0.1, 0.01}) {
    const double z = kA * h;
    const double taylor = kX0 + h * (kA * kX0 + kB) * (1 + z / 2 + z * z / 6 + z * z * z / 24);
    EXPECT_NEAR(one_step(Integrator::kRk4, h), taylor, 1e-15) << "h = " << h;
  }
  // Explicit Euler is the first-order polynomial.
  EXPECT_DOUBLE_EQ(one_step(Integrator::kEuler, 0.1), kX0 + 0.1 * (kA * kX0 + kB));
}

TEST(ExplicitIntegrator, LocalErrorShrinksWithTheOrderPlusOne) {
  // Halving h divides the one-step error by 2^(p+1): 32 for RK4, 4 for Euler.
  const double h = 0.2;
  const double rk4_ratio = std::fabs(one_step(Integrator::kRk4, h) - exact(h)) /
                           std::fabs(one_step(Integrator::kRk4, h / 2) - exact(h / 2));
  const double euler_ratio = std::fabs(one_step(Integrator::kEuler, h) - exact(h)) /
                             std::fabs(one_step(Integrator::kEuler, h / 2) - exact(h / 2));
  EXPECT_NEAR(rk4_ratio, 32.0, 3.0);
  EXPECT_NEAR(euler_ratio, 4.0, 0.3);
  // And the size: the first neglected Taylor term, (a h)^5 / 120 times x0' / a.
  const double leading = std::pow(kA * h, 5) / 120.0 * (kA * kX0 + kB) / kA;
  EXPECT_NEAR(one_step(Integrator::kRk4, h) - exact(h), -leading, 0.2 * std::fabs(leading));
}

// Integrates x' = a x + b over [0, T] with two tangents: d/dx0 (seed dx = 1) and d/db (seed 0,
// driven by the +1 of dg/db). Block column-major 1 x 3: [x, dx/dx0, dx/db].
std::array<double, 3> with_tangents(Integrator integrator, double T, int n) {
  ExplicitIntegrator<1, 2> step;
  std::array<double, 3> z{kX0, 1.0, 0.0};
  auto g = [](int, const double* s, double* ds) {
    ds[0] = kA * s[0] + kB;
    ds[1] = kA * s[1];
    ds[2] = kA * s[2] + 1.0;
  };
  for (int i = 0; i < n; ++i) step.step(integrator, T / n, z.data(), g);
  return z;
}

TEST(ExplicitIntegrator, TangentsApproachTheExactSensitivityAtTheSchemesOrder) {
  const double T = 2.0;
  const double dx0 = std::exp(kA * T), db = std::expm1(kA * T) / kA;
  for (Integrator integrator : {Integrator::kRk4, Integrator::kEuler}) {
    const bool rk4 = integrator == Integrator::kRk4;
    const auto coarse = with_tangents(integrator, T, 20), fine = with_tangents(integrator, T, 40);
    // Global order p: halving h divides the error by 2^p.
    const double order = rk4 ? 16.0 : 2.0;
    EXPECT_NEAR((coarse[0] - exact(T)) / (fine[0] - exact(T)), order, 0.1 * order);
    EXPECT_NEAR((coarse[1] - dx0) / (fine[1] - dx0), order, 0.1 * order);
    EXPECT_NEAR((coarse[2] - db) / (fine[2] - db), order, 0.1 * order);
    const double tol = rk4 ? 1e-7 : 2e-2;
    EXPECT_NEAR(fine[0], exact(T), tol);
    EXPECT_NEAR(fine[1], dx0, tol);
    EXPECT_NEAR(fine[2], db, tol);
  }
}

// A damped pendulum with a torque input: x = [angle, rate], x' = [w, u - c w - k sin(angle)].
constexpr double kC = 0.3, kK = 4.0;
void pendulum(const double* x, double u, double* xdot) {
  xdot[0] = x[1];
  xdot[1] = u - kC * x[1] - kK * std::sin(x[0]);
}
void pendulum_jacobian(const double* x, double* A, double* B) {  // column-major 2 x 2, 2 x 1
  A[0] = 0.0, A[1] = -kK * std::cos(x[0]), A[2] = 1.0, A[3] = -kC;
  B[0] = 0.0, B[1] = 1.0;
}

// The block [x | dx/dx0 (2 columns) | dx/du]: g = [f | A dX + B dU].
template <int NX, int NT>
std::array<double, 8> pendulum_steps(Integrator integrator, const double* x0, double u, double h,
                                     int n) {
  ExplicitIntegrator<NX, NT> step(2, 3);
  std::array<double, 8> z{x0[0], x0[1], 1.0, 0.0, 0.0, 1.0, 0.0, 0.0};
  const double du[3] = {0.0, 0.0, 1.0};
  auto g = [&](int, const double* s, double* ds) {
    double A[4], B[2];
    pendulum(s, u, ds);
    pendulum_jacobian(s, A, B);
    for (int j = 0; j < 3; ++j) {
      const double* t = s + 2 * (1 + j);
      for (int i = 0; i < 2; ++i) ds[2 * (1 + j) + i] = A[i] * t[0] + A[2 + i] * t[1] + B[i] * du[j];
    }
  };
  for (int i = 0; i < n; ++i) step.step(integrator, h, z.data(), g);
  return z;
}

TEST(ExplicitIntegrator, TangentsEqualFiniteDifferencesOfTheSteps) {
  const double x0[2] = {0.8, -0.5}, u = 0.6, h = 0.05;
  const int n = 30;
  const double e = 1e-6;
  for (Integrator integrator : {Integrator::kRk4, Integrator::kEuler}) {
    const auto z = pendulum_steps<2, 3>(integrator, x0, u, h, n);
    for (int j = 0; j < 3; ++j) {
      double xp[2] = {x0[0], x0[1]}, xm[2] = {x0[0], x0[1]}, up = u, um = u;
      if (j < 2) xp[j] += e, xm[j] -= e;
      else up += e, um -= e;
      const auto plus = pendulum_steps<2, 3>(integrator, xp, up, h, n);
      const auto minus = pendulum_steps<2, 3>(integrator, xm, um, h, n);
      for (int i = 0; i < 2; ++i)
        EXPECT_NEAR(z[2 * (1 + j) + i], (plus[i] - minus[i]) / (2 * e), 1e-7)
            << "direction " << j << " row " << i;
    }
  }
}

TEST(ExplicitIntegrator, DynamicSizeGivesTheFixedSizesBits) {
  const double x0[2] = {0.8, -0.5};
  for (Integrator integrator : {Integrator::kRk4, Integrator::kEuler}) {
    const auto fixed = pendulum_steps<2, 3>(integrator, x0, 0.6, 0.05, 30);
    const auto dynamic = pendulum_steps<kDynamicSize, kDynamicSize>(integrator, x0, 0.6, 0.05, 30);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(fixed[i], dynamic[i]) << i;
  }
}

TEST(ExplicitIntegrator, AStepOutOfPlaceEqualsInPlaceAndKeepsTheFirstStage) {
  const double x0[2] = {0.8, -0.5}, u = 0.6, h = 0.1;
  auto f = [&](int, const double* z, double* dz) { pendulum(z, u, dz); };
  for (Integrator integrator : {Integrator::kRk4, Integrator::kEuler}) {
    ExplicitIntegrator<2> step;
    double in_place[2] = {x0[0], x0[1]}, out[2], first[2], f0[2];
    step.step(integrator, h, in_place, f);
    step.step(integrator, h, x0, out, f, first);
    pendulum(x0, u, f0);
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(out[i], in_place[i]);
      EXPECT_EQ(first[i], f0[i]);
    }
  }
}

TEST(ExplicitIntegrator, AdjointIsTheTransposeOfTheTangentStep) {
  // lam^T (dx+/dx) and lam^T (dx+/du) from the reverse pass equal the forward tangents'.
  const double x0[2] = {0.8, -0.5}, u = 0.6, h = 0.1, lam[2] = {0.7, -1.9};
  for (Integrator integrator : {Integrator::kRk4, Integrator::kEuler}) {
    const auto z = pendulum_steps<2, 3>(integrator, x0, u, h, 1);
    ExplicitIntegrator<2> step;
    double x[2] = {x0[0], x0[1]}, A[4][4], B[4][2];
    step.step(integrator, h, x, [&](int s, const double* at, double* dx) {
      pendulum(at, u, dx);
      pendulum_jacobian(at, A[s], B[s]);
    });
    EXPECT_EQ(x[0], z[0]);
    EXPECT_EQ(x[1], z[1]);
    double lam_prev[2], gu = 0.0;
    step.adjoint(integrator, h, lam, lam_prev, [&](int s, const double* kbar, double* zbar) {
      for (int c = 0; c < 2; ++c) zbar[c] = A[s][2 * c] * kbar[0] + A[s][2 * c + 1] * kbar[1];
      gu += B[s][0] * kbar[0] + B[s][1] * kbar[1];
    });
    for (int j = 0; j < 2; ++j)
      EXPECT_NEAR(lam_prev[j], lam[0] * z[2 * (1 + j)] + lam[1] * z[2 * (1 + j) + 1], 1e-14);
    EXPECT_NEAR(gu, lam[0] * z[6] + lam[1] * z[7], 1e-14);
  }
}

TEST(ExplicitIntegrator, TableauSatisfiesTheOrderConditions) {
  using nrtrack::sdk::tableau;
  EXPECT_EQ(nrtrack::sdk::stages(Integrator::kEuler), 1);
  EXPECT_EQ(nrtrack::sdk::stages(Integrator::kRk4), 4);
  // RK4 with c_s = a_s (sub-diagonal Butcher matrix): sum b = 1, sum b c = 1/2,
  // sum b c^2 = 1/3, sum b_s a_s c_{s-1} = 1/6.
  const auto t = tableau(Integrator::kRk4);
  double b1 = 0, bc = 0, bc2 = 0, bac = 0;
  for (int s = 0; s < t.stages; ++s) {
    const double b = t.weight[s] / t.denominator, c = s ? t.a[s] : 0.0;
    b1 += b;
    bc += b * c;
    bc2 += b * c * c;
    if (s >= 2) bac += b * t.a[s] * t.a[s - 1];
  }
  EXPECT_DOUBLE_EQ(b1, 1.0);
  EXPECT_DOUBLE_EQ(bc, 0.5);
  EXPECT_DOUBLE_EQ(bc2, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(bac, 1.0 / 6.0);
  const auto e = tableau(Integrator::kEuler);
  EXPECT_DOUBLE_EQ(e.weight[0] / e.denominator, 1.0);
}

}  // namespace
