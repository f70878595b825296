// SPDX-License-Identifier: BSD-3-Clause
// finite_difference_predictor.hpp — the `jacobian: finite_difference` option: the same lookahead
// integration, differentiated by central differences of whole predictions instead of forward
// mode. Slower (2 nu + 1 predictions, + 2 for the rate term by sensitivity) and only accurate to about
// fd_step^2; kept to cross-check the exact predictor and to mirror the originals' dead-code path.
#pragma once

#include "prediction.hpp"

#include <nrtrack/sdk/controller.hpp>
#include <nrtrack/sdk/integrator.hpp>

#include <array>

namespace nrtrack::nr {

class FiniteDifferencePredictor final : public Predictor {
 public:
  // `step`: the perturbation of each input (its own unit) and of the state along f(x, u)
  // (normalised direction, in the state's units).
  FiniteDifferencePredictor(const sdk::Vehicle& vehicle, const Horizon& horizon, RateTerm rate,
                            double step);
  void predict(const double* x, const double* u, Prediction& out) override;

 private:
  // Outputs after the lookahead from x with u held, values only.
  void outputs_after_lookahead(const double* x, const double* u, double* y);

  sdk::Vehicle vehicle_;
  Horizon horizon_;
  int nx_, nu_, ny_;
  RateTerm rate_;
  double step_;
  sdk::ExplicitIntegrator<> stepper_;  // the stage workspace, sized once
  std::array<int, kMaxChannels> outputs_{};
  StateVector state_, k_, shifted_, end_state_;
  ChannelVector perturbed_u_, y_plus_, y_minus_;
};

}  // namespace nrtrack::nr
