// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/codegen/nr_settings.hpp — the nr controller's configuration, resolved per channel for
// the generated C controller.
//
// The values come from the same validated ParamSet the nr plugin is created from (so a bad
// config is reported by the plugin, with file and line, before anything is generated) and are
// resolved by the plugin's own code (plugins/nr/nr_config.hpp, docs/nr.md): gains broadcast to
// every channel, round(T/h) predictor steps, rate_term_method auto = end_state with RK4 and
// sensitivity with Euler, barrier switch at the bounds' midpoint by default, the reference lead
// shortened to a whole number of periods with paper_lookahead_truncation.
#pragma once

#include <nrtrack/abi.h>
#include <nrtrack/config/param_set.hpp>

#include <string>
#include <vector>

namespace nrtrack::codegen {

struct NrSettings {
  // Where the values came from, for the generated comments: a file's name without its folder
  // (the same input gives the same bytes on every machine) and any --set overrides.
  std::string source;
  std::string vehicle;  // the vehicle's name, for the generated comment
  // "key = values unit" per parameter (parameter_lines), recorded in <prefix>nr.h.
  std::vector<std::string> vehicle_parameters, controller_parameters;

  // The vehicle.
  int nx = 0, nu = 0, ny = 0;
  std::vector<int> output_state;     // ny
  std::vector<int> output_is_angle;  // ny, 0 or 1
  std::vector<std::string> state_names, state_units, output_names, input_names, input_units;
  std::vector<int> state_is_angle;  // nx: 1 where the state's unit is rad (the self-test's extremes)
  std::vector<double> rest_state, rest_input;  // the vehicle's equilibrium at outputs 0

  // Timing and prediction.
  double period_s = 0.01;
  double reference_lead_s = 0.8;
  bool rk4 = true;
  double step_s = 0.05;
  int steps = 16;
  bool rate_term = false;
  bool rate_by_sensitivity = false;  // rate term as one more tangent; else f at the end state

  // The flow.
  std::vector<double> alpha;  // ny (on outputs) or nu (on inputs)
  std::vector<double> alpha_matrix;  // n x n column-major replacing alpha's product, or empty
  bool alpha_on_inputs = false;

  // The Jacobian inverse.
  double singular_threshold = 1e-6;
  double pinv_damping = 1e-6;
  double regularization = 0.0;

  // The integral CBF (per input), when enabled.
  bool cbf = false;
  std::vector<double> cbf_lower, cbf_upper, cbf_gamma, cbf_switch;
  bool cbf_both_bounds = false;

  std::vector<double> initial_input;  // nu values, or empty
  // The limits every command is clamped into (nu each, +-infinity where none); empty: unclamped.
  std::vector<double> limit_lower, limit_upper;

  // What the config asked for that the C controller does differently, for a warning.
  std::vector<std::string> notes;

  int tangents() const { return nu + (rate_term && rate_by_sensitivity ? 1 : 0); }
};

// Throws CodegenError (with the key) for values the plugin itself refuses.
NrSettings nr_settings(const config::ParamSet& params, const nrtrack_vehicle_model& vehicle,
                       std::vector<double> rest_state, std::vector<double> rest_input);

}  // namespace nrtrack::codegen
