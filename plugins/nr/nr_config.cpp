// SPDX-License-Identifier: BSD-3-Clause
// nr_config.cpp — see nr_config.hpp.
#include "nr_config.hpp"

#include "nr_schema.hpp"

#include <cmath>
#include <string>

namespace nrtrack::nr {
namespace {

using sdk::ParamError;

std::string count_text(int n, const char* what) {
  return std::to_string(n) + " value" + (n == 1 ? "" : "s") + " (" + what + ")";
}

// `values` broadcast to n channels: n values as given, or one value for all.
ChannelVector per_channel(const char* key, const std::vector<double>& values, int n,
                          const char* what, bool allow_one) {
  const int got = static_cast<int>(values.size());
  if (got == n || (allow_one && got == 1)) {
    ChannelVector out(n);
    for (int i = 0; i < n; ++i) out(i) = values[got == 1 ? 0 : i];
    return out;
  }
  throw ParamError(key, std::string("expected ") + count_text(n, what) +
                            (allow_one ? " or a single value" : "") + ", got " +
                            std::to_string(got));
}

double midpoint(double lo, double hi) {
  // A one-sided bound keeps the finite side watched: the switch moves out to infinity.
  if (std::isinf(lo) && std::isinf(hi)) return 0.0;
  return 0.5 * (lo + hi);
}

}  // namespace

NrConfig config_from_params(const sdk::Params& p) { return schema::kTable.read(p); }

NrSetup resolve(const NrConfig& c, const sdk::Vehicle& vehicle) {
  const int nx = vehicle.nx(), nu = vehicle.nu(), ny = vehicle.ny();
  if (nx > kMaxStates)
    throw ParamError("", "nr handles vehicles with at most " + std::to_string(kMaxStates) +
                             " states; this one has " + std::to_string(nx));
  if (nu > kMaxChannels || ny > kMaxChannels)
    throw ParamError("", "nr handles at most " + std::to_string(kMaxChannels) +
                             " inputs and outputs; this vehicle has " + std::to_string(nu) +
                             " and " + std::to_string(ny));
  const bool rate_by_sensitivity =
      c.rate_term && (c.rate_term_method == RateTermMethod::kSensitivity ||
                      (c.rate_term_method == RateTermMethod::kAuto &&
                       c.predictor == Integrator::kEuler));
  // nu <= kMaxChannels leaves room for the rate tangent: nu + 1 <= NRTRACK_MAX_TANGENTS.

  NrSetup s;
  if (!(c.rate_hz > 0.0)) throw ParamError("rate_hz", "must be positive");
  s.period_s = 1.0 / c.rate_hz;

  if (!(c.predictor_step_s > 0.0)) throw ParamError("predictor_step_s", "must be positive");
  // Rounded, not truncated: 1.2 / 0.05 is 23.999999999999996 in binary floating point, and the
  // originals' int() made that 23 steps (1.15 s) against a reference sampled 1.2 s ahead.
  const double steps = std::round(c.lookahead_s / c.predictor_step_s);
  if (steps < 1.0)
    throw ParamError("predictor_step_s", "longer than the lookahead (" +
                                             std::to_string(c.lookahead_s) + " s)");
  if (steps > 1e6) throw ParamError("predictor_step_s", "more than 1e6 predictor steps");
  s.horizon = {c.predictor, c.predictor_step_s, static_cast<int>(steps)};

  // The blimp original sampled its reference array at n + int(T/dT): 47 samples (1.175 s) at
  // 40 Hz against a 1.2 s prediction. Reproduced only on request.
  s.reference_lead_s = c.paper_lookahead_truncation
                           ? std::floor(c.lookahead_s / s.period_s) * s.period_s
                           : c.lookahead_s;

  s.rate_term = c.rate_term;
  s.predictor_rate = !c.rate_term ? RateTerm::kOff
                     : rate_by_sensitivity ? RateTerm::kSensitivity
                                           : RateTerm::kEndState;
  s.jacobian = c.jacobian;
  s.fd_step = c.fd_step;

  NewtonFlowSettings& f = s.flow;
  f.alpha_on = c.alpha_on;
  const bool on_outputs = c.alpha_on == AlphaOn::kOutputs;
  const int n_alpha = on_outputs ? ny : nu;
  if (!c.alpha_matrix.empty()) {
    if (static_cast<int>(c.alpha_matrix.size()) != n_alpha * n_alpha)
      throw ParamError("alpha_matrix", "expected " + std::to_string(n_alpha * n_alpha) + " values (" +
                                           std::to_string(n_alpha) + " x " + std::to_string(n_alpha) +
                                           ", row-major), got " + std::to_string(c.alpha_matrix.size()));
    ChannelMatrix a(n_alpha, n_alpha);
    for (int i = 0; i < n_alpha; ++i)
      for (int j = 0; j < n_alpha; ++j) a(i, j) = c.alpha_matrix[i * n_alpha + j];
    f.alpha_matrix = a;
    f.alpha = a.diagonal();
  } else {
    if (c.alpha.empty()) throw ParamError("alpha", "required: the flow's speed-up gains");
    f.alpha = per_channel("alpha", c.alpha, n_alpha,
                          on_outputs ? "one per output" : "one per input", true);
  }
  if (!on_outputs && nu != ny)
    throw ParamError("alpha_on", "inputs needs as many inputs as outputs");
  f.rate_term = c.rate_term;
  f.dt = s.period_s;
  f.output_is_angle.resize(ny);
  for (int i = 0; i < ny; ++i) f.output_is_angle(i) = vehicle.output_is_angle(i);
  f.inverse = {c.singular_threshold, c.pinv_damping, c.jacobian_regularization};

  if (c.cbf) {
    IntegralCbfSettings b;
    b.lower = per_channel("cbf_lower", c.cbf_lower, nu, "one per input", false);
    b.upper = per_channel("cbf_upper", c.cbf_upper, nu, "one per input", false);
    for (int i = 0; i < nu; ++i)
      if (!(b.lower(i) < b.upper(i)))
        throw ParamError(b.lower(i) > b.upper(i) ? "cbf_lower" : "cbf_upper",
                         "input " + std::to_string(i + 1) + ": lower bound " +
                             std::to_string(b.lower(i)) + " is not below upper bound " +
                             std::to_string(b.upper(i)));
    b.gamma = per_channel("cbf_gamma", c.cbf_gamma, nu, "one per input", true);
    if (c.cbf_switch.empty()) {
      b.switch_value.resize(nu);
      for (int i = 0; i < nu; ++i) b.switch_value(i) = midpoint(b.lower(i), b.upper(i));
    } else {
      b.switch_value = per_channel("cbf_switch", c.cbf_switch, nu, "one per input", true);
    }
    b.both_bounds = c.cbf_both_bounds;
    f.cbf = b;
  }

  if (c.input_clamp) {
    // The vehicle's actuator limits (+-infinity where it states none), narrowed to the barrier's
    // bounds, which the controller reports as its own limits.
    NewtonFlowSettings::Limits limits{ChannelVector(nu), ChannelVector(nu)};
    vehicle.input_limits(limits.lower.data(), limits.upper.data());
    if (f.cbf) {
      limits.lower = limits.lower.cwiseMax(f.cbf->lower);
      limits.upper = limits.upper.cwiseMin(f.cbf->upper);
    }
    for (int i = 0; i < nu; ++i)
      if (!(limits.lower(i) <= limits.upper(i)))
        throw ParamError(f.cbf ? "cbf_lower" : "input_clamp",
                         "input " + std::to_string(i + 1) + ": no command lies within both the "
                         "vehicle's input limits and the barrier's bounds (input_clamp: false "
                         "flies unclamped)");
    f.limits = limits;
  }

  if (!c.initial_input.empty())
    s.initial_input = per_channel("initial_input", c.initial_input, nu, "one per input", false);
  return s;
}

}  // namespace nrtrack::nr
