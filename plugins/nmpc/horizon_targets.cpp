// SPDX-License-Identifier: BSD-3-Clause
// horizon_targets.cpp — sampling the reference on the horizon.
//
// The blimp code indexed a reference array sampled at the controller period, which equals the
// shooting step there; the quadrotor code sampled linspace(t, t + T, N) while its nodes sat at
// i T / N (docs/original-code.md#quadrotor-nmpc). Default here: exactly the node times t + i h, from the trajectory's
// closed form, so a horizon step different from the control period stays correct.
#include "horizon_targets.hpp"

#include <cmath>

namespace nrtrack::nmpc {

HorizonTargets::HorizonTargets(const NmpcConfig& config, const sdk::Vehicle& vehicle)
    : config_(config),
      vehicle_(vehicle),
      nx_(vehicle.nx()),
      nu_(vehicle.nu()),
      ny_(vehicle.ny()),
      n_(config.horizon_steps),
      r_((n_ + 1) * ny_),
      rdot_((n_ + 1) * ny_),
      x_ref_((n_ + 1) * nx_),
      u_ref_((n_ + 1) * nu_),
      u_scratch_(nu_) {}

double HorizonTargets::node_offset(int i) const {
  if (config_.reference_timing == ReferenceTiming::kPaperLinspace)
    return i * config_.step_s * n_ / (n_ - 1);
  return i * config_.step_s;
}

bool HorizonTargets::sample(const sdk::Reference& reference, double t) {
  for (int i = 0; i <= n_; ++i) {
    double* r = &r_[i * ny_];
    double* rd = &rdot_[i * ny_];
    const bool origin =
        i == n_ && config_.terminal_reference == TerminalReference::kOrigin;
    if (origin) {
      for (int j = 0; j < ny_; ++j) r[j] = rd[j] = 0.0;
    } else if (!reference.sample(t + node_offset(i), r, rd, nullptr)) {
      return false;
    }
    for (int j = 0; j < ny_; ++j)
      if (!std::isfinite(r[j]) || !std::isfinite(rd[j])) return false;
    // x_eq(r): the vehicle at rest on r, e.g. level attitude with the heading of r. Its input
    // is the natural input reference (hover thrust for the quadrotor, zero for the blimp).
    vehicle_.equilibrium(r, &x_ref_[i * nx_], u_scratch_.data());
    double* ur = &u_ref_[i * nu_];
    for (int k = 0; k < nu_; ++k)
      ur[k] = config_.input_reference == InputReference::kFixed ? config_.u_ref[k]
                                                                 : u_scratch_[k];
  }
  return true;
}

}  // namespace nrtrack::nmpc
