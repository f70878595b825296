// SPDX-License-Identifier: BSD-3-Clause
// barrier_qp.cpp — exact CBF-QP with a penalised-slack fallback, both as projections.
#include "barrier_qp.hpp"

#include "projection_qp.hpp"

#include <algorithm>
#include <cmath>

namespace nrtrack::fbl {
namespace {

// Box rows mu_k >= lo_k and -mu_k >= -hi_k on the first four variables.
void add_box_rows(const BarrierQp& qp, ProjectionProblem& p) {
  for (int k = 0; k < kOutputs; ++k) {
    p.a[p.m][k] = 1.0;
    p.b[p.m++] = qp.lower[k];
    p.a[p.m][k] = -1.0;
    p.b[p.m++] = -qp.upper[k];
  }
}

// min |mu - u_nom|^2 s.t. the rows: variables mu only.
void build_exact(const BarrierQp& qp, ProjectionProblem& p) {
  p = ProjectionProblem{};
  p.n = kOutputs;
  for (int k = 0; k < kOutputs; ++k) p.x0[k] = qp.u_nom[k];
  for (int i = 0; i < qp.rows; ++i) {
    for (int k = 0; k < kOutputs; ++k) p.a[p.m][k] = qp.lg[i][k];
    p.b[p.m++] = qp.rhs[i];
  }
  if (qp.box) add_box_rows(qp, p);
}

// min |mu - u_nom|^2 + rho |s|^2 s.t. lg_i . mu + s_i >= rhs_i and the box. With w = sqrt(rho) s
// the objective is |(mu, w) - (u_nom, 0)|^2, a projection again, with rows [lg_i, e_i / sqrt(rho)].
void build_relaxed(const BarrierQp& qp, ProjectionProblem& p) {
  p = ProjectionProblem{};
  p.n = kOutputs + qp.rows;
  for (int k = 0; k < kOutputs; ++k) p.x0[k] = qp.u_nom[k];
  const double slack_scale = 1.0 / std::sqrt(qp.slack_weight);
  for (int i = 0; i < qp.rows; ++i) {
    for (int k = 0; k < kOutputs; ++k) p.a[p.m][k] = qp.lg[i][k];
    p.a[p.m][kOutputs + i] = slack_scale;
    p.b[p.m++] = qp.rhs[i];
  }
  if (qp.box) add_box_rows(qp, p);
}

}  // namespace

void solve_barrier_qp(const BarrierQp& qp, BarrierQpSolution& out) {
  ProjectionProblem problem;
  ProjectionResult result;
  build_exact(qp, problem);
  solve_projection(problem, result);
  out.relaxed = result.status != QpStatus::kOptimal;
  out.iterations = result.iterations;
  if (out.relaxed) {
    build_relaxed(qp, problem);
    solve_projection(problem, result);
    out.iterations += result.iterations;
    // Cannot fail with a non-empty box (the slacks make every barrier row satisfiable), but if
    // rounding ever made it, the clipped nominal input is still a sensible command.
    if (result.status != QpStatus::kOptimal)
      for (int k = 0; k < kOutputs; ++k)
        result.x[k] = qp.box ? std::clamp(qp.u_nom[k], qp.lower[k], qp.upper[k]) : qp.u_nom[k];
  }
  for (int k = 0; k < kOutputs; ++k) out.u[k] = result.x[k];
  out.modified = result.active > 0 || out.relaxed;
  out.max_violation = 0.0;
  if (out.relaxed)
    for (int i = 0; i < qp.rows; ++i)
      out.max_violation = std::max(out.max_violation, qp.rhs[i] - qp.lg[i].dot(out.u));
}

}  // namespace nrtrack::fbl
