// SPDX-License-Identifier: BSD-3-Clause
// core_setup.cpp — see core_setup.hpp.
#include "core_setup.hpp"

#include <stdexcept>
#include <utility>
#include <string>

namespace nrtrack::nr {

CoreSetup::CoreSetup(int ny, int nu, const NewtonFlowSettings& flow) {
  c_.ny = ny;
  c_.nu = nu;
  for (int i = 0; i < ny; ++i) output_is_angle_[i] = flow.output_is_angle(i) ? 1 : 0;
  c_.output_is_angle = output_is_angle_.data();
  c_.period_s = flow.dt;
  c_.alpha_on_inputs = flow.alpha_on == AlphaOn::kInputs ? 1 : 0;
  alpha_ = flow.alpha;
  c_.alpha = alpha_.data();
  if (flow.alpha_matrix) {
    alpha_matrix_ = *flow.alpha_matrix;  // column-major, as the core reads it
    c_.alpha_matrix = alpha_matrix_.data();
  }
  c_.rate_term = flow.rate_term ? NR_CORE_RATE_END_STATE : NR_CORE_RATE_OFF;
  set_inverse(flow.inverse);
  if (flow.cbf) set_barrier(*flow.cbf);
  if (flow.limits) {
    limit_lower_ = flow.limits->lower;
    limit_upper_ = flow.limits->upper;
    c_.limit_lower = limit_lower_.data();
    c_.limit_upper = limit_upper_.data();
  }
}

CoreSetup::CoreSetup(int ny, int nu, const JacobianInverseSettings& inverse) {
  c_.ny = ny;
  c_.nu = nu;
  set_inverse(inverse);
}

CoreSetup::CoreSetup(const IntegralCbfSettings& cbf) {
  c_.nu = static_cast<int>(cbf.lower.size());
  set_barrier(cbf);
}

void CoreSetup::set_inverse(const JacobianInverseSettings& inverse) {
  c_.singular_threshold = inverse.singular_threshold;
  c_.pinv_damping = inverse.pinv_damping;
  c_.regularization = inverse.regularization;
}

void CoreSetup::set_barrier(const IntegralCbfSettings& cbf) {
  lower_ = cbf.lower;
  upper_ = cbf.upper;
  gamma_ = cbf.gamma;
  switch_ = cbf.switch_value;
  c_.cbf = 1;
  c_.cbf_both_bounds = cbf.both_bounds ? 1 : 0;
  c_.cbf_lower = lower_.data();
  c_.cbf_upper = upper_.data();
  c_.cbf_gamma = gamma_.data();
  c_.cbf_switch = switch_.data();
}

void CoreSetup::predict_with(const sdk::Vehicle& vehicle, const Horizon& horizon, RateTerm rate) {
  const int nt = vehicle.nu() + (rate == RateTerm::kSensitivity ? 1 : 0);
  if (vehicle.nx() > kMaxStates || vehicle.nu() > kMaxChannels || vehicle.ny() > kMaxChannels ||
      nt > NR_CORE_MAX_NT)
    throw std::invalid_argument("the nr predictor handles at most " + std::to_string(kMaxStates) +
                                " states, " + std::to_string(kMaxChannels) +
                                " inputs and outputs and " + std::to_string(NR_CORE_MAX_NT) +
                                " tangent directions");
  vehicle_.emplace(vehicle);
  c_.nx = vehicle.nx();
  c_.nu = vehicle.nu();
  c_.ny = vehicle.ny();
  for (int i = 0; i < c_.ny; ++i) output_state_[i] = vehicle.output_state(i);
  c_.output_state = output_state_.data();
  for (int j = 0; j < c_.nu; ++j) input_seed_[j * c_.nu + j] = 1.0;  // identity, then zeros
  c_.input_seed = input_seed_.data();
  const nrtrack_vehicle_model& model = vehicle.model();
  c_.f = model.vt->f;
  c_.jvp = model.vt->jvp;
  c_.model = model.self;
  c_.rk4 = horizon.integrator == Integrator::kRk4 ? 1 : 0;
  c_.steps = horizon.steps;
  c_.step_s = horizon.step_s;
  c_.rate_term = rate == RateTerm::kSensitivity ? NR_CORE_RATE_SENSITIVITY
                 : rate == RateTerm::kEndState  ? NR_CORE_RATE_END_STATE
                                                : NR_CORE_RATE_OFF;
  // Compile-time sizes for the shipped shapes: measured 15-25 % faster on the blimp paper config
  // than the generic core, whose block passes run over runtime lengths.
  step_ = &nrtrack_nr_core_step;
  predict_ = &nrtrack_nr_core_predict;
  if (c_.nu == 4 && c_.ny == 4) {
    if (c_.nx == 12 && nt == 4) step_ = &nrtrack_nr_core_12x4_step, predict_ = &nrtrack_nr_core_12x4_predict;
    if (c_.nx == 12 && nt == 5) step_ = &nrtrack_nr_core_12x5_step, predict_ = &nrtrack_nr_core_12x5_predict;
    if (c_.nx == 9 && nt == 4) step_ = &nrtrack_nr_core_9x4_step, predict_ = &nrtrack_nr_core_9x4_predict;
    if (c_.nx == 9 && nt == 5) step_ = &nrtrack_nr_core_9x5_step, predict_ = &nrtrack_nr_core_9x5_predict;
  }
}

void CoreSetup::predict_with(Predictor& predictor) {
  if (!vehicle_) throw std::logic_error("nr: a predictor replaces the vehicle's, not its sizes: predict_with(vehicle, ...) first");
  predictor_ = &predictor;
  prediction_.resize(c_.ny, c_.nu);
  c_.predict = &CoreSetup::call_predictor;
  c_.predictor = this;
}

void CoreSetup::model_failed(const CoreWork& work) const {
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  if (work.model_directions > 0) vehicle_->fail_jvp(work.model_directions, work.model_result);
  vehicle_->fail("f", work.model_result);
}

// The predictor's exceptions stop here (the core is C).
int CoreSetup::call_predictor(void* self, const double* x, const double* u, double* y, double* J,
                              double* rate) {
  auto* s = static_cast<CoreSetup*>(self);
  try {
    Prediction& p = s->prediction_;
    s->predictor_->predict(x, u, p);
    const int ny = s->c_.ny, nu = s->c_.nu;
    for (int i = 0; i < ny; ++i) {
      y[i] = p.y(i);
      rate[i] = p.rate(i);
      for (int j = 0; j < nu; ++j) J[i + ny * j] = p.J(i, j);
    }
    return 0;
  } catch (...) {
    s->error_ = std::current_exception();
    return 1;
  }
}

}  // namespace nrtrack::nr
