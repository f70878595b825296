// SPDX-License-Identifier: BSD-3-Clause
// projection_qp.cpp — Goldfarb-Idnani dual active set for min 1/2 |x - x0|^2, A x >= b.
//
// With the Hessian the identity, the method's factor J (J^T J = H^-1) starts as the identity and
// stays orthogonal; the active normals N satisfy J^T N = [R; 0] with R upper triangular. Adding
// a row rotates the trailing columns of J (Givens) so its new column of R is triangular; dropping
// one removes its column of R and rotates the Hessenberg remainder back. Rows are normalised to
// unit length first, so every tolerance below is in units of x.
#include "projection_qp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace nrtrack::fbl {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A row shorter than this (relative to the longest) cannot move x: it is a constant test 0 >= b.
constexpr double kZeroRow = 1e-14;
// Residual below which a row counts as satisfied, relative to the size of x and b.
constexpr double kFeasibility = 1e-11;
// |z|^2 below this: the new row lies in the span of the active ones.
constexpr double kDependent = 1e-24;
// Dual direction entries below this do not limit the step.
constexpr double kDualPositive = 1e-13;

struct Givens {
  double c, s;
  // The rotation taking (a, b) to (hypot(a, b), 0).
  static Givens zeroing(double a, double b, double& h) {
    h = std::hypot(a, b);
    return {a / h, b / h};
  }
  void apply(double& y, double& w) const {
    const double ny = c * y + s * w;
    w = -s * y + c * w;
    y = ny;
  }
};

class ActiveSet {
 public:
  explicit ActiveSet(int n) : n_(n) {
    for (int k = 0; k < n; ++k)
      for (int i = 0; i < n; ++i) j_[k][i] = i == k ? 1.0 : 0.0;
  }

  int size() const { return q_; }
  int row(int j) const { return rows_[j]; }
  double multiplier(int j) const { return u_[j]; }
  bool contains(int i) const { return in_set_[i]; }

  // d = J^T a, the row in the current orthogonal basis.
  void to_basis(const double* a, double* d) const {
    for (int k = 0; k < n_; ++k) {
      double s = 0.0;
      for (int i = 0; i < n_; ++i) s += j_[k][i] * a[i];
      d[k] = s;
    }
  }
  // Primal direction z = J2 d2 (the part of the row outside the active span) and |z|^2.
  double primal_direction(const double* d, double* z) const {
    for (int i = 0; i < n_; ++i) z[i] = 0.0;
    double norm2 = 0.0;
    for (int k = q_; k < n_; ++k) {
      norm2 += d[k] * d[k];
      for (int i = 0; i < n_; ++i) z[i] += d[k] * j_[k][i];
    }
    return norm2;
  }
  // Dual direction r = R^-1 d1: how the active multipliers change per unit of the new one.
  void dual_direction(const double* d, double* r) const {
    for (int j = q_ - 1; j >= 0; --j) {
      double s = d[j];
      for (int l = j + 1; l < q_; ++l) s -= r_[j][l] * r[l];
      r[j] = s / r_[j][j];
    }
  }
  void shift_multipliers(double t, const double* r) {
    for (int j = 0; j < q_; ++j) u_[j] -= t * r[j];
  }

  // Appends row `i` with multiplier `u`; `d` = J^T a_i (overwritten).
  void add(int i, double u, double* d) {
    for (int k = n_ - 1; k > q_; --k) {
      if (d[k] == 0.0) continue;
      double h;
      const Givens g = Givens::zeroing(d[k - 1], d[k], h);
      d[k - 1] = h;
      d[k] = 0.0;
      for (int e = 0; e < n_; ++e) g.apply(j_[k - 1][e], j_[k][e]);
    }
    for (int e = 0; e <= q_; ++e) r_[e][q_] = d[e];
    rows_[q_] = i;
    u_[q_] = u;
    in_set_[i] = true;
    ++q_;
  }

  // Removes the active row at position `pos`.
  void drop(int pos) {
    in_set_[rows_[pos]] = false;
    for (int col = pos; col < q_ - 1; ++col) {
      for (int e = 0; e <= col + 1; ++e) r_[e][col] = r_[e][col + 1];
      rows_[col] = rows_[col + 1];
      u_[col] = u_[col + 1];
    }
    for (int k = pos; k < q_ - 1; ++k) {
      double h;
      const Givens g = Givens::zeroing(r_[k][k], r_[k + 1][k], h);
      r_[k][k] = h;
      r_[k + 1][k] = 0.0;
      for (int col = k + 1; col < q_ - 1; ++col) g.apply(r_[k][col], r_[k + 1][col]);
      for (int e = 0; e < n_; ++e) g.apply(j_[k][e], j_[k + 1][e]);
    }
    --q_;
  }

 private:
  int n_;
  int q_ = 0;
  double j_[kQpMaxVars][kQpMaxVars];     // columns of J: j_[k] is column k
  double r_[kQpMaxVars][kQpMaxVars] = {};  // upper triangle used
  double u_[kQpMaxVars] = {};
  int rows_[kQpMaxVars] = {};
  bool in_set_[kQpMaxRows] = {};
};

double dot(const double* a, const double* b, int n) {
  double s = 0.0;
  for (int i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

}  // namespace

void solve_projection(const ProjectionProblem& p, ProjectionResult& out) {
  const int n = p.n, m = p.m;
  double an[kQpMaxRows][kQpMaxVars], bn[kQpMaxRows], norm[kQpMaxRows];
  bool constant_row[kQpMaxRows];

  out = ProjectionResult{};
  for (int i = 0; i < n; ++i) out.x[i] = p.x0[i];

  double longest = 0.0;
  for (int i = 0; i < m; ++i) {
    norm[i] = std::sqrt(dot(p.a[i], p.a[i], n));
    longest = std::max(longest, norm[i]);
  }
  const double zero_row = kZeroRow * std::max(1.0, longest);
  for (int i = 0; i < m; ++i) {
    constant_row[i] = norm[i] <= zero_row;
    if (constant_row[i]) {
      // 0 >= b_i: no x can change the verdict.
      if (p.b[i] > kFeasibility * (1.0 + std::fabs(p.b[i]))) {
        out.status = QpStatus::kInfeasible;
        return;
      }
      continue;
    }
    for (int k = 0; k < n; ++k) an[i][k] = p.a[i][k] / norm[i];
    bn[i] = p.b[i] / norm[i];
  }

  ActiveSet set(n);
  double* x = out.x;
  double d[kQpMaxVars], z[kQpMaxVars], r[kQpMaxVars];
  const int max_iterations = 4 * (m + n) + 8;  // never reached in practice; guards cycling

  auto finish = [&](QpStatus status) {
    out.status = status;
    out.active = set.size();
    for (int j = 0; j < set.size(); ++j) out.lambda[set.row(j)] = set.multiplier(j) / norm[set.row(j)];
  };

  for (;;) {
    // Step 1: the most violated inactive row (in distance units).
    double x_size = 0.0;
    for (int i = 0; i < n; ++i) x_size = std::max(x_size, std::fabs(x[i]));
    int add = -1;
    double worst = 0.0;
    for (int i = 0; i < m; ++i) {
      if (constant_row[i] || set.contains(i)) continue;
      const double s = dot(an[i], x, n) - bn[i];
      if (s < -kFeasibility * (1.0 + std::fabs(bn[i]) + x_size) && s < worst) {
        worst = s;
        add = i;
      }
    }
    if (add < 0) return finish(QpStatus::kOptimal);

    // Step 2: move towards satisfying row `add`, dropping rows whose multipliers reach zero.
    double slack = worst;
    double u_add = 0.0;
    for (;;) {
      if (++out.iterations > max_iterations) return finish(QpStatus::kIterationLimit);
      set.to_basis(an[add], d);
      const double z2 = set.primal_direction(d, z);
      set.dual_direction(d, r);

      double t_dual = kInf;  // largest step keeping every active multiplier >= 0
      int limiting = -1;
      for (int j = 0; j < set.size(); ++j)
        if (r[j] > kDualPositive) {
          const double t = set.multiplier(j) / r[j];
          if (t < t_dual) {
            t_dual = t;
            limiting = j;
          }
        }
      const double t_primal = z2 > kDependent ? -slack / z2 : kInf;  // makes row `add` tight

      if (t_primal == kInf && t_dual == kInf) return finish(QpStatus::kInfeasible);
      if (t_primal == kInf) {
        // Row `add` is in the span of the active rows: only the multipliers move.
        set.shift_multipliers(t_dual, r);
        u_add += t_dual;
        set.drop(limiting);
        continue;
      }
      const double t = std::min(t_primal, t_dual);
      for (int i = 0; i < n; ++i) x[i] += t * z[i];
      set.shift_multipliers(t, r);
      u_add += t;
      if (t_primal <= t_dual) {
        set.add(add, u_add, d);
        break;
      }
      set.drop(limiting);
      slack = dot(an[add], x, n) - bn[add];
    }
  }
}

}  // namespace nrtrack::fbl
