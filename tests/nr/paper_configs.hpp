// SPDX-License-Identifier: BSD-3-Clause
// paper_configs.hpp — the two paper configurations as NrConfig values (the same numbers as
// configs/controllers/nr-*.yaml; config_test checks that the files agree).
#pragma once

#include "nr_config.hpp"

namespace nrtrack::nr::testing {

inline NrConfig blimp_paper_config() {
  NrConfig c;
  c.rate_hz = 40.0;
  c.lookahead_s = 1.2;
  c.predictor = Integrator::kRk4;
  c.predictor_step_s = 0.01;
  c.alpha = {30, 30, 30, 20};
  c.alpha_on = AlphaOn::kOutputs;
  c.rate_term = true;
  c.cbf = true;
  c.cbf_lower = {-0.035, -0.035, -0.4, -0.001};
  c.cbf_upper = {0.035, 0.035, 0.4, 0.001};
  c.cbf_gamma = {1, 1, 1, 1};
  return c;
}

// The original's first tick in its simulator (docs/original-code.md#first-blimp-tick): dT 0.033 s, truncated lookahead
// index, J + 1e-4 I, the quadrotor-style initial input and the rate term differentiated through
// the integrator (jax.jacfwd).
inline NrConfig blimp_original_simulator_config() {
  NrConfig c = blimp_paper_config();
  c.rate_term_method = RateTermMethod::kSensitivity;
  c.rate_hz = 1.0 / 0.033;
  c.paper_lookahead_truncation = true;
  c.jacobian_regularization = 1e-4;
  c.initial_input = {0.0, 0.0, -0.15 * 9.806, 0.0};
  c.input_clamp = false;  // the original has no clamp: its first command leaves the fy bound
  return c;
}

inline NrConfig quadrotor_paper_config() {
  NrConfig c;
  c.rate_hz = 100.0;
  c.lookahead_s = 0.8;
  c.predictor = Integrator::kEuler;
  c.predictor_step_s = 0.1;
  c.alpha = {20, 30, 30, 30};
  c.alpha_on = AlphaOn::kInputs;
  c.rate_term = false;
  c.cbf = true;
  c.cbf_lower = {0.5, -0.8, -0.8, -0.8};
  c.cbf_upper = {27, 0.8, 0.8, 0.8};
  c.cbf_gamma = {1, 1, 1, 1};
  return c;
}

}  // namespace nrtrack::nr::testing
