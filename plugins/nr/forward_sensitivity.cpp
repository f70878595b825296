// SPDX-License-Identifier: BSD-3-Clause
// forward_sensitivity.cpp — see forward_sensitivity.hpp.
#include "forward_sensitivity.hpp"

#include "core_setup.hpp"

namespace nrtrack::nr {
namespace {

class ForwardSensitivity final : public Predictor {
 public:
  ForwardSensitivity(const sdk::Vehicle& vehicle, const Horizon& horizon, RateTerm rate)
      : core_(vehicle.ny(), vehicle.nu(), JacobianInverseSettings{}),
        work_(make_core_work()) {
    core_.predict_with(vehicle, horizon, rate);
  }

  void predict(const double* x, const double* u, Prediction& out) override {
    if (core_.predict(*work_, x, u) != NR_CORE_OK) core_.model_failed(*work_);
    const int ny = core_.c().ny, nu = core_.c().nu;
    for (int i = 0; i < ny; ++i) {
      out.y(i) = work_->y[i];
      out.rate(i) = work_->rate[i];
      for (int j = 0; j < nu; ++j) out.J(i, j) = work_->J[i + ny * j];
    }
  }

 private:
  CoreSetup core_;
  std::unique_ptr<CoreWork> work_;
};

}  // namespace

std::unique_ptr<Predictor> make_forward_sensitivity(const sdk::Vehicle& vehicle,
                                                    const Horizon& horizon, RateTerm rate) {
  return std::make_unique<ForwardSensitivity>(vehicle, horizon, rate);
}

}  // namespace nrtrack::nr
