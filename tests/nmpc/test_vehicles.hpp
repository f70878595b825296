// SPDX-License-Identifier: BSD-3-Clause
// test_vehicles.hpp — the paper's models made constructible the way VehicleAdapter expects, plus
// a small linear vehicle for the LQ comparison and one that breaks on purpose (NaN).
#pragma once

#include "in_process_vehicle.hpp"

#include <blimp_model.hpp>
#include <quadrotor_model.hpp>

#include <cmath>

namespace nrtrack::test {

struct Blimp : vehicles::BlimpModel {
  Blimp() = default;
  explicit Blimp(const sdk::Params&) {}
};

struct Quadrotor : vehicles::QuadrotorModel {
  Quadrotor() = default;
  explicit Quadrotor(const sdk::Params&) {}
};

inline InProcessVehicle<Blimp> make_blimp() {
  return InProcessVehicle<Blimp>(Blimp(), {6, 7, 8, 11}, {0, 0, 0, 1});
}
inline InProcessVehicle<Quadrotor> make_quadrotor() {
  return InProcessVehicle<Quadrotor>(Quadrotor(), {0, 1, 2, 8}, {0, 0, 0, 1});
}

// Four coupled double integrators: p' = v, v' = u - c v + a (p_next - p), so the LQ problem is
// not decoupled and the adjoint's transposes matter. Outputs are the four positions.
struct LinearVehicle {
  static constexpr int nx = 8, nu = 4, ny = 4;
  static constexpr double kDamping = 0.3, kCoupling = 0.2;
  LinearVehicle() = default;
  explicit LinearVehicle(const sdk::Params&) {}
  // Column-major A (8 x 8) and B (8 x 4) of the same dynamics, for the Riccati reference.
  static void matrices(double* A, double* B) {
    for (int i = 0; i < nx * nx; ++i) A[i] = 0.0;
    for (int i = 0; i < nx * nu; ++i) B[i] = 0.0;
    for (int j = 0; j < 4; ++j) {
      A[(4 + j) * nx + j] = 1.0;                  // p_j' = v_j
      A[(4 + j) * nx + 4 + j] = -kDamping;        // v_j' -= c v_j
      A[j * nx + 4 + j] += -kCoupling;            // - a p_j
      A[((j + 1) % 4) * nx + 4 + j] += kCoupling;  // + a p_{j+1}
      B[j * nx + 4 + j] = 1.0;
    }
  }
  template <class S>
  void f(const S* x, const S* u, S* xdot) const {
    for (int j = 0; j < 4; ++j) {
      xdot[j] = x[4 + j];
      xdot[4 + j] = u[j] - kDamping * x[4 + j] + kCoupling * (x[(j + 1) % 4] - x[j]);
    }
  }
  void equilibrium(const double* y, double* x, double* u) const {
    for (int i = 0; i < nx; ++i) x[i] = i < 4 ? y[i] : 0.0;
    for (int i = 0; i < nu; ++i) u[i] = 0.0;
  }
};

inline InProcessVehicle<LinearVehicle> make_linear() {
  return InProcessVehicle<LinearVehicle>(LinearVehicle(), {0, 1, 2, 3}, {0, 0, 0, 0});
}

// The linear vehicle, except that f is NaN once the first input exceeds 0.5 (sqrt of a negative
// number, times zero so it changes nothing below): the optimiser walks into it when the
// reference asks for a large input. Branch-free, as every model must be.
struct BrittleVehicle : LinearVehicle {
  BrittleVehicle() = default;
  explicit BrittleVehicle(const sdk::Params&) {}
  template <class S>
  void f(const S* x, const S* u, S* xdot) const {
    using std::sqrt;
    LinearVehicle::f(x, u, xdot);
    xdot[0] = xdot[0] + 0.0 * sqrt(0.5 - u[0]);
  }
};

}  // namespace nrtrack::test
