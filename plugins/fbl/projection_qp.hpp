// SPDX-License-Identifier: BSD-3-Clause
// projection_qp.hpp — exact solver for the Euclidean projection onto a polyhedron,
//
//   minimise  1/2 |x - x0|^2   subject to   a_i . x >= b_i,  i < m,
//
// by the dual active-set method of Goldfarb and Idnani (1983) specialised to an identity
// Hessian. It starts from the unconstrained minimiser x0 (the FBL input) and adds the most
// violated row at a time, so a QP whose nominal point is already safe costs one pass over the
// rows, and one with a single active barrier costs one rank-one step. Fixed-capacity storage:
// nothing allocates. Any positive-diagonal Hessian reduces to this one by scaling x (see
// barrier_qp.cpp).
//
// Infeasibility is detected exactly in the sense of the method: a violated row that is a
// non-positive combination of the active ones proves the rows inconsistent.
#pragma once

namespace nrtrack::fbl {

inline constexpr int kQpMaxVars = 8;
inline constexpr int kQpMaxRows = 16;

struct ProjectionProblem {
  int n = 0;  // variables, <= kQpMaxVars
  int m = 0;  // rows, <= kQpMaxRows
  double x0[kQpMaxVars] = {};
  double a[kQpMaxRows][kQpMaxVars] = {};
  double b[kQpMaxRows] = {};
};

// kIterationLimit guards against cycling through degenerate rows; it is not expected and the
// caller treats it like kInfeasible.
enum class QpStatus { kOptimal, kInfeasible, kIterationLimit };

struct ProjectionResult {
  QpStatus status = QpStatus::kOptimal;
  double x[kQpMaxVars] = {};       // the minimiser (kOptimal); the last iterate otherwise
  double lambda[kQpMaxRows] = {};  // KKT multipliers: x - x0 = sum lambda_i a_i, lambda >= 0
  int active = 0;                  // rows in the final active set
  int iterations = 0;              // rows added or dropped
};

void solve_projection(const ProjectionProblem& problem, ProjectionResult& result);

}  // namespace nrtrack::fbl
