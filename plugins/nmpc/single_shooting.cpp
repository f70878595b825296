// SPDX-License-Identifier: BSD-3-Clause
// single_shooting.cpp — rollout, node costs and the adjoint pass (see the header for J).
#include "single_shooting.hpp"

#include <cmath>

namespace nrtrack::nmpc {

namespace {

// out += alpha * M^T v for column-major M (rows x cols): one contiguous dot product per column.
void add_transpose_times(const double* M, int rows, int cols, double alpha, const double* v,
                         double* out) {
  for (int c = 0; c < cols; ++c) {
    const double* col = M + c * rows;
    double acc = 0.0;
    for (int r = 0; r < rows; ++r) acc += col[r] * v[r];
    out[c] += alpha * acc;
  }
}

double wrapped(double e) { return std::remainder(e, 2.0 * M_PI); }

}  // namespace

SingleShooting::SingleShooting(const NmpcConfig& config, const sdk::Vehicle& vehicle,
                               const HorizonTargets& targets)
    : c_(config),
      v_(vehicle),
      targets_(targets),
      nx_(vehicle.nx()),
      nu_(vehicle.nu()),
      ny_(vehicle.ny()),
      n_(config.horizon_steps),
      stages_(sdk::stages(config.integrator)),
      h_(config.step_s),
      stepper_(vehicle.nx()) {
  rate_from_model_ = false;
  if (c_.rate_states.empty())
    for (double q : c_.q_output_rate) rate_from_model_ = rate_from_model_ || q != 0.0;
  out_state_.resize(ny_);
  out_angle_.resize(ny_);
  state_angle_.assign(nx_, 0);
  for (int j = 0; j < ny_; ++j) {
    out_state_[j] = vehicle.output_state(j);
    out_angle_[j] = c_.wrap_yaw && vehicle.output_is_angle(j);
    if (out_angle_[j]) state_angle_[out_state_[j]] = 1;
  }
  X_.assign((n_ + 1) * nx_, 0.0);
  f_.assign((n_ + 1) * nx_, 0.0);
  A_.assign(n_ * stages_ * nx_ * nx_, 0.0);
  B_.assign(n_ * stages_ * nx_ * nu_, 0.0);
  term_A_.assign(nx_ * nx_, 0.0);
  term_B_.assign(nx_ * nu_, 0.0);
  gx_.assign((n_ + 1) * nx_, 0.0);
  lam_.assign(nx_, 0.0);
  lam_prev_.assign(nx_, 0.0);
}

void SingleShooting::set_initial_state(const double* x0) {
  for (int k = 0; k < nx_; ++k) X_[k] = x0[k];
}

void SingleShooting::step_forward(int i, const double* u, bool jac) {
  // Stage 0 is f(X_i, U_i), the node's f: the step leaves it in node_f(i).
  stepper_.step(
      c_.integrator, h_, &X_[i * nx_], &X_[(i + 1) * nx_],
      [&](int s, const double* at, double* out) {
        if (jac) v_.jacobian(at, u, out, stage_A(i, s), stage_B(i, s));
        else v_.f(at, u, out);
      },
      node_f(i));
}

double SingleShooting::node_cost(int i, const double* f, const double* A, const double* B,
                                 double scale, double* gx, double* gu) const {
  const double* x = &X_[i * nx_];
  const double* r = targets_.r(i);
  const double* rd = targets_.rdot(i);
  const double* xr = targets_.x_ref(i);
  double J = 0.0;
  for (int j = 0; j < ny_; ++j) {
    const int s = out_state_[j];
    const double q = scale * c_.q_output[j];
    if (q != 0.0) {
      const double e = out_angle_[j] ? wrapped(x[s] - r[j]) : x[s] - r[j];
      J += q * e * e;
      if (gx) gx[s] += 2.0 * q * e;
    }
    const double qr = scale * c_.q_output_rate[j];
    if (qr == 0.0) continue;
    if (!c_.rate_states.empty()) {
      // The original blimp cost: a state (body velocity) against the world-frame rate.
      const int rs = c_.rate_states[j];
      const double e = x[rs] - rd[j];
      J += qr * e * e;
      if (gx) gx[rs] += 2.0 * qr * e;
    } else {
      const double e = f[s] - rd[j];
      J += qr * e * e;
      if (gx) {
        // d f_s / dX is row s of A, d f_s / dU row s of B (column-major: stride nx).
        for (int col = 0; col < nx_; ++col) gx[col] += 2.0 * qr * e * A[col * nx_ + s];
        for (int col = 0; col < nu_; ++col) gu[col] += 2.0 * qr * e * B[col * nx_ + s];
      }
    }
  }
  for (int k = 0; k < nx_; ++k) {
    const double q = scale * c_.q_state[k];
    if (q == 0.0) continue;
    const double e = state_angle_[k] ? wrapped(x[k] - xr[k]) : x[k] - xr[k];
    J += q * e * e;
    if (gx) gx[k] += 2.0 * q * e;
  }
  return J;
}

double SingleShooting::evaluate(const double* U, double* grad) {
  const bool want = grad != nullptr;
  if (want) {
    for (int k = 0; k < n_ * nu_; ++k) grad[k] = 0.0;
    for (double& g : gx_) g = 0.0;
  }
  double J = 0.0;
  for (int i = 0; i < n_; ++i) {
    const double* u = &U[i * nu_];
    double* gu = want ? &grad[i * nu_] : nullptr;
    step_forward(i, u, want);
    // Node i's cost needs f(X_i, U_i) and its Jacobians: the first stage of step i.
    if (i >= 1)
      J += node_cost(i, node_f(i), stage_A(i, 0), stage_B(i, 0), 1.0,
                     want ? &gx_[i * nx_] : nullptr, gu);
    const double* ur = targets_.u_ref(i);
    for (int k = 0; k < nu_; ++k) {
      const double e = u[k] - ur[k];
      J += c_.r_input[k] * e * e;
      if (want) gu[k] += 2.0 * c_.r_input[k] * e;
    }
  }
  if (c_.terminal_scale != 0.0) {
    // The terminal output rate uses the last interval's input, the one that arrives at X_N.
    const double* xN = &X_[n_ * nx_];
    const double* uL = &U[(n_ - 1) * nu_];
    double* fN = node_f(n_);
    if (rate_from_model_) {
      if (want) v_.jacobian(xN, uL, fN, term_A_.data(), term_B_.data());
      else v_.f(xN, uL, fN);
    }
    J += node_cost(n_, fN, term_A_.data(), term_B_.data(), c_.terminal_scale,
                   want ? &gx_[n_ * nx_] : nullptr, want ? &grad[(n_ - 1) * nu_] : nullptr);
  }
  if (!want) return J;

  // Backward pass: lam_i = dJ/dX_i (total), from lam_N = dJ/dX_N down to X_1.
  for (int r = 0; r < nx_; ++r) lam_[r] = gx_[n_ * nx_ + r];
  for (int i = n_ - 1; i >= 0; --i) {
    step_adjoint(i, lam_.data(), lam_prev_.data(), &grad[i * nu_]);
    if (i == 0) break;  // X_0 is fixed
    for (int r = 0; r < nx_; ++r) lam_[r] = lam_prev_[r] + gx_[i * nx_ + r];
  }
  return J;
}

void SingleShooting::step_adjoint(int i, const double* lam, double* lam_prev, double* gu) {
  // Through the stages the forward step recorded: zbar_s = A_s^T kbar_s, dJ/dU_i += B_s^T kbar_s.
  stepper_.adjoint(c_.integrator, h_, lam, lam_prev, [&](int s, const double* kbar, double* zbar) {
    for (int r = 0; r < nx_; ++r) zbar[r] = 0.0;
    add_transpose_times(stage_A(i, s), nx_, nx_, 1.0, kbar, zbar);
    add_transpose_times(stage_B(i, s), nx_, nu_, 1.0, kbar, gu);
  });
}

}  // namespace nrtrack::nmpc
