// SPDX-License-Identifier: BSD-3-Clause
// nr_settings.cpp — see nr_settings.hpp. The config is read and resolved by the nr plugin's own
// code (plugins/nr: config_from_params and resolve, linked in as nrtrack_nr_config), so the
// generated controller cannot drift from the plugin in how a key is read; this file only copies
// the resolved, per-channel values into NrSettings and adds the vehicle's names.
#include <nrtrack/codegen/generated_file.hpp>
#include <nrtrack/codegen/nr_settings.hpp>
#include <nrtrack/sdk/codegen_c_text.hpp>

#include "nr_config.hpp"

#include <string>

namespace nrtrack::codegen {
namespace {

std::vector<double> to_vector(const nr::ChannelVector& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// The plugin's setup for these values, with its errors as CodegenError (key kept).
nr::NrSetup resolved(const config::ParamSet& p, const sdk::Vehicle& vehicle) {
  const nrtrack_plugin& plugin = p.plugin();
  try {
    const sdk::Params params(plugin.params, plugin.param_count, p.values());
    return nr::resolve(nr::config_from_params(params), vehicle);
  } catch (const sdk::ParamError& e) {
    throw CodegenError(e.key.empty() ? e.what() : e.key + ": " + e.what(), e.key);
  }
}

}  // namespace

NrSettings nr_settings(const config::ParamSet& p, const nrtrack_vehicle_model& model,
                       std::vector<double> rest_state, std::vector<double> rest_input) {
  const sdk::Vehicle vehicle(model);
  const nrtrack_vehicle_info& v = vehicle.info();
  NrSettings s;
  s.nx = v.nx;
  s.nu = v.nu;
  s.ny = v.ny;
  for (int i = 0; i < v.ny; ++i) {
    s.output_state.push_back(v.output_state[i]);
    s.output_is_angle.push_back(v.output_is_angle[i] ? 1 : 0);
    s.output_names.push_back(v.state_names ? v.state_names[v.output_state[i]] : "");
  }
  for (int i = 0; i < v.nx; ++i) {
    s.state_names.push_back(v.state_names ? std::string(v.state_names[i]) : indexed("x", i));
    s.state_units.push_back(v.state_units ? v.state_units[i] : "");
    s.state_is_angle.push_back(s.state_units.back() == "rad" ? 1 : 0);
  }
  for (int j = 0; j < v.nu; ++j) {
    s.input_names.push_back(v.input_names ? v.input_names[j] : "");
    s.input_units.push_back(v.input_units ? v.input_units[j] : "");
  }
  s.rest_state = std::move(rest_state);
  s.rest_input = std::move(rest_input);

  const nr::NrSetup setup = resolved(p, vehicle);
  s.period_s = setup.period_s;
  s.reference_lead_s = setup.reference_lead_s;
  s.rk4 = setup.horizon.integrator == nr::Integrator::kRk4;
  s.step_s = setup.horizon.step_s;
  s.steps = setup.horizon.steps;
  s.rate_term = setup.rate_term;
  s.rate_by_sensitivity = setup.predictor_rate == nr::RateTerm::kSensitivity;

  const nr::NewtonFlowSettings& flow = setup.flow;
  if (flow.alpha_matrix)
    s.alpha_matrix.assign(flow.alpha_matrix->data(),
                          flow.alpha_matrix->data() + flow.alpha_matrix->size());  // column-major
  s.alpha_on_inputs = flow.alpha_on == nr::AlphaOn::kInputs;
  s.alpha = to_vector(flow.alpha);
  if (setup.jacobian != nr::JacobianMethod::kExact)
    s.notes.push_back(
        "jacobian: finite_difference is not generated; the C controller uses exact sensitivities");
  s.singular_threshold = flow.inverse.singular_threshold;
  s.pinv_damping = flow.inverse.pinv_damping;
  s.regularization = flow.inverse.regularization;

  s.cbf = flow.cbf.has_value();
  if (flow.cbf) {
    s.cbf_lower = to_vector(flow.cbf->lower);
    s.cbf_upper = to_vector(flow.cbf->upper);
    s.cbf_gamma = to_vector(flow.cbf->gamma);
    s.cbf_switch = to_vector(flow.cbf->switch_value);
    s.cbf_both_bounds = flow.cbf->both_bounds;
  }
  if (setup.initial_input) s.initial_input = to_vector(*setup.initial_input);
  if (flow.limits) {
    s.limit_lower = to_vector(flow.limits->lower);
    s.limit_upper = to_vector(flow.limits->upper);
  }
  return s;
}

}  // namespace nrtrack::codegen
