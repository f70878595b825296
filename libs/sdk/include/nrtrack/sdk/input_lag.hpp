// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sdk/input_lag.hpp — the actuators' response between a command and the vehicle: a
// first-order lag per input, a' = (u - a) / tau (tau = 0: the command acts at once). A vehicle
// plugin that derives from InputLag publishes its `input_lag` parameter
// (nrtrack_vehicle_vtable::input_lag); the simulated plant and identify's windows fly it as
// ActuatorLag states appended to the vehicle's in the integrated block, so the one integrator
// (integrator.hpp) steps them with the vehicle's state at the same step. Controllers do not see it.
#pragma once

#include <nrtrack/sdk/params.hpp>
#include <nrtrack/sdk/vehicle_model.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace nrtrack::sdk {

// Plugin side: the lag read from the vehicle's `input_lag` (nu time constants, s).
template <int NU>
class InputLag {
 public:
  explicit InputLag(const Params& p) : tau_(p.array<NU>("input_lag")) {
    for (int i = 0; i < NU; ++i)
      if (!(tau_[i] >= 0 && std::isfinite(tau_[i])))
        throw ParamError("input_lag", "input " + std::to_string(i + 1) + ": a time constant is >= 0 s");
  }
  void input_lag(double* tau) const {
    for (int i = 0; i < NU; ++i) tau[i] = tau_[i];
  }

 private:
  std::array<double, NU> tau_;
};

// Host side: the filter's part of an integrated block [x (nx); a (nu)]. With no lag at all it
// has no states and the vehicle feels the command itself.
class ActuatorLag {
 public:
  explicit ActuatorLag(std::vector<double> tau) : tau_(std::move(tau)) {
    for (double t : tau_) lags_ = lags_ || t > 0;
  }
  // The lag the vehicle states (none when it states none).
  static ActuatorLag of(const Vehicle& v) {
    std::vector<double> tau(static_cast<size_t>(v.nu()));
    v.input_lag(tau.data());
    return ActuatorLag(std::move(tau));
  }
  bool lags() const { return lags_; }
  // The shortest positive time constant (s), +infinity without a lag: a step of the integrator
  // much longer than it is unstable (RK4: h > 2.78 tau), so a stepper keeps its steps below it.
  double shortest() const {
    double m = std::numeric_limits<double>::infinity();
    for (double t : tau_)
      if (t > 0) m = std::min(m, t);
    return m;
  }
  // The filter's states in the block: nu with a lag, else none.
  int states() const { return lags_ ? static_cast<int>(tau_.size()) : 0; }
  // Before a step: the inputs without a lag take the command at once (their a' is 0).
  void pass_through(const double* u, double* a) const {
    for (size_t i = 0; i < tau_.size(); ++i)
      if (!(tau_[i] > 0)) a[i] = u[i];
  }
  // a' = (u - a) / tau for the state column; for a tangent column (u held), da' = -da / tau.
  void derivative(const double* u, const double* a, double* adot) const {
    for (size_t i = 0; i < tau_.size(); ++i) adot[i] = tau_[i] > 0 ? (u[i] - a[i]) / tau_[i] : 0.0;
  }
  void tangent(const double* da, double* dadot) const {
    for (size_t i = 0; i < tau_.size(); ++i) dadot[i] = tau_[i] > 0 ? -da[i] / tau_[i] : 0.0;
  }

 private:
  std::vector<double> tau_;
  bool lags_ = false;
};

}  // namespace nrtrack::sdk
