// SPDX-License-Identifier: BSD-3-Clause
// nr_controller.hpp — the Newton-Raphson flow tracking controller (docs/nr.md; paper eq. (12)).
//
// Each tick: predict the outputs at t + T from the measured state with the last command held,
// with their exact sensitivities; compare with the reference at t + T; move the command along the
// Newton-Raphson flow, filtered by the integral CBF. The algorithm is the C core,
// core/nr_core.c (its `step` reads in order); this class is its C++ host:
//   nr_step.cpp                    samples the reference and runs the core's step
//   core_setup.hpp                 the core's setup from the resolved configuration
//   finite_difference_predictor    the `jacobian: finite_difference` predictor (C++ only)
//   nr_config.hpp / nr_schema.hpp  parameters
//   forward_sensitivity.hpp, newton_flow.hpp, jacobian_inverse.hpp, integral_cbf.hpp
//                                  the core's parts for C++ callers (tests, benchmarks)
// The class is the C++ side of the `nr` plugin (nr_plugin.cpp) and links into tests as is.
#pragma once

#include "core_setup.hpp"
#include "nr_config.hpp"
#include "prediction.hpp"

#include <nrtrack/sdk/controller.hpp>

#include <memory>
#include <string>

namespace nrtrack::nr {

class NrController {
 public:
  // The plugin's create(): throws sdk::ParamError naming the key on a bad configuration.
  NrController(const sdk::Params& params, const sdk::Vehicle& vehicle);
  NrController(const NrConfig& config, const sdk::Vehicle& vehicle);

  double period() const { return setup_.period_s; }
  // The held input becomes initial_input if configured, else u0, else the vehicle's
  // equilibrium input at the outputs of x (not clamped: the blimp original starts outside its
  // bounds). Counters restart. Throws if that input is not finite.
  void reset(double t, const double* x, const double* u0);
  // One control tick; writes the new command (nu). Allocation-free; throws (keeping the held
  // input) if the reference cannot be sampled, the state is not finite, the vehicle's model or
  // the predictor fails, or the command is not finite.
  void step(double t, const double* x, const sdk::Reference& ref, double* u);
  // The limits every command is clamped into (input_clamp); unclamped, the CBF bounds, or
  // +-infinity without the CBF.
  void input_limits(double* lo, double* hi) const;
  // ticks, damped_pinv (near-singular J), cbf_active (ticks where the barrier corrected),
  // clamped (ticks whose command the limits changed).
  int counters(nrtrack_counter* out, int max) const;

  // Inspection, for logs and tests: the last tick's prediction and flow terms.
  Prediction prediction() const;
  const CoreWork& terms() const { return *work_; }
  const NrSetup& setup() const { return setup_; }
  const ChannelVector& held_input() const { return u_; }

 private:
  // "thrust = nan" (or "u[0] = nan" for a vehicle without names), for messages.
  static std::string channel(const char* const* names, const char* letter, int i, double value);

  sdk::Vehicle vehicle_;
  NrSetup setup_;
  std::unique_ptr<Predictor> finite_differences_;  // jacobian: finite_difference only
  std::unique_ptr<CoreSetup> core_;
  std::unique_ptr<CoreWork> work_;
  ChannelVector u_, r_, rdot_;
  double ticks_ = 0, damped_pinv_ = 0, cbf_active_ = 0, clamped_ = 0;
};

}  // namespace nrtrack::nr
