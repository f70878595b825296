// SPDX-License-Identifier: BSD-3-Clause
// barrier_qp_test.cpp — the CBF filter: exact when feasible, and when not, the penalised-slack
// relaxation against NLopt solving the same relaxed problem; the box always holds.
#include "barrier_qp.hpp"

#include <gtest/gtest.h>
#include <nlopt.hpp>

#include <cmath>
#include <random>
#include <vector>

namespace nrtrack::fbl {
namespace {

const Eigen::Vector4d kBound(0.035, 0.035, 0.2, 0.001);

BarrierQp random_qp(std::mt19937& rng, bool box, double rho) {
  std::normal_distribution<double> g(0.0, 1.0);
  BarrierQp qp;
  for (int k = 0; k < 4; ++k) qp.u_nom[k] = 2.0 * kBound[k] * g(rng);
  qp.rows = 2;
  for (int i = 0; i < 2; ++i) {
    for (int k = 0; k < 4; ++k) qp.lg[i][k] = (k == 3 ? 30.0 : 6.0) * g(rng);
    qp.rhs[i] = 0.3 * g(rng);
  }
  qp.box = box;
  qp.lower = -kBound;
  qp.upper = kBound;
  qp.slack_weight = rho;
  return qp;
}

// The relaxed problem with the slacks eliminated (s_i = max(0, rhs_i - lg_i . mu) at the
// optimum): min |mu - u_nom|^2 + rho sum max(0, rhs_i - lg_i . mu)^2 over the box, a smooth
// convex problem NLopt's SLSQP solves with bounds only.
double relaxed_cost(const BarrierQp& qp, const double* mu, double* grad) {
  double f = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double d = mu[k] - qp.u_nom[k];
    f += d * d;
    if (grad) grad[k] = 2 * d;
  }
  for (int i = 0; i < qp.rows; ++i) {
    double v = qp.rhs[i];
    for (int k = 0; k < 4; ++k) v -= qp.lg[i][k] * mu[k];
    if (v <= 0.0) continue;
    f += qp.slack_weight * v * v;
    if (grad)
      for (int k = 0; k < 4; ++k) grad[k] -= 2 * qp.slack_weight * v * qp.lg[i][k];
  }
  return f;
}

// NLopt works in units of the box (v = mu / bound) so every variable is O(1), and restarts
// from its own answer until the cost stops falling: SLSQP alone stalls on the rho-scaled kink.
Eigen::Vector4d nlopt_relaxed(const BarrierQp& qp) {
  struct Scaled {
    const BarrierQp* qp;
  } scaled{&qp};
  auto objective = [](unsigned, const double* v, double* grad, void* data) {
    const BarrierQp& q = *static_cast<Scaled*>(data)->qp;
    double mu[4];
    for (int k = 0; k < 4; ++k) mu[k] = v[k] * kBound[k];
    const double f = relaxed_cost(q, mu, grad);
    if (grad)
      for (int k = 0; k < 4; ++k) grad[k] *= kBound[k];
    return f;
  };
  std::vector<double> v(4), lo(4), hi(4);
  for (int k = 0; k < 4; ++k) {
    const double mu0 = qp.box ? std::clamp(qp.u_nom[k], qp.lower[k], qp.upper[k]) : qp.u_nom[k];
    v[k] = mu0 / kBound[k];
    lo[k] = qp.box ? qp.lower[k] / kBound[k] : -HUGE_VAL;
    hi[k] = qp.box ? qp.upper[k] / kBound[k] : HUGE_VAL;
  }
  double best = HUGE_VAL;
  for (int round = 0; round < 20; ++round) {
    nlopt::opt opt(round % 2 ? nlopt::LD_LBFGS : nlopt::LD_SLSQP, 4);
    opt.set_min_objective(objective, &scaled);
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_xtol_abs(1e-15);
    opt.set_ftol_abs(1e-22);
    opt.set_maxeval(5000);
    double f = HUGE_VAL;
    try {
      opt.optimize(v, f);
    } catch (const std::exception&) {
      f = objective(4, v.data(), nullptr, &scaled);
    }
    if (f > best * (1 - 1e-13)) break;
    best = f;
  }
  return Eigen::Vector4d(v[0] * kBound[0], v[1] * kBound[1], v[2] * kBound[2], v[3] * kBound[3]);
}

TEST(FblBarrierQp, RelaxedSolutionMatchesNloptOnInfeasibleInstances) {
  std::mt19937 rng(31);
  int relaxed = 0;
  for (int rep = 0; rep < 2000 && relaxed < 150; ++rep) {
    const BarrierQp qp = random_qp(rng, true, rep % 2 ? 1e2 : 1e4);
    BarrierQpSolution s;
    solve_barrier_qp(qp, s);
    for (int k = 0; k < 4; ++k) {
      EXPECT_GE(s.u[k], qp.lower[k] - 1e-15);
      EXPECT_LE(s.u[k], qp.upper[k] + 1e-15);
    }
    if (!s.relaxed) continue;
    ++relaxed;
    const Eigen::Vector4d ref = nlopt_relaxed(qp);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(s.u[k], ref[k], 1e-6 * kBound[k]) << "rep " << rep;
    EXPECT_GT(s.max_violation, 0.0);
  }
  EXPECT_EQ(relaxed, 150);
}

TEST(FblBarrierQp, ExactWhenFeasibleWithoutBox) {
  std::mt19937 rng(8);
  for (int rep = 0; rep < 200; ++rep) {
    const BarrierQp qp = random_qp(rng, false, 1e6);
    BarrierQpSolution s;
    solve_barrier_qp(qp, s);
    // Two rows in four unknowns: feasible unless parallel, so never relaxed here.
    ASSERT_FALSE(s.relaxed);
    for (int i = 0; i < 2; ++i) EXPECT_GE(qp.lg[i].dot(s.u), qp.rhs[i] - 1e-10);
    const bool nominal_safe =
        qp.lg[0].dot(qp.u_nom) >= qp.rhs[0] && qp.lg[1].dot(qp.u_nom) >= qp.rhs[1];
    EXPECT_EQ(s.modified, !nominal_safe);
    if (nominal_safe) {
      EXPECT_EQ(s.u, qp.u_nom);
    }
  }
}

// A barrier with no input authority (L_g psi1 = 0, as at theta = 0) that is violated: the exact
// QP is infeasible; the relaxed one leaves u at u_nom and reports the violation.
TEST(FblBarrierQp, RowWithoutAuthorityIsRelaxedNotFatal) {
  BarrierQp qp;
  qp.u_nom = Eigen::Vector4d(0.01, -0.02, 0.03, 1e-4);
  qp.rows = 2;
  qp.lg[0].setZero();
  qp.rhs[0] = 0.4;
  qp.lg[1] = Eigen::Vector4d(0, 6, 0, 0);
  qp.rhs[1] = 0.0;  // needs fy >= 0
  BarrierQpSolution s;
  solve_barrier_qp(qp, s);
  EXPECT_TRUE(s.relaxed);
  EXPECT_NEAR(s.max_violation, 0.4, 1e-12);
  EXPECT_NEAR(s.u[0], 0.01, 1e-12);
  EXPECT_NEAR(s.u[1], 0.0, 1e-6);  // row 1 is satisfiable and still (almost exactly) enforced
}

}  // namespace
}  // namespace nrtrack::fbl
