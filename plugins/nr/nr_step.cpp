// SPDX-License-Identifier: BSD-3-Clause
// nr_step.cpp — one tick of the Newton-Raphson flow controller: the reference at the lookahead,
// then the C core's step (core/nr_core.c), whose results become the plugin's errors.
#include "nr_controller.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace nrtrack::nr {

void NrController::step(double t, const double* x, const sdk::Reference& ref, double* u) {
  // The reference at the lookahead time (t + T, or the blimp original's truncated index).
  if (ref.ny() != vehicle_.ny())
    throw std::runtime_error("nr: the reference has the wrong number of outputs");
  if (!ref.sample(t + setup_.reference_lead_s, r_.data(),
                  setup_.rate_term ? rdot_.data() : nullptr))
    throw std::runtime_error("nr: the reference could not be sampled at the lookahead time");

  // Predict, compare, solve, barrier, u += dt u': the held input moves only on success.
  switch (core_->step(*work_, x, r_.data(), rdot_.data(), u_.data())) {
    case NR_CORE_OK:
      break;
    case NR_CORE_CLAMPED:  // a success: the command is within the limits
      clamped_ += 1;
      break;
    case NR_CORE_BAD_STATE: {
      int i = 0;
      while (i + 1 < vehicle_.nx() && std::isfinite(x[i])) ++i;
      throw std::runtime_error("nr: the measured state is not finite (" +
                               channel(vehicle_.info().state_names, "x", i, x[i]) +
                               "); the held input is kept");
    }
    case NR_CORE_BAD_REFERENCE: {
      int i = 0;
      while (i + 1 < vehicle_.ny() && std::isfinite(r_(i)) && std::isfinite(rdot_(i))) ++i;
      throw std::runtime_error("nr: the reference at the lookahead time is not finite (r[" +
                               std::to_string(i) + "] = " + std::to_string(r_(i)) + ", rdot[" +
                               std::to_string(i) + "] = " + std::to_string(rdot_(i)) +
                               "); the held input is kept");
    }
    case NR_CORE_MODEL_FAILED:
      core_->model_failed(*work_);
    default:
      throw std::runtime_error("nr: the new command is not finite (has the prediction diverged?)");
  }

  ticks_ += 1;
  damped_pinv_ += work_->damped ? 1 : 0;
  cbf_active_ += work_->cbf_active ? 1 : 0;
  for (int j = 0; j < vehicle_.nu(); ++j) u[j] = u_(j);
}

}  // namespace nrtrack::nr
