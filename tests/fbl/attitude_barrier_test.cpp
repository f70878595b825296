// SPDX-License-Identifier: BSD-3-Clause
// attitude_barrier_test.cpp — the HOCBF row's Lie derivatives against a finite difference of
// psi1 along the closed flow, for pitch and for roll; and the original's roll term (docs/original-code.md#fbl-roll-term),
// which is psi1 itself and so fails the same check.
#include "attitude_barrier.hpp"
#include "in_process_vehicles.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace nrtrack::fbl {
namespace {

using testing::BlimpVehicle;
constexpr int kPhi = 9, kTheta = 10;
constexpr double kLimit = 0.174533, kGamma = 10.0;

// psi1(x) = -a a-dot + g (limit^2 - a^2) / 2 with a-dot the model's angle rate (rows 9, 10 of f
// do not depend on u).
double psi1(const vehicles::BlimpModel& m, const std::array<double, 12>& x, int state) {
  const double zero[4] = {0, 0, 0, 0};
  double f[12];
  m.f<double>(x.data(), zero, f);
  return -x[state] * f[state] + kGamma * 0.5 * (kLimit * kLimit - x[state] * x[state]);
}

// d psi1 / dt along x' = f(x, u).
double psi1_rate_fd(const vehicles::BlimpModel& m, const std::array<double, 12>& x,
                    const std::array<double, 4>& u, int state) {
  double xdot[12];
  m.f<double>(x.data(), u.data(), xdot);
  const double h = 1e-6;
  std::array<double, 12> xp = x, xm = x;
  for (int i = 0; i < 12; ++i) {
    xp[i] += h * xdot[i];
    xm[i] -= h * xdot[i];
  }
  return (psi1(m, xp, state) - psi1(m, xm, state)) / (2 * h);
}

struct Row {
  BarrierRow row;
  std::vector<double> f0 = std::vector<double>(12), jx = std::vector<double>(144),
                      g = std::vector<double>(48);
};

Row barrier_at(BlimpVehicle& blimp, const std::array<double, 12>& x, int state, bool paper) {
  Row r;
  const double zero[4] = {0, 0, 0, 0};
  blimp.vehicle().jacobian(x.data(), zero, r.f0.data(), r.jx.data(), r.g.data());
  const ModelDerivatives m{12, x.data(), r.f0.data(), r.jx.data(), r.g.data()};
  attitude_barrier_row(m, state, kLimit, kGamma, paper, r.row);
  return r;
}

std::array<double, 12> random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> v(-0.2, 0.2), w(-0.6, 0.6), ang(-0.17, 0.17),
      yaw(-3.0, 3.0);
  return {v(rng), v(rng), v(rng), w(rng), w(rng), w(rng), 0.3, -0.2, -1.3,
          ang(rng), ang(rng), yaw(rng)};
}

TEST(FblAttitudeBarrier, LieDerivativesMatchTheFlowForPitchAndRoll) {
  BlimpVehicle blimp;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> f(-0.05, 0.05), tau(-0.002, 0.002);
  for (int trial = 0; trial < 100; ++trial) {
    const auto x = random_state(rng);
    const std::array<double, 4> u{f(rng), f(rng), f(rng), tau(rng)};
    for (int state : {kTheta, kPhi}) {
      const Row r = barrier_at(blimp, x, state, false);
      const double predicted = r.row.lf + r.row.lg.dot(Eigen::Map<const Eigen::Vector4d>(u.data()));
      const double fd = psi1_rate_fd(blimp.model, x, u, state);
      EXPECT_NEAR(predicted, fd, 1e-6 * (1 + std::fabs(fd))) << "state " << state;
      EXPECT_NEAR(r.row.psi1, psi1(blimp.model, x, state), 1e-15);
      // The row is psi1-dot + gamma psi1 >= 0 written as lg . u >= rhs.
      EXPECT_NEAR(r.row.rhs, -kGamma * r.row.psi1 - r.row.lf, 1e-15);
    }
  }
}

// The original's roll row uses L_f psi1 := psi1 (docs/original-code.md#fbl-roll-term), which is not the drift of
// psi1: at a rolling state the two differ by far more than the finite-difference error.
TEST(FblAttitudeBarrier, PaperRollTermIsNotTheLieDerivative) {
  BlimpVehicle blimp;
  std::array<double, 12> x{};
  x[3] = 0.3;    // rolling at 0.3 rad/s
  x[8] = -1.3;
  x[9] = 0.05;   // 2.9 deg of roll
  const std::array<double, 4> zero{0, 0, 0, 0};
  const Row ours = barrier_at(blimp, x, kPhi, false);
  const Row paper = barrier_at(blimp, x, kPhi, true);
  const double true_lf = psi1_rate_fd(blimp.model, x, zero, kPhi);
  EXPECT_NEAR(ours.row.lf, true_lf, 1e-7);
  EXPECT_DOUBLE_EQ(paper.row.lf, paper.row.psi1);
  EXPECT_GT(std::fabs(paper.row.lf - true_lf), 0.05);
  // Only L_f changes; L_g, h and psi1 are the same in both.
  EXPECT_EQ(paper.row.lg, ours.row.lg);
  EXPECT_EQ(paper.row.psi1, ours.row.psi1);
  std::printf("roll L_f psi1 at phi = 0.05, wx = 0.3: original %.4f, true %.4f\n", paper.row.lf,
              true_lf);
}

// The barrier of a resting, level vehicle is strictly inside the safe set: psi1 = gamma h > 0.
TEST(FblAttitudeBarrier, RestIsSafe) {
  BlimpVehicle blimp;
  std::array<double, 12> x{};
  const Row r = barrier_at(blimp, x, kTheta, false);
  EXPECT_NEAR(r.row.h, 0.5 * kLimit * kLimit, 1e-15);
  EXPECT_NEAR(r.row.psi1, kGamma * r.row.h, 1e-15);
  EXPECT_EQ(r.row.lg.norm(), 0.0);  // L_g psi1 ~ theta: no authority at theta = 0
  EXPECT_LT(r.row.rhs, 0.0);        // ... and none needed
}

}  // namespace
}  // namespace nrtrack::fbl
