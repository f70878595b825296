// SPDX-License-Identifier: BSD-3-Clause
// projection_qp_test.cpp — the dual active-set projection against NLopt's SLSQP on random
// feasible and infeasible instances (including barrier-shaped ones at the blimp's input scale),
// plus the KKT conditions, which certify optimality on their own.
#include "projection_qp.hpp"

#include <gtest/gtest.h>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace nrtrack::fbl {
namespace {

double dot(const double* a, const double* b, int n) {
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

// Stationarity x - x0 = sum lambda_i a_i, lambda >= 0, feasibility, complementarity.
void expect_kkt(const ProjectionProblem& p, const ProjectionResult& r, double tol) {
  ASSERT_EQ(r.status, QpStatus::kOptimal);
  double scale = 1.0;
  for (int i = 0; i < p.n; ++i) scale = std::max(scale, std::fabs(p.x0[i]));
  for (int k = 0; k < p.n; ++k) {
    double g = r.x[k] - p.x0[k];
    for (int i = 0; i < p.m; ++i) g -= r.lambda[i] * p.a[i][k];
    EXPECT_NEAR(g, 0.0, tol * scale) << "stationarity " << k;
  }
  for (int i = 0; i < p.m; ++i) {
    const double norm = std::sqrt(dot(p.a[i], p.a[i], p.n));
    const double s = dot(p.a[i], r.x, p.n) - p.b[i];
    EXPECT_GE(s, -tol * (1 + std::fabs(p.b[i]) + norm * scale)) << "row " << i;
    EXPECT_GE(r.lambda[i], 0.0) << "row " << i;
    EXPECT_NEAR(r.lambda[i] * s, 0.0, tol * (1 + r.lambda[i] * norm) * scale) << "row " << i;
  }
}

struct NloptOutcome {
  std::vector<double> x;
  double max_violation = 0.0;
};

NloptOutcome nlopt_projection(const ProjectionProblem& p) {
  nlopt::opt opt(nlopt::LD_SLSQP, p.n);
  auto objective = [](unsigned n, const double* x, double* grad, void* data) {
    const auto* prob = static_cast<const ProjectionProblem*>(data);
    double f = 0.0;
    for (unsigned i = 0; i < n; ++i) {
      const double d = x[i] - prob->x0[i];
      f += 0.5 * d * d;
      if (grad) grad[i] = d;
    }
    return f;
  };
  struct RowRef {
    const ProjectionProblem* p;
    int i;
  };
  std::vector<RowRef> rows;
  for (int i = 0; i < p.m; ++i) rows.push_back({&p, i});
  auto constraint = [](unsigned n, const double* x, double* grad, void* data) {
    const auto* row = static_cast<const RowRef*>(data);
    if (grad)
      for (unsigned k = 0; k < n; ++k) grad[k] = -row->p->a[row->i][k];
    return row->p->b[row->i] - dot(row->p->a[row->i], x, static_cast<int>(n));
  };
  opt.set_min_objective(objective, const_cast<ProjectionProblem*>(&p));
  for (auto& r : rows) opt.add_inequality_constraint(constraint, &r, 1e-14);
  opt.set_xtol_abs(1e-15);
  opt.set_ftol_abs(1e-18);
  opt.set_maxeval(2000);
  NloptOutcome out;
  out.x.assign(p.x0, p.x0 + p.n);
  double f = 0.0;
  try {
    opt.optimize(out.x, f);
  } catch (const std::exception&) {
    // SLSQP gives up on inconsistent constraints; its last iterate still shows the violation.
  }
  for (int i = 0; i < p.m; ++i)
    out.max_violation = std::max(out.max_violation, p.b[i] - dot(p.a[i], out.x.data(), p.n));
  return out;
}

// Random rows and a point x_f they all admit (some tight), so the instance is feasible.
ProjectionProblem random_feasible(std::mt19937& rng, int n, int m) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> slack(0.0, 1.0);
  ProjectionProblem p;
  p.n = n;
  p.m = m;
  double xf[kQpMaxVars];
  for (int k = 0; k < n; ++k) {
    xf[k] = g(rng);
    p.x0[k] = 2.0 * g(rng);
  }
  for (int i = 0; i < m; ++i) {
    for (int k = 0; k < n; ++k) p.a[i][k] = g(rng);
    p.b[i] = dot(p.a[i], xf, n) - (i % 3 == 0 ? 0.0 : slack(rng));
  }
  return p;
}

// Two barrier-like rows plus the input box, at the blimp's scales (N and N m).
ProjectionProblem random_barrier_instance(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  const double bound[4] = {0.035, 0.035, 0.2, 0.001};
  ProjectionProblem p;
  p.n = 4;
  for (int k = 0; k < 4; ++k) p.x0[k] = 2.0 * bound[k] * g(rng);
  double xf[4];
  for (int k = 0; k < 4; ++k) xf[k] = 0.9 * bound[k] * std::tanh(g(rng));
  for (int i = 0; i < 2; ++i) {
    for (int k = 0; k < 4; ++k) p.a[p.m][k] = (k == 3 ? 30.0 : 6.0) * g(rng);
    p.b[p.m] = dot(p.a[p.m], xf, 4) - 0.01 * std::fabs(g(rng));
    ++p.m;
  }
  for (int k = 0; k < 4; ++k) {
    p.a[p.m][k] = 1.0;
    p.b[p.m++] = -bound[k];
    p.a[p.m][k] = -1.0;
    p.b[p.m++] = -bound[k];
  }
  return p;
}

void expect_matches_nlopt(const ProjectionProblem& p, const ProjectionResult& r) {
  const NloptOutcome ref = nlopt_projection(p);
  ASSERT_LT(ref.max_violation, 1e-8);
  double scale = 1.0;
  for (int k = 0; k < p.n; ++k) scale = std::max(scale, std::fabs(p.x0[k]));
  for (int k = 0; k < p.n; ++k) EXPECT_NEAR(r.x[k], ref.x[k], 1e-7 * scale) << "x[" << k << "]";
}

TEST(FblProjectionQp, MatchesNloptOnRandomFeasibleInstances) {
  std::mt19937 rng(2024);
  int instances = 0;
  for (int n = 1; n <= 6; ++n)
    for (int m = 1; m <= 12; ++m)
      for (int rep = 0; rep < 6; ++rep) {
        const ProjectionProblem p = random_feasible(rng, n, m);
        ProjectionResult r;
        solve_projection(p, r);
        expect_kkt(p, r, 1e-9);
        expect_matches_nlopt(p, r);
        ++instances;
      }
  EXPECT_EQ(instances, 432);
}

TEST(FblProjectionQp, MatchesNloptOnBarrierShapedInstances) {
  std::mt19937 rng(99);
  for (int rep = 0; rep < 300; ++rep) {
    const ProjectionProblem p = random_barrier_instance(rng);
    ProjectionResult r;
    solve_projection(p, r);
    expect_kkt(p, r, 1e-9);
    expect_matches_nlopt(p, r);
  }
}

// Duplicate rows, a degenerate vertex (more tight rows than variables) and a zero row that
// holds: the active set must stay consistent.
TEST(FblProjectionQp, HandlesDegenerateRows) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int rep = 0; rep < 200; ++rep) {
    ProjectionProblem p;
    p.n = 3;
    double xf[3] = {g(rng), g(rng), g(rng)};
    for (int k = 0; k < 3; ++k) p.x0[k] = xf[k] + 3.0 * g(rng);
    for (int i = 0; i < 6; ++i) {  // six rows tight at xf: a degenerate vertex
      for (int k = 0; k < 3; ++k) p.a[i][k] = g(rng);
      p.b[i] = dot(p.a[i], xf, 3);
    }
    for (int k = 0; k < 3; ++k) p.a[6][k] = p.a[0][k];  // duplicate of row 0
    p.b[6] = p.b[0];
    p.b[7] = -1.0;  // zero row, 0 >= -1 holds
    p.m = 8;
    ProjectionResult r;
    solve_projection(p, r);
    expect_kkt(p, r, 1e-9);
    expect_matches_nlopt(p, r);
  }
}

// Random rows with a block of opposing pairs a.x >= c, -a.x >= -c + d (d > 0): no x satisfies
// both. The solver must say so; NLopt's best effort must still violate some row.
TEST(FblProjectionQp, DetectsInfeasibleInstances) {
  std::mt19937 rng(17);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> gap(1e-3, 1.0);
  for (int rep = 0; rep < 300; ++rep) {
    const int n = 2 + rep % 4;
    ProjectionProblem p = random_feasible(rng, n, 1 + rep % 6);
    for (int k = 0; k < n; ++k) {
      p.a[p.m][k] = g(rng);
      p.a[p.m + 1][k] = -p.a[p.m][k];
    }
    p.b[p.m] = g(rng);
    p.b[p.m + 1] = -p.b[p.m] + gap(rng);
    p.m += 2;
    ProjectionResult r;
    solve_projection(p, r);
    EXPECT_EQ(r.status, QpStatus::kInfeasible) << "instance " << rep;
    EXPECT_GT(nlopt_projection(p).max_violation, 1e-6) << "instance " << rep;
  }
  ProjectionProblem zero_row;  // 0 >= 1
  zero_row.n = 2;
  zero_row.m = 1;
  zero_row.b[0] = 1.0;
  ProjectionResult r;
  solve_projection(zero_row, r);
  EXPECT_EQ(r.status, QpStatus::kInfeasible);
}

// Random right-hand sides without a feasible point by construction: whenever the solver claims
// optimality the KKT conditions prove it; whenever it claims infeasibility NLopt cannot find a
// feasible point either.
TEST(FblProjectionQp, ClassifiesRandomInstancesLikeNlopt) {
  std::mt19937 rng(123);
  std::normal_distribution<double> g(0.0, 1.0);
  int infeasible = 0;
  for (int rep = 0; rep < 400; ++rep) {
    ProjectionProblem p;
    p.n = 2 + rep % 3;
    p.m = 3 + rep % 8;
    for (int k = 0; k < p.n; ++k) p.x0[k] = g(rng);
    for (int i = 0; i < p.m; ++i) {
      for (int k = 0; k < p.n; ++k) p.a[i][k] = g(rng);
      p.b[i] = 1.5 * g(rng) + 0.5;
    }
    ProjectionResult r;
    solve_projection(p, r);
    if (r.status == QpStatus::kOptimal) {
      expect_kkt(p, r, 1e-9);
      expect_matches_nlopt(p, r);
    } else {
      EXPECT_EQ(r.status, QpStatus::kInfeasible);
      EXPECT_GT(nlopt_projection(p).max_violation, 1e-7) << "instance " << rep;
      ++infeasible;
    }
  }
  EXPECT_GT(infeasible, 10);  // the sample exercises both outcomes
}

TEST(FblProjectionQp, UnconstrainedMinimiserNeedsNoIterations) {
  ProjectionProblem p;
  p.n = 4;
  p.m = 1;
  p.x0[0] = 1.0;
  p.a[0][0] = 1.0;
  p.b[0] = 0.5;
  ProjectionResult r;
  solve_projection(p, r);
  EXPECT_EQ(r.status, QpStatus::kOptimal);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.x[0], 1.0);
}

}  // namespace
}  // namespace nrtrack::fbl
