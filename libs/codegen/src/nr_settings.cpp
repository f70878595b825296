// nr_settings.cpp — see nr_settings.hpp. Mirrors the nr plugin's resolve() (plugins/nr/
// nr_config.cpp) on the host's copy of the values; the plugin has already accepted them.
#include <nrtrack/codegen/generated_file.hpp>
#include <nrtrack/codegen/nr_settings.hpp>
#include <nrtrack/sdk/codegen_c_text.hpp>

#include <cmath>
#include <cstring>
#include <string>

namespace nrtrack::codegen {
namespace {

const nrtrack_param_spec* find_spec(const config::ParamSet& p, const char* key) {
  const nrtrack_plugin& plugin = p.plugin();
  for (int i = 0; i < plugin.param_count; ++i)
    if (std::strcmp(plugin.params[i].key, key) == 0) return &plugin.params[i];
  return nullptr;
}

std::vector<double> values(const config::ParamSet& p, const char* key) {
  if (!find_spec(p, key))
    throw CodegenError(std::string("the nr plugin has no parameter '") + key +
                           "'; it does not match this nrtrack's code generator",
                       key);
  return p.get(key);
}

double scalar(const config::ParamSet& p, const char* key) {
  const auto v = values(p, key);
  if (v.empty()) throw CodegenError(std::string("no value for '") + key + "'", key);
  return v[0];
}

bool flag(const config::ParamSet& p, const char* key, bool fallback) {
  return find_spec(p, key) ? scalar(p, key) != 0.0 : fallback;
}

// The name of a CHOICE value, so the meaning does not depend on the order of the choices.
std::string choice(const config::ParamSet& p, const char* key) {
  const nrtrack_param_spec* spec = find_spec(p, key);
  const int index = static_cast<int>(scalar(p, key));
  std::string names = spec && spec->choices ? spec->choices : "";
  for (int i = 0; i < index; ++i) {
    const auto bar = names.find('|');
    if (bar == std::string::npos) return "";
    names = names.substr(bar + 1);
  }
  return names.substr(0, names.find('|'));
}

// n values as given, or one value for all when `allow_one`.
std::vector<double> per_channel(const char* key, const std::vector<double>& v, int n,
                                bool allow_one) {
  const int got = static_cast<int>(v.size());
  if (got == n) return v;
  if (allow_one && got == 1) return std::vector<double>(static_cast<std::size_t>(n), v[0]);
  throw CodegenError(std::string(key) + ": expected " + std::to_string(n) + " values" +
                         (allow_one ? " or a single value" : "") + ", got " + std::to_string(got),
                     key);
}

double midpoint(double lo, double hi) {
  if (std::isinf(lo) && std::isinf(hi)) return 0.0;
  return 0.5 * (lo + hi);
}

}  // namespace

NrSettings nr_settings(const config::ParamSet& p, const nrtrack_vehicle_info& v,
                       std::vector<double> rest_state, std::vector<double> rest_input) {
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
  }
  for (int j = 0; j < v.nu; ++j) {
    s.input_names.push_back(v.input_names ? v.input_names[j] : "");
    s.input_units.push_back(v.input_units ? v.input_units[j] : "");
  }
  s.rest_state = std::move(rest_state);
  s.rest_input = std::move(rest_input);

  const double rate_hz = scalar(p, "rate_hz");
  if (!(rate_hz > 0.0)) throw CodegenError("rate_hz: must be positive", "rate_hz");
  s.period_s = 1.0 / rate_hz;
  const double lookahead = scalar(p, "lookahead_s");
  s.step_s = scalar(p, "predictor_step_s");
  if (!(s.step_s > 0.0))
    throw CodegenError("predictor_step_s: must be positive", "predictor_step_s");
  // Rounded, as the plugin does: 1.2 / 0.05 is 23.999999999999996 in binary.
  const double steps = std::round(lookahead / s.step_s);
  if (steps < 1.0 || steps > 1e6)
    throw CodegenError("predictor_step_s: gives " + std::to_string(steps) +
                           " predictor steps over the lookahead (1 to 1e6 allowed)",
                       "predictor_step_s");
  s.steps = static_cast<int>(steps);
  s.rk4 = choice(p, "predictor") == "rk4";
  s.reference_lead_s = flag(p, "paper_lookahead_truncation", false)
                           ? std::floor(lookahead / s.period_s) * s.period_s
                           : lookahead;
  s.rate_term = flag(p, "rate_term", false);
  const std::string rate_method =
      find_spec(p, "rate_term_method") ? choice(p, "rate_term_method") : "auto";
  s.rate_by_sensitivity = rate_method == "sensitivity" || (rate_method == "auto" && !s.rk4);

  s.alpha_on_inputs = choice(p, "alpha_on") == "inputs";
  if (!values(p, "alpha_matrix").empty())
    throw CodegenError("alpha_matrix: not generated yet; give the alpha vector", "alpha_matrix");
  const auto alpha = values(p, "alpha");
  if (alpha.empty()) throw CodegenError("alpha: required: the flow's speed-up gains", "alpha");
  if (s.alpha_on_inputs && s.nu != s.ny)
    throw CodegenError("alpha_on: inputs needs as many inputs as outputs", "alpha_on");
  s.alpha = per_channel("alpha", alpha, s.alpha_on_inputs ? s.nu : s.ny, true);

  if (find_spec(p, "jacobian") && choice(p, "jacobian") != "exact")
    s.notes.push_back("jacobian: " + choice(p, "jacobian") +
                      " is not generated; the C controller uses exact sensitivities");
  s.singular_threshold = scalar(p, "singular_threshold");
  s.pinv_damping = scalar(p, "pinv_damping");
  s.regularization = scalar(p, "jacobian_regularization");

  s.cbf = flag(p, "cbf", false);
  if (s.cbf) {
    s.cbf_lower = per_channel("cbf_lower", values(p, "cbf_lower"), s.nu, false);
    s.cbf_upper = per_channel("cbf_upper", values(p, "cbf_upper"), s.nu, false);
    for (int j = 0; j < s.nu; ++j)
      if (!(s.cbf_lower[j] < s.cbf_upper[j]))
        throw CodegenError("cbf_lower: input " + std::to_string(j + 1) +
                               ": lower bound is not below the upper bound",
                           "cbf_lower");
    s.cbf_gamma = per_channel("cbf_gamma", values(p, "cbf_gamma"), s.nu, true);
    const auto sw = values(p, "cbf_switch");
    if (sw.empty()) {
      for (int j = 0; j < s.nu; ++j) s.cbf_switch.push_back(midpoint(s.cbf_lower[j], s.cbf_upper[j]));
    } else {
      s.cbf_switch = per_channel("cbf_switch", sw, s.nu, true);
    }
    s.cbf_both_bounds = flag(p, "cbf_both_bounds", false);
  }

  const auto initial = values(p, "initial_input");
  if (!initial.empty()) s.initial_input = per_channel("initial_input", initial, s.nu, false);
  return s;
}

}  // namespace nrtrack::codegen
