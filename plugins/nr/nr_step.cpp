// nr_step.cpp — one tick of the Newton-Raphson flow controller: the whole algorithm in order.
#include "nr_controller.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace nrtrack::nr {

void NrController::step(double t, const double* x, const sdk::Reference& ref, double* u) {
  // 0. A NaN or an infinity in the measurement would silently poison the prediction and the
  //    command; refuse it before anything changes (the host sees a failed step).
  for (int i = 0; i < vehicle_.nx(); ++i)
    if (!std::isfinite(x[i])) {
      const char* const* names = vehicle_.info().state_names;
      throw std::runtime_error("nr: the measured state is not finite (" +
                               (names ? std::string(names[i]) : "x[" + std::to_string(i) + "]") +
                               " = " + std::to_string(x[i]) + "); the held input is kept");
    }

  // 1-2. Predict y(t+T) with the held input (ZOH), and dy/du (+ dy/dx f with the rate term),
  //      exactly through the integrator.
  predictor_->predict(x, u_.data(), prediction_);

  // 3. The reference at the lookahead time (t + T, or the blimp original's truncated index).
  if (ref.ny() != vehicle_.ny())
    throw std::runtime_error("nr: the reference has the wrong number of outputs");
  if (!ref.sample(t + setup_.reference_lead_s, r_.data(),
                  setup_.rate_term ? rdot_.data() : nullptr))
    throw std::runtime_error("nr: the reference could not be sampled at the lookahead time");

  // 4-6. Newton-Raphson direction, integral CBF, u += dt u'.
  const ChannelVector previous = u_;
  const FlowEvents events = flow_.advance(prediction_, r_.data(), rdot_.data(), u_.data());
  if (!u_.allFinite()) {
    u_ = previous;  // keep the last good command for whoever catches this
    throw std::runtime_error("nr: the new command is not finite (has the prediction diverged?)");
  }

  ticks_ += 1;
  damped_pinv_ += events.damped_pinv ? 1 : 0;
  cbf_active_ += events.cbf_active ? 1 : 0;
  for (int j = 0; j < vehicle_.nu(); ++j) u[j] = u_(j);
}

}  // namespace nrtrack::nr
