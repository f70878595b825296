// SPDX-License-Identifier: BSD-3-Clause
// nr_config.hpp — the nr controller's configuration as the user wrote it (NrConfig, one field per
// schema key), and its resolution against a vehicle into checked per-channel settings (NrSetup).
#pragma once

#include "newton_flow.hpp"
#include "prediction.hpp"

#include <nrtrack/sdk/controller.hpp>

#include <optional>
#include <vector>

namespace nrtrack::nr {

enum class JacobianMethod { kExact, kFiniteDifference };
// The rate term's method as configured; kAuto is kEndState with RK4 and kSensitivity with Euler,
// whose O(h) error would otherwise make the end-state value differ visibly (docs/nr.md).
enum class RateTermMethod { kAuto, kEndState, kSensitivity };

// The member initializers are the parameters' only defaults: the schema (nr_schema.hpp) takes
// its defaults from NrConfig{}.
struct NrConfig {
  double rate_hz = 100.0;
  double lookahead_s = 0.8;
  Integrator predictor = Integrator::kRk4;
  double predictor_step_s = 0.05;
  std::vector<double> alpha;  // required: ny (on outputs) or nu (on inputs) values, or one
  std::vector<double> alpha_matrix;  // n x n row-major, replaces alpha when given
  AlphaOn alpha_on = AlphaOn::kOutputs;
  bool rate_term = false;
  RateTermMethod rate_term_method = RateTermMethod::kAuto;
  JacobianMethod jacobian = JacobianMethod::kExact;
  double fd_step = 1e-5;
  double singular_threshold = 1e-6;
  double pinv_damping = 1e-6;
  double jacobian_regularization = 0.0;
  bool cbf = true;
  std::vector<double> cbf_lower, cbf_upper;  // nu each when cbf is on
  std::vector<double> cbf_gamma{1.0};        // nu values or one
  std::vector<double> cbf_switch;            // nu values; empty = midpoints
  bool cbf_both_bounds = false;
  std::vector<double> initial_input;         // nu values; empty = the host's u0
  bool paper_lookahead_truncation = false;
  bool input_clamp = true;  // clamp each command into the vehicle's limits (and the barrier's)
};

// Reads the validated values the host passes to create() (through the table in nr_schema.hpp).
NrConfig config_from_params(const sdk::Params& params);

// The configuration checked against one vehicle, per channel.
struct NrSetup {
  double period_s = 0.01;
  double reference_lead_s = 0.8;  // the reference is sampled at t + this
  Horizon horizon;
  bool rate_term = false;
  RateTerm predictor_rate = RateTerm::kOff;  // what the predictor computes: kOff unless rate_term
  JacobianMethod jacobian = JacobianMethod::kExact;
  double fd_step = 1e-5;
  NewtonFlowSettings flow;
  std::optional<ChannelVector> initial_input;
};

// Throws sdk::ParamError naming the offending key (wrong vector length, lower > upper, a
// lookahead shorter than one predictor step, a vehicle too large for the fixed capacities).
NrSetup resolve(const NrConfig& config, const sdk::Vehicle& vehicle);

}  // namespace nrtrack::nr
