// SPDX-License-Identifier: BSD-3-Clause
// nr_schema.hpp — the nr controller's parameters: each key bound once to its NrConfig member,
// with its range, unit and one line of help (`nrtrack plugins --params nr` prints them). The
// table gives the schema the host validates YAML against and the reader config_from_params()
// runs; the defaults are NrConfig's member initializers. docs/nr.md explains each key.
#pragma once

#include "nr_config.hpp"

#include <nrtrack/sdk/param_table.hpp>

#include <cmath>

namespace nrtrack::nr::schema {

inline constexpr double kHuge = 1e12;

using sdk::choice;
using sdk::field;
using sdk::flag;
using C = NrConfig;

// clang-format off
inline const sdk::ParamTable kTable{{
    field(&C::rate_hz, "rate_hz", 1e-3, 1e6, "Hz",
          "control rate; the flow is integrated with dt = 1/rate_hz"),
    field(&C::lookahead_s, "lookahead_s", 1e-4, 100.0, "s",
          "prediction horizon T: the output at t+T is driven to the reference at t+T"),
    choice(&C::predictor, "predictor", {{"euler", Integrator::kEuler}, {"rk4", Integrator::kRk4}},
           "integrator of the lookahead prediction (input held constant)"),
    field(&C::predictor_step_s, "predictor_step_s", 1e-6, 100.0, "s",
          "predictor step h; round(T/h) steps are taken"),
    field(&C::alpha, "alpha", 0.0, 1e6, "1/s",
          "speed-up gains, one per output (alpha_on: outputs) or input (inputs); one value = all"),
    field(&C::alpha_matrix, "alpha_matrix", -1e6, 1e6, "1/s",
          "instead of alpha: an n x n gain matrix, row-major (n = outputs or inputs as alpha_on); "
          "cross-channel speed-up; [] = the alpha vector"),
    choice(&C::alpha_on, "alpha_on", {{"outputs", AlphaOn::kOutputs}, {"inputs", AlphaOn::kInputs}},
           "outputs: phi = J^-1 (alpha.e + edot) (blimp); inputs: u' = alpha.(J^-1 e + v) (quad)"),
    flag(&C::rate_term, "rate_term",
         "add edot = rdot(t+T) - (dy/dx) f(x,u), the blimp's enhanced predictor term"),
    choice(&C::rate_term_method, "rate_term_method",
           {{"auto", RateTermMethod::kAuto}, {"end_state", RateTermMethod::kEndState},
            {"sensitivity", RateTermMethod::kSensitivity}},
           "end_state: C f(x(t+T), u), one f; sensitivity: one more tangent (original); auto: "
           "end_state with rk4, sensitivity with euler"),
    choice(&C::jacobian, "jacobian",
           {{"exact", JacobianMethod::kExact},
            {"finite_difference", JacobianMethod::kFiniteDifference}},
           "exact: forward-mode through the integrator; finite_difference: central differences"),
    field(&C::fd_step, "fd_step", 1e-12, 1.0, "input units",
          "central-difference perturbation (jacobian: finite_difference only)"),
    field(&C::singular_threshold, "singular_threshold", 0.0, 1.0, "",
          "below this 1/cond_1(J) the damped pseudo-inverse is used (counter damped_pinv)"),
    field(&C::pinv_damping, "pinv_damping", 0.0, 1.0, "",
          "damping of that pseudo-inverse, lambda = pinv_damping * sigma_max(J)"),
    field(&C::jacobian_regularization, "jacobian_regularization", 0.0, 1e6, "units of J",
          "always add this times I to J before inverting (blimp original: 1e-4)"),
    flag(&C::cbf, "cbf",
         "integral control barrier function on the inputs (needs cbf_lower, cbf_upper)"),
    field(&C::cbf_lower, "cbf_lower", -INFINITY, INFINITY, "input units",
          "lower input bounds, one per input"),
    field(&C::cbf_upper, "cbf_upper", -INFINITY, INFINITY, "input units",
          "upper input bounds, one per input"),
    field(&C::cbf_gamma, "cbf_gamma", 0.0, 1e6, "1/s",
          "barrier gains, one per input or one for all"),
    field(&C::cbf_switch, "cbf_switch", -INFINITY, INFINITY, "input units",
          "at or above it the upper bound is watched, below it the lower; [] = midpoint "
          "(paper: 0)"),
    flag(&C::cbf_both_bounds, "cbf_both_bounds",
         "watch both bounds every tick, so no single tick can jump past the far bound"),
    field(&C::initial_input, "initial_input", -kHuge, kHuge, "input units",
          "input at reset; [] = the host's initial command (the vehicle's equilibrium)"),
    flag(&C::paper_lookahead_truncation, "paper_lookahead_truncation",
         "sample the reference at t + floor(T/dt) dt, as the blimp original did"),
    flag(&C::input_clamp, "input_clamp",
         "clamp every command into the vehicle's input limits, narrowed to cbf_lower/cbf_upper "
         "with the barrier; false: unclamped, as the paper's flow"),
}};
// clang-format on

// The schema as the host sees it, in table order (create() receives the values in this order).
inline const auto& kParams = kTable.specs();
inline constexpr int kParamCount = decltype(kTable)::size();

}  // namespace nrtrack::nr::schema
