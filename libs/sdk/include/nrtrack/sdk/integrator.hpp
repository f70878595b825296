// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sdk/integrator.hpp — the one explicit integrator: explicit Euler or classical RK4 steps
// of z' = g(z) with the input held, over a block that may carry tangents, and the reverse
// (adjoint) pass through the same stages.
//
// The block is nx x (1 + nt), column-major: column 0 the state, columns 1..nt tangents (forward
// sensitivities), as in acados' ERK integrator. Differentiating an explicit Runge-Kutta step
// gives the same step applied to the tangent equation dz' = A dz + B du, because that equation
// is linear in dz; so a derivative that returns [f(x, u) | A dz + B du] for the whole block (a
// vehicle's jvp) makes the tangents the exact derivative of the discrete step, not of the ODE.
//
// Fixed sizes (NX, NT at compile time) keep the workspace inline; kDynamicSize sizes it once at
// construction. step() and adjoint() never allocate.
#pragma once

#include <array>
#include <cassert>
#include <cstddef>
#include <vector>

namespace nrtrack::sdk {

// The numerical scheme; configs name them "euler" and "rk4".
enum class Integrator { kEuler = 0, kRk4 = 1 };

inline constexpr int kMaxStages = 4;

// Butcher tableau of an explicit scheme whose stage s is evaluated at x + a[s] h k_{s-1} (only
// the sub-diagonal of the Butcher matrix is non-zero, as for explicit Euler and classical RK4),
// with the step x + (h / denominator) sum_s weight[s] k_s. Integer weights over one denominator
// form the sum exactly as written, h/6 (k1 + 2 k2 + 2 k3 + k4), whatever the step.
struct ButcherTableau {
  int stages;
  double a[kMaxStages];       // a[0] unused: stage 0 is at x
  double weight[kMaxStages];  // b_s * denominator
  double denominator;
};

constexpr ButcherTableau tableau(Integrator integrator) {
  if (integrator == Integrator::kRk4) return {4, {0.0, 0.5, 0.5, 1.0}, {1.0, 2.0, 2.0, 1.0}, 6.0};
  return {1, {0.0, 0.0, 0.0, 0.0}, {1.0, 0.0, 0.0, 0.0}, 1.0};
}

// Derivative evaluations (stages) per step.
constexpr int stages(Integrator integrator) { return tableau(integrator).stages; }

inline constexpr int kDynamicSize = -1;

namespace detail {

template <int N>
class Workspace {
 public:
  explicit Workspace(int) {}
  double* data() { return v_.data(); }

 private:
  alignas(32) std::array<double, N> v_{};
};

template <>
class Workspace<kDynamicSize> {
 public:
  explicit Workspace(int n) : v_(static_cast<std::size_t>(n), 0.0) {}
  double* data() { return v_.data(); }

 private:
  std::vector<double> v_;
};

}  // namespace detail

// Steps of an nx-state block with nt tangent columns (NX, NT: compile-time sizes or
// kDynamicSize, then given to the constructor).
template <int NX = kDynamicSize, int NT = 0>
class ExplicitIntegrator {
  static constexpr int kSize =
      NX == kDynamicSize || NT == kDynamicSize ? kDynamicSize : NX * (1 + NT);

 public:
  explicit ExplicitIntegrator(int nx = NX, int nt = NT)
      : nx_(nx), size_(nx * (1 + nt)), stage_(size_), k_(size_), sum_(size_) {
    assert(nx > 0 && nt >= 0 && (NX == kDynamicSize || nx == NX) &&
           (NT == kDynamicSize || nt == NT));
  }

  int nx() const { return nx_; }
  int size() const { return kSize == kDynamicSize ? size_ : kSize; }  // nx (1 + nt) doubles

  // One step of length h from `from` to `to` (size() doubles each; the same block for a step in
  // place). deriv(s, z_s, k_s) writes the block's derivative at stage point z_s into k_s (size()
  // doubles); stages come in order s = 0, 1, ... and stage 0 is evaluated at `from` itself. With
  // `first_stage`, stage 0's derivative f(from) is written there and stays (the NMPC keeps it as
  // the node's f) instead of in the workspace.
  template <Integrator I, class Deriv>
  void step(double h, const double* from, double* to, Deriv&& deriv,
            double* first_stage = nullptr) {
    constexpr ButcherTableau t = tableau(I);
    const int n = size();
    double *stage = stage_.data(), *sum = sum_.data();
    double* k = first_stage ? first_stage : k_.data();
    deriv(0, from, k);
    for (int s = 1; s < t.stages; ++s) {
      // Stage s-1's share of the sum and stage s's point, in one pass over the block.
      const double w = t.weight[s - 1], to_stage = t.a[s] * h;
      if (s == 1) {
        for (int i = 0; i < n; ++i) sum[i] = w * k[i], stage[i] = from[i] + to_stage * k[i];
      } else {
        for (int i = 0; i < n; ++i) sum[i] += w * k[i], stage[i] = from[i] + to_stage * k[i];
      }
      k = k_.data();
      deriv(s, static_cast<const double*>(stage), k);
    }
    const double scale = h / t.denominator, w = t.weight[t.stages - 1];
    if (t.stages == 1) {
      for (int i = 0; i < n; ++i) to[i] = from[i] + scale * (w * k[i]);
    } else {
      for (int i = 0; i < n; ++i) to[i] = from[i] + scale * (sum[i] + w * k[i]);
    }
  }

  template <Integrator I, class Deriv>
  void step(double h, double* z, Deriv&& deriv) {
    step<I>(h, z, z, deriv);
  }

  template <class Deriv>
  void step(Integrator integrator, double h, const double* from, double* to, Deriv&& deriv,
            double* first_stage = nullptr) {
    if (integrator == Integrator::kRk4) step<Integrator::kRk4>(h, from, to, deriv, first_stage);
    else step<Integrator::kEuler>(h, from, to, deriv, first_stage);
  }

  template <class Deriv>
  void step(Integrator integrator, double h, double* z, Deriv&& deriv) {
    step(integrator, h, z, z, deriv);
  }

  // The reverse of one step of the state (column 0): from lam = dJ/dx_{n+1} (nx values) to
  // lam_prev = dJ/dx_n. vjp(s, kbar_s, zbar_s) must set zbar_s = A_s^T kbar_s (nx values), with
  // A_s = df/dx at stage point z_s of the forward step (record it in deriv(s, ...)); it may add
  // the input part B_s^T kbar_s to its own gradient, since dJ/du = sum_s B_s^T kbar_s.
  //
  // With z_s = x + a_s h k_{s-1}, k_s = f(z_s, u) and x+ = x + h sum_s b_s k_s, the cotangents
  // kbar_s = dJ/dk_s run backwards: kbar_s = h b_s lam + a_{s+1} h zbar_{s+1}, and
  // dJ/dx = lam + sum_s zbar_s.
  template <Integrator I, class Vjp>
  void adjoint(double h, const double* lam, double* lam_prev, Vjp&& vjp) {
    constexpr ButcherTableau t = tableau(I);
    double *kbar = k_.data(), *zbar = stage_.data();
    for (int r = 0; r < nx_; ++r) lam_prev[r] = lam[r];
    const double scale = h / t.denominator;
    for (int s = t.stages - 1; s >= 0; --s) {
      const double wk = scale * t.weight[s];
      if (s == t.stages - 1) {
        for (int r = 0; r < nx_; ++r) kbar[r] = wk * lam[r];
      } else {
        const double carry = t.a[s + 1] * h;
        for (int r = 0; r < nx_; ++r) kbar[r] = wk * lam[r] + carry * zbar[r];
      }
      vjp(s, static_cast<const double*>(kbar), zbar);
      for (int r = 0; r < nx_; ++r) lam_prev[r] += zbar[r];
    }
  }

  template <class Vjp>
  void adjoint(Integrator integrator, double h, const double* lam, double* lam_prev, Vjp&& vjp) {
    if (integrator == Integrator::kRk4) adjoint<Integrator::kRk4>(h, lam, lam_prev, vjp);
    else adjoint<Integrator::kEuler>(h, lam, lam_prev, vjp);
  }

 private:
  int nx_, size_;
  detail::Workspace<kSize> stage_, k_, sum_;
};

}  // namespace nrtrack::sdk
