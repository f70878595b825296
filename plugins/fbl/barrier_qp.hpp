// SPDX-License-Identifier: BSD-3-Clause
// barrier_qp.hpp — the CBF filter: the input closest to the FBL input that satisfies the
// barrier rows and, optionally, an input box,
//
//   minimise |mu - u_nom|^2   s.t.   lg_i . mu >= rhs_i (barriers),  lo <= mu <= hi (box).
//
// Solved exactly (projection_qp). When the rows are inconsistent (e.g. L_g psi1 = 0 with the
// barrier violated, or a barrier against the box) the run goes on: the barrier rows get slacks
// s >= rhs - lg . mu priced at slack_weight |s|^2, the box stays hard, and the result is the
// least-violating input at that price. The original solved this with Gurobi and exited on
// infeasibility (docs/original-code.md#fbl-qp).
#pragma once

#include "fbl_config.hpp"

#include <Eigen/Core>

namespace nrtrack::fbl {

inline constexpr int kMaxBarrierRows = 2;

struct BarrierQp {
  Eigen::Vector4d u_nom = Eigen::Vector4d::Zero();
  int rows = 0;  // barrier rows used, <= kMaxBarrierRows
  Eigen::Vector4d lg[kMaxBarrierRows];
  double rhs[kMaxBarrierRows] = {};
  bool box = false;
  Eigen::Vector4d lower, upper;
  double slack_weight = 1e6;
};

struct BarrierQpSolution {
  Eigen::Vector4d u;
  bool modified = false;       // u differs from u_nom (a barrier or the box was active)
  bool relaxed = false;        // the exact QP was infeasible; slacks were used
  double max_violation = 0.0;  // max_i (rhs_i - lg_i . u)^+, 0 unless relaxed
  int iterations = 0;
};

void solve_barrier_qp(const BarrierQp& qp, BarrierQpSolution& out);

}  // namespace nrtrack::fbl
