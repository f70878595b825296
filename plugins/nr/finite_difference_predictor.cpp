// SPDX-License-Identifier: BSD-3-Clause
// finite_difference_predictor.cpp — see finite_difference_predictor.hpp.
#include "finite_difference_predictor.hpp"

#include <cmath>

namespace nrtrack::nr {

FiniteDifferencePredictor::FiniteDifferencePredictor(const sdk::Vehicle& vehicle,
                                                     const Horizon& horizon, RateTerm rate,
                                                     double step)
    : vehicle_(vehicle),
      horizon_(horizon),
      nx_(vehicle.nx()),
      nu_(vehicle.nu()),
      ny_(vehicle.ny()),
      rate_(rate),
      step_(step),
      stepper_(nx_) {
  for (int i = 0; i < ny_; ++i) outputs_[i] = vehicle.output_state(i);
  for (StateVector* v : {&state_, &k_, &shifted_, &end_state_}) v->setZero(nx_);
  perturbed_u_.setZero(nu_);
  y_plus_.setZero(ny_);
  y_minus_.setZero(ny_);
}

void FiniteDifferencePredictor::outputs_after_lookahead(const double* x, const double* u,
                                                        double* y) {
  state_ = Eigen::Map<const Eigen::VectorXd>(x, nx_);
  auto f = [&](int, const double* s, double* ds) { vehicle_.f(s, u, ds); };
  for (int n = 0; n < horizon_.steps; ++n)
    stepper_.step(horizon_.integrator, horizon_.step_s, state_.data(), f);
  for (int i = 0; i < ny_; ++i) y[i] = state_(outputs_[i]);
}

void FiniteDifferencePredictor::predict(const double* x, const double* u, Prediction& out) {
  outputs_after_lookahead(x, u, out.y.data());
  end_state_ = state_;

  for (int j = 0; j < nu_; ++j) {
    perturbed_u_ = Eigen::Map<const Eigen::VectorXd>(u, nu_);
    perturbed_u_(j) = u[j] + step_;
    outputs_after_lookahead(x, perturbed_u_.data(), y_plus_.data());
    perturbed_u_(j) = u[j] - step_;
    outputs_after_lookahead(x, perturbed_u_.data(), y_minus_.data());
    out.J.col(j) = (y_plus_ - y_minus_) / (2.0 * step_);
  }

  out.rate.setZero();
  if (rate_ == RateTerm::kOff) return;
  if (rate_ == RateTerm::kEndState) {
    vehicle_.f(end_state_.data(), u, k_.data());
    for (int i = 0; i < ny_; ++i) out.rate(i) = k_(outputs_[i]);
    return;
  }
  // (dy/dx) f along the unit direction of f, scaled back by |f|: the perturbation stays
  // `step` long whatever the speed.
  vehicle_.f(x, u, k_.data());
  const double speed = k_.norm();
  if (speed == 0.0) return;
  const StateVector direction = k_ / speed;
  const Eigen::Map<const Eigen::VectorXd> x0(x, nx_);
  shifted_ = x0 + step_ * direction;
  outputs_after_lookahead(shifted_.data(), u, y_plus_.data());
  shifted_ = x0 - step_ * direction;
  outputs_after_lookahead(shifted_.data(), u, y_minus_.data());
  out.rate = speed * (y_plus_ - y_minus_) / (2.0 * step_);
}

}  // namespace nrtrack::nr
