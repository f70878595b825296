// SPDX-License-Identifier: BSD-3-Clause
// The exact predictor against finite differences: forward mode through Euler and RK4 must equal
// central differences of the same discrete prediction up to their truncation error (~1e-7 and
// below), for the input Jacobian and the rate term, on random states of both vehicles.
#include "finite_difference_predictor.hpp"
#include "forward_sensitivity.hpp"
#include "in_process_vehicle.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace nrtrack::nr {
namespace {

using testing::Blimp;
using testing::Quadrotor;

struct Case {
  Horizon horizon;
  RateTerm rate;
};

double uniform(std::mt19937& g, double a) { return std::uniform_real_distribution<double>(-a, a)(g); }

void random_blimp(std::mt19937& g, double* x, double* u) {
  for (int i = 0; i < 3; ++i) x[i] = uniform(g, 0.2);
  for (int i = 3; i < 6; ++i) x[i] = uniform(g, 0.3);
  for (int i = 6; i < 9; ++i) x[i] = uniform(g, 2.0);
  x[9] = uniform(g, 0.4);
  x[10] = uniform(g, 0.4);
  x[11] = uniform(g, 3.0);
  const double bound[4] = {0.035, 0.035, 0.4, 0.001};
  for (int i = 0; i < 4; ++i) u[i] = uniform(g, bound[i]);
}

void random_quadrotor(std::mt19937& g, double* x, double* u) {
  for (int i = 0; i < 3; ++i) x[i] = uniform(g, 2.0);
  for (int i = 3; i < 6; ++i) x[i] = uniform(g, 1.0);
  x[6] = uniform(g, 0.4);
  x[7] = uniform(g, 0.4);
  x[8] = uniform(g, 3.0);
  u[0] = 14.7 + uniform(g, 5.0);
  for (int i = 1; i < 4; ++i) u[i] = uniform(g, 0.5);
}

// Compares both predictors on 20 random (x, u). The central differences' own error is about
// fd_step^2 times the third derivative plus 1e-16 |y| / fd_step: the blimp's inputs span only
// +-0.035 N, so its step must be small (1e-4 leaves 1e-6 of truncation error).
template <class RandomState>
void expect_exact_matches_differences(const sdk::Vehicle& v, const Case& c, RandomState random,
                                      double fd_step, double tolerance) {
  auto exact = make_forward_sensitivity(v, c.horizon, c.rate);
  FiniteDifferencePredictor differences(v, c.horizon, c.rate, fd_step);
  std::mt19937 g(7);
  Prediction a, b;
  a.resize(v.ny(), v.nu());
  b.resize(v.ny(), v.nu());
  double x[kMaxStates], u[kMaxChannels];
  for (int trial = 0; trial < 20; ++trial) {
    random(g, x, u);
    exact->predict(x, u, a);
    differences.predict(x, u, b);
    for (int i = 0; i < v.ny(); ++i) {
      EXPECT_NEAR(a.y(i), b.y(i), 1e-12 * std::max(1.0, std::abs(a.y(i))));
      const double scale = std::max(1.0, a.J.row(i).cwiseAbs().maxCoeff());
      for (int j = 0; j < v.nu(); ++j)
        EXPECT_NEAR(a.J(i, j), b.J(i, j), tolerance * scale) << "trial " << trial << " J" << i << j;
      if (c.rate != RateTerm::kOff) {
        EXPECT_NEAR(a.rate(i), b.rate(i), tolerance * std::max(1.0, std::abs(a.rate(i))))
            << "trial " << trial << " rate " << i;
      }
    }
  }
}

TEST(Sensitivity, BlimpRk4MatchesCentralDifferences) {
  Blimp blimp;
  expect_exact_matches_differences(blimp.vehicle(), {{Integrator::kRk4, 0.01, 120}, RateTerm::kSensitivity},
                                   random_blimp, 1e-6, 1e-7);
}

TEST(Sensitivity, BlimpEulerMatchesCentralDifferences) {
  Blimp blimp;
  expect_exact_matches_differences(blimp.vehicle(), {{Integrator::kEuler, 0.05, 24}, RateTerm::kOff},
                                   random_blimp, 1e-6, 1e-7);
}

TEST(Sensitivity, QuadrotorEulerMatchesCentralDifferences) {
  Quadrotor quad;
  expect_exact_matches_differences(quad.vehicle(), {{Integrator::kEuler, 0.1, 8}, RateTerm::kSensitivity},
                                   random_quadrotor, 1e-5, 1e-7);
}

TEST(Sensitivity, QuadrotorRk4MatchesCentralDifferences) {
  Quadrotor quad;
  expect_exact_matches_differences(quad.vehicle(), {{Integrator::kRk4, 0.05, 24}, RateTerm::kEndState},
                                   random_quadrotor, 1e-5, 1e-7);
}

// The blimp with a clock appended (13 states): not one of the compile-time sizes, so it runs the
// dynamic-size predictor, which must give the blimp's numbers.
struct BlimpWithClock {
  static constexpr int nx = 13, nu = 4, ny = 4;
  vehicles::BlimpModel blimp{vehicles::BlimpParams{}};
  template <class S>
  void f(const S* x, const S* u, S* xdot, const double* force_world = nullptr) const {
    blimp.f<S>(x, u, xdot, force_world);
    xdot[12] = S(1.0);
  }
  void equilibrium(const double* y, double* x, double* u) const {
    blimp.equilibrium(y, x, u);
    x[12] = 0.0;
  }
};

TEST(Sensitivity, DynamicSizeFallbackAgreesWithTheFixedSizeBlimp) {
  static constexpr const char* names[] = {"vx", "vy", "vz", "wx", "wy", "wz", "x",
                                          "y",  "z",  "phi", "theta", "psi", "clock"};
  const nrtrack_vehicle_info info{13, 4, 4, names, names, names, names,
                                  testing::BlimpDescription::outputs,
                                  testing::BlimpDescription::angles, nullptr, "blimp"};
  testing::InProcessVehicle<BlimpWithClock> clocked(info, BlimpWithClock{});
  Blimp blimp;
  const Horizon h{Integrator::kRk4, 0.01, 120};
  auto dynamic = make_forward_sensitivity(clocked.vehicle(), h, RateTerm::kSensitivity);
  auto fixed = make_forward_sensitivity(blimp.vehicle(), h, RateTerm::kSensitivity);
  std::mt19937 g(3);
  double x[13] = {}, u[4];
  random_blimp(g, x, u);
  Prediction a, b;
  a.resize(4, 4);
  b.resize(4, 4);
  dynamic->predict(x, u, a);
  fixed->predict(x, u, b);
  EXPECT_LT((a.y - b.y).norm(), 1e-13);
  EXPECT_LT((a.J - b.J).norm(), 1e-11);
  EXPECT_LT((a.rate - b.rate).norm(), 1e-11);
}

}  // namespace
}  // namespace nrtrack::nr

namespace nrtrack::nr {
namespace {

// The cheap blimp predictor (RK4 12 x 0.1 s) against the paper's (120 x 0.01 s): how far the
// prediction, its Jacobian and the rate term move. Printed for docs/nr.md.
TEST(Sensitivity, CoarseBlimpRk4StaysCloseToThePaperStep) {
  Blimp blimp;
  auto fine = make_forward_sensitivity(blimp.vehicle(), {Integrator::kRk4, 0.01, 120},
                                       RateTerm::kEndState);
  auto coarse = make_forward_sensitivity(blimp.vehicle(), {Integrator::kRk4, 0.1, 12},
                                         RateTerm::kEndState);
  std::mt19937 g(19);
  Prediction a, b;
  a.resize(4, 4);
  b.resize(4, 4);
  double dy = 0.0, dj = 0.0, drate = 0.0;
  double x[12], u[4];
  for (int trial = 0; trial < 200; ++trial) {
    random_blimp(g, x, u);
    fine->predict(x, u, a);
    coarse->predict(x, u, b);
    dy = std::max(dy, (a.y - b.y).cwiseAbs().maxCoeff());
    dj = std::max(dj, (a.J - b.J).cwiseAbs().maxCoeff() / a.J.cwiseAbs().maxCoeff());
    drate = std::max(drate, (a.rate - b.rate).cwiseAbs().maxCoeff() /
                                std::max(1e-3, a.rate.cwiseAbs().maxCoeff()));
  }
  std::printf("RK4 12 x 0.1 s vs 120 x 0.01 s over 200 random states: max |dy| %.3g, "
              "max |dJ|/|J| %.3g, max |d rate|/|rate| %.3g\n", dy, dj, drate);
  RecordProperty("max_dy", std::to_string(dy));
  EXPECT_LT(dy, 1e-3);
  EXPECT_LT(dj, 1e-2);
  EXPECT_LT(drate, 1e-2);
}

}  // namespace
}  // namespace nrtrack::nr

namespace nrtrack::nr {
namespace {

// The end-state rate term f(x(t+T), u) against the derivative of the discrete integrator along
// f(x0, u): equal for the ODE's flow, so they differ by the integrator's error only, O(h^4) for
// RK4 and O(h) for Euler. Returns the largest difference relative to max(|rate|, 1e-3) over 200
// random states, and checks that J and y do not depend on the method at all.
template <class RandomState>
double end_state_vs_sensitivity(const sdk::Vehicle& v, const Horizon& h, RandomState random) {
  auto end_state = make_forward_sensitivity(v, h, RateTerm::kEndState);
  auto sensitivity = make_forward_sensitivity(v, h, RateTerm::kSensitivity);
  std::mt19937 g(23);
  Prediction a, b;
  a.resize(v.ny(), v.nu());
  b.resize(v.ny(), v.nu());
  double x[kMaxStates], u[kMaxChannels], worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    random(g, x, u);
    end_state->predict(x, u, a);
    sensitivity->predict(x, u, b);
    EXPECT_LT((a.y - b.y).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((a.J - b.J).cwiseAbs().maxCoeff(), 1e-11 * std::max(1.0, b.J.cwiseAbs().maxCoeff()));
    worst = std::max(worst, (a.rate - b.rate).cwiseAbs().maxCoeff() /
                                std::max(1e-3, b.rate.cwiseAbs().maxCoeff()));
  }
  return worst;
}

TEST(Sensitivity, EndStateRateTermMatchesTheIntegratorDerivativeToItsOrder) {
  Blimp blimp;
  Quadrotor quad;
  const double paper = end_state_vs_sensitivity(blimp.vehicle(), {Integrator::kRk4, 0.01, 120},
                                                random_blimp);
  const double coarse = end_state_vs_sensitivity(blimp.vehicle(), {Integrator::kRk4, 0.1, 12},
                                                 random_blimp);
  const double euler = end_state_vs_sensitivity(quad.vehicle(), {Integrator::kEuler, 0.1, 8},
                                                random_quadrotor);
  const double euler_fine = end_state_vs_sensitivity(quad.vehicle(), {Integrator::kEuler, 0.01, 80},
                                                     random_quadrotor);
  std::printf("rate term, end state vs integrator derivative (max relative difference): blimp "
              "RK4 120 x 0.01 s %.3g, 12 x 0.1 s %.3g; quadrotor Euler 8 x 0.1 s %.3g, "
              "80 x 0.01 s %.3g\n", paper, coarse, euler, euler_fine);
  EXPECT_LT(paper, 1e-6);
  EXPECT_LT(coarse, 1e-2);
  // The orders: RK4 gains ~1e4 per decade of h, Euler ~10.
  EXPECT_GT(coarse / paper, 1e2);
  EXPECT_GT(euler / euler_fine, 3.0);
}

}  // namespace
}  // namespace nrtrack::nr
