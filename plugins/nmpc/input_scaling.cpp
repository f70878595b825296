// SPDX-License-Identifier: BSD-3-Clause
// input_scaling.cpp — Gauss-Newton diagonal of the linearised shooting problem.
#include "input_scaling.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace nrtrack::nmpc {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// One integrator step of x' = A x + B u, as the shooting takes it.
void discretise(const NmpcConfig& c, const MatrixXd& A, const MatrixXd& B, MatrixXd& Ad,
                MatrixXd& Bd) {
  const double h = c.step_s;
  const MatrixXd I = MatrixXd::Identity(A.rows(), A.cols());
  if (c.integrator == Integrator::kEuler) {
    Ad = I + h * A;
    Bd = h * B;
    return;
  }
  const MatrixXd hA = h * A, hA2 = hA * hA, hA3 = hA2 * hA;
  Ad = I + hA + hA2 / 2.0 + hA3 / 6.0 + hA3 * hA / 24.0;
  Bd = h * (I + hA / 2.0 + hA2 / 6.0 + hA3 / 24.0) * B;
}

}  // namespace

InputScaling curvature_scaling(const NmpcConfig& c, const sdk::Vehicle& v) {
  const int nx = v.nx(), nu = v.nu(), ny = v.ny(), N = c.horizon_steps;
  std::vector<double> y0(ny, 0.0), xe(nx), ue(nu);
  v.equilibrium(y0.data(), xe.data(), ue.data());
  MatrixXd A(nx, nx), B(nx, nu), Ad, Bd;
  v.jacobian(xe.data(), ue.data(), nullptr, A.data(), B.data());
  discretise(c, A, B, Ad, Bd);

  const bool model_rates = c.rate_states.empty();
  // Weighted squared residual of a state perturbation dx (with input perturbation du feeding
  // the model-rate term) at a node of weight s.
  auto node_weight = [&](const VectorXd& dx, const VectorXd& du, double s) {
    double w = 0.0;
    const VectorXd rate = A * dx + B * du;
    for (int j = 0; j < ny; ++j) {
      const int os = v.output_state(j);
      w += c.q_output[j] * dx[os] * dx[os];
      const double r = model_rates ? rate[os] : dx[c.rate_states[j]];
      w += c.q_output_rate[j] * r * r;
    }
    for (int k = 0; k < nx; ++k) w += c.q_state[k] * dx[k] * dx[k];
    return s * w;
  };

  InputScaling out;
  out.center.assign(N * nu, 0.0);
  out.scale.assign(N * nu, 1.0);
  VectorXd dx(nx), du(nu), zero_u = VectorXd::Zero(nu), zero_x = VectorXd::Zero(nx);
  for (int k = 0; k < nu; ++k) {
    const double lo = c.input_lower[k], hi = c.input_upper[k];
    const bool boxed = std::isfinite(lo) && std::isfinite(hi) && hi > lo;
    const double center = boxed ? 0.5 * (lo + hi) : 0.0;
    const double fallback = boxed ? 0.5 * (hi - lo) : 1.0;
    du = zero_u;
    du[k] = 1.0;
    for (int i = 0; i < N; ++i) {
      // U_i's own node: its model-rate term (nodes 1..N-1) and the input weight.
      double H = c.r_input[k];
      if (i >= 1 && model_rates) H += node_weight(zero_x, du, 1.0);
      dx = Bd.col(k);
      for (int m = i + 1; m <= N; ++m) {
        const double s = m == N ? c.terminal_scale : 1.0;
        // Node m's rate uses U_m; only the terminal node reuses U_{N-1} = U_i when i = N-1.
        H += node_weight(dx, m == N && i == N - 1 ? du : zero_u, s);
        dx = Ad * dx;
      }
      out.center[i * nu + k] = center;
      out.scale[i * nu + k] = H > 0 && std::isfinite(H) ? 1.0 / std::sqrt(2.0 * H) : fallback;
    }
  }
  return out;
}

}  // namespace nrtrack::nmpc
