// SPDX-License-Identifier: BSD-3-Clause
// nr_controller.cpp — construction, reset, limits and counters of NrController. The tick itself
// is in nr_step.cpp.
#include "nr_controller.hpp"

#include "finite_difference_predictor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nrtrack::nr {
NrController::NrController(const sdk::Params& params, const sdk::Vehicle& vehicle)
    : NrController(config_from_params(params), vehicle) {}

NrController::NrController(const NrConfig& config, const sdk::Vehicle& vehicle)
    : vehicle_(vehicle),
      setup_(resolve(config, vehicle)),
      core_(std::make_unique<CoreSetup>(vehicle.ny(), vehicle.nu(), setup_.flow)),
      work_(make_core_work()) {
  core_->predict_with(vehicle, setup_.horizon, setup_.predictor_rate);
  if (setup_.jacobian == JacobianMethod::kFiniteDifference) {
    finite_differences_ = std::make_unique<FiniteDifferencePredictor>(
        vehicle, setup_.horizon, setup_.predictor_rate, setup_.fd_step);
    core_->predict_with(*finite_differences_);
  }
  u_.setZero(vehicle.nu());
  r_.setZero(vehicle.ny());
  rdot_.setZero(vehicle.ny());
  if (setup_.initial_input) u_ = *setup_.initial_input;
}

std::string NrController::channel(const char* const* names, const char* letter, int i, double value) {
  return (names && names[i] ? std::string(names[i]) : letter + ("[" + std::to_string(i) + "]")) +
         " = " + std::to_string(value);
}

void NrController::reset(double /*t*/, const double* x, const double* u0) {
  ChannelVector start(vehicle_.nu());
  if (setup_.initial_input) {
    start = *setup_.initial_input;
  } else if (u0) {
    start = Eigen::Map<const Eigen::VectorXd>(u0, vehicle_.nu());
  } else {
    // Rest at the current outputs: for the quadrotor the hover thrust, for the blimp zero.
    ChannelVector y(vehicle_.ny());
    for (int i = 0; i < vehicle_.ny(); ++i) y(i) = x[vehicle_.output_state(i)];
    StateVector x_rest(vehicle_.nx());
    vehicle_.equilibrium(y.data(), x_rest.data(), start.data());
  }
  // A NaN held input would make every later step fail.
  if (core_->set_input(start.data(), u_.data()) == NR_CORE_BAD_INPUT) {
    int j = 0;
    while (j + 1 < vehicle_.nu() && std::isfinite(start(j))) ++j;
    throw std::runtime_error("nr: the initial input is not finite (" +
                             channel(vehicle_.info().input_names, "u", j, start(j)) + ")");
  }
  ticks_ = damped_pinv_ = cbf_active_ = clamped_ = 0;
}

Prediction NrController::prediction() const {
  const int ny = vehicle_.ny(), nu = vehicle_.nu();
  Prediction p;
  p.resize(ny, nu);
  for (int i = 0; i < ny; ++i) {
    p.y(i) = work_->y[i];
    p.rate(i) = work_->rate[i];
    for (int j = 0; j < nu; ++j) p.J(i, j) = work_->J[i + ny * j];
  }
  return p;
}

void NrController::input_limits(double* lo, double* hi) const {
  const auto& cbf = setup_.flow.cbf;
  const auto& clamp = setup_.flow.limits;
  for (int i = 0; i < vehicle_.nu(); ++i) {
    lo[i] = clamp ? clamp->lower(i) : cbf ? cbf->lower(i) : -INFINITY;
    hi[i] = clamp ? clamp->upper(i) : cbf ? cbf->upper(i) : INFINITY;
  }
}

int NrController::counters(nrtrack_counter* out, int max) const {
  const nrtrack_counter all[] = {
      {"ticks", ticks_}, {"damped_pinv", damped_pinv_}, {"cbf_active", cbf_active_},
      {"clamped", clamped_}};
  const int n = static_cast<int>(sizeof(all) / sizeof(all[0]));
  for (int i = 0; i < std::min(n, max); ++i) out[i] = all[i];
  return n;
}

}  // namespace nrtrack::nr
