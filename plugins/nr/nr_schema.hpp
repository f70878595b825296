// nr_schema.hpp — the nr controller's parameter schema: every key a config may set, with its
// default, range, unit and one line of help (`nrtrack plugins --params nr` prints them). The host
// validates YAML against it and hands the values over in this order. docs/nr.md explains each.
#pragma once

#include <nrtrack/abi.h>

#include <cmath>

namespace nrtrack::nr::schema {

inline constexpr double kRateHz[] = {100.0};
inline constexpr double kLookahead[] = {0.8};
inline constexpr double kRk4[] = {1.0};  // index into "euler|rk4"
inline constexpr double kPredictorStep[] = {0.05};
inline constexpr double kZero[] = {0.0};
inline constexpr double kOne[] = {1.0};
inline constexpr double kFdStep[] = {1e-5};
inline constexpr double kSingularThreshold[] = {1e-6};
inline constexpr double kPinvDamping[] = {1e-6};
inline constexpr double kNone[] = {0.0};  // placeholder pointer for empty defaults

inline constexpr double kHuge = 1e12;

// clang-format off
inline constexpr nrtrack_param_spec kParams[] = {
    {"rate_hz", NRTRACK_PARAM_REAL, 1, kRateHz, 1, 1e-3, 1e6, nullptr, "Hz",
     "control rate; the flow is integrated with dt = 1/rate_hz"},
    {"lookahead_s", NRTRACK_PARAM_REAL, 1, kLookahead, 1, 1e-4, 100.0, nullptr, "s",
     "prediction horizon T: the output at t+T is driven to the reference at t+T"},
    {"predictor", NRTRACK_PARAM_CHOICE, 1, kRk4, 1, 0, 1, "euler|rk4", "",
     "integrator of the lookahead prediction (input held constant)"},
    {"predictor_step_s", NRTRACK_PARAM_REAL, 1, kPredictorStep, 1, 1e-6, 100.0, nullptr, "s",
     "predictor step h; round(T/h) steps are taken"},
    {"alpha", NRTRACK_PARAM_REAL, 0, kNone, 0, 0.0, 1e6, nullptr, "1/s",
     "speed-up gains, one per output (alpha_on: outputs) or input (inputs); one value = all"},
    {"alpha_matrix", NRTRACK_PARAM_REAL, 0, kNone, 0, -1e6, 1e6, nullptr, "1/s",
     "instead of alpha: an n x n gain matrix, row-major (n = outputs or inputs as alpha_on); "
     "cross-channel speed-up; [] = the alpha vector"},
    {"alpha_on", NRTRACK_PARAM_CHOICE, 1, kZero, 1, 0, 1, "outputs|inputs", "",
     "outputs: phi = J^-1 (alpha.e + edot) (blimp); inputs: u' = alpha.(J^-1 e + v) (quad)"},
    {"rate_term", NRTRACK_PARAM_BOOL, 1, kZero, 1, 0, 1, nullptr, "",
     "add edot = rdot(t+T) - (dy/dx) f(x,u), the blimp's enhanced predictor term"},
    {"rate_term_method", NRTRACK_PARAM_CHOICE, 1, kZero, 1, 0, 2, "auto|end_state|sensitivity", "",
     "end_state: C f(x(t+T), u), one f; sensitivity: one more tangent (original); auto: "
     "end_state with rk4, sensitivity with euler"},
    {"jacobian", NRTRACK_PARAM_CHOICE, 1, kZero, 1, 0, 1, "exact|finite_difference", "",
     "exact: forward-mode through the integrator; finite_difference: central differences"},
    {"fd_step", NRTRACK_PARAM_REAL, 1, kFdStep, 1, 1e-12, 1.0, nullptr, "input units",
     "central-difference perturbation (jacobian: finite_difference only)"},
    {"singular_threshold", NRTRACK_PARAM_REAL, 1, kSingularThreshold, 1, 0.0, 1.0, nullptr, "",
     "below this 1/cond_1(J) the damped pseudo-inverse is used (counter damped_pinv)"},
    {"pinv_damping", NRTRACK_PARAM_REAL, 1, kPinvDamping, 1, 0.0, 1.0, nullptr, "",
     "damping of that pseudo-inverse, lambda = pinv_damping * sigma_max(J)"},
    {"jacobian_regularization", NRTRACK_PARAM_REAL, 1, kZero, 1, 0.0, 1e6, nullptr, "units of J",
     "always add this times I to J before inverting (blimp original: 1e-4)"},
    {"cbf", NRTRACK_PARAM_BOOL, 1, kOne, 1, 0, 1, nullptr, "",
     "integral control barrier function on the inputs (needs cbf_lower, cbf_upper)"},
    {"cbf_lower", NRTRACK_PARAM_REAL, 0, kNone, 0, -INFINITY, INFINITY, nullptr, "input units",
     "lower input bounds, one per input"},
    {"cbf_upper", NRTRACK_PARAM_REAL, 0, kNone, 0, -INFINITY, INFINITY, nullptr, "input units",
     "upper input bounds, one per input"},
    {"cbf_gamma", NRTRACK_PARAM_REAL, 0, kOne, 1, 0.0, 1e6, nullptr, "1/s",
     "barrier gains, one per input or one for all"},
    {"cbf_switch", NRTRACK_PARAM_REAL, 0, kNone, 0, -INFINITY, INFINITY, nullptr, "input units",
     "at or above it the upper bound is watched, below it the lower; [] = midpoint (paper: 0)"},
    {"cbf_both_bounds", NRTRACK_PARAM_BOOL, 1, kZero, 1, 0, 1, nullptr, "",
     "watch both bounds every tick, so no single tick can jump past the far bound"},
    {"initial_input", NRTRACK_PARAM_REAL, 0, kNone, 0, -kHuge, kHuge, nullptr, "input units",
     "input at reset; [] = the host's initial command (the vehicle's equilibrium)"},
    {"paper_lookahead_truncation", NRTRACK_PARAM_BOOL, 1, kZero, 1, 0, 1, nullptr, "",
     "sample the reference at t + floor(T/dt) dt, as the blimp original did"},
};
// clang-format on

inline constexpr int kParamCount = static_cast<int>(sizeof(kParams) / sizeof(kParams[0]));

}  // namespace nrtrack::nr::schema
