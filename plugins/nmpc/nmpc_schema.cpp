// nmpc_schema.cpp — parameter schema of the nmpc plugin. Defaults describe a neutral problem
// (unit output weights, no bounds); the paper formulations live in configs/controllers/.
#include "nmpc_schema.hpp"

#include <cmath>
#include <string>

namespace nrtrack::nmpc {

namespace {

const double kRate[] = {25.0};
const double kSteps[] = {13};
const double kStep[] = {0.04};
const double kZero[] = {0.0};
const double kOne[] = {1.0};
const double kMinusOne[] = {-1.0};
const double kLowerInf[] = {-INFINITY};
const double kUpperInf[] = {INFINITY};
const double kMaxEvals[] = {200};
const double kTol[] = {1e-6};

}  // namespace

const nrtrack_param_spec kSchema[kSchemaSize] = {
    {"rate_hz", NRTRACK_PARAM_REAL, 1, kRate, 1, 1e-3, 1e5, nullptr, "Hz",
     "control rate (the paper: blimp 25, quadrotor 100)"},
    {"horizon_steps", NRTRACK_PARAM_INT, 1, kSteps, 1, 1, 2000, nullptr, "",
     "N, shooting intervals in the horizon"},
    {"step_s", NRTRACK_PARAM_REAL, 1, kStep, 1, 1e-5, 10.0, nullptr, "s",
     "h, length of one shooting interval (horizon = N h)"},
    {"integrator", NRTRACK_PARAM_CHOICE, 1, kZero, 1, 0, 1, "euler|rk4", "",
     "one step per interval: forward Euler (blimp code) or RK4 (acados ERK)"},
    {"q_output", NRTRACK_PARAM_REAL, 0, kOne, 1, 0.0, INFINITY, nullptr, "1/m^2, 1/rad^2",
     "weights on the tracked outputs' errors [x y z yaw]; one value is broadcast"},
    {"q_output_rate", NRTRACK_PARAM_REAL, 0, kZero, 1, 0.0, INFINITY, nullptr,
     "s^2/m^2, s^2/rad^2", "weights on the outputs' world-frame rate errors vs rdot"},
    {"q_state", NRTRACK_PARAM_REAL, 0, kZero, 1, 0.0, INFINITY, nullptr, "per state",
     "weights per state on X - x_eq(r): nx values or one broadcast"},
    {"r_input", NRTRACK_PARAM_REAL, 0, kZero, 1, 0.0, INFINITY, nullptr, "per input",
     "weights per input on U - u_ref: nu values or one broadcast"},
    {"input_reference", NRTRACK_PARAM_CHOICE, 1, kZero, 1, 0, 1, "equilibrium|fixed", "",
     "u_ref: the vehicle's equilibrium input at r(t_i), or the fixed u_ref below"},
    {"u_ref", NRTRACK_PARAM_REAL, 0, kZero, 1, -INFINITY, INFINITY, nullptr, "per input",
     "fixed input reference (input_reference: fixed): nu values or one broadcast"},
    {"terminal_scale", NRTRACK_PARAM_REAL, 1, kOne, 1, 0.0, 1e9, nullptr, "",
     "node N weights = this times the stage weights (0 = the blimp code: X_N unpenalised)"},
    {"terminal_reference", NRTRACK_PARAM_CHOICE, 1, kZero, 1, 0, 1, "trajectory|origin", "",
     "X_N against r(t_N), or against zero (the quadrotor code's unset yref_e)"},
    {"reference_timing", NRTRACK_PARAM_CHOICE, 1, kZero, 1, 0, 1, "nodes|paper_linspace", "",
     "node i samples r(t + i h), or r(t + i N h/(N-1)) as the quadrotor code's linspace"},
    {"rate_states", NRTRACK_PARAM_INT, 0, kMinusOne, 1, -1, 1000, nullptr, "",
     "-1: output rates from the model (world frame); else 4 state indices compared with rdot "
     "(blimp code: 0,1,2,5 = body vx vy vz wz)"},
    {"wrap_yaw", NRTRACK_PARAM_BOOL, 1, kOne, 1, 0, 1, nullptr, "",
     "wrap angle-output errors to (-pi, pi] (the original codes did not)"},
    {"input_lower", NRTRACK_PARAM_REAL, 0, kLowerInf, 1, -INFINITY, INFINITY, nullptr,
     "per input", "lower input bounds (nu values or one broadcast; -.inf = none)"},
    {"input_upper", NRTRACK_PARAM_REAL, 0, kUpperInf, 1, -INFINITY, INFINITY, nullptr,
     "per input", "upper input bounds (nu values or one broadcast; .inf = none)"},
    {"algorithm", NRTRACK_PARAM_CHOICE, 1, kOne, 1, 0, 3, "slsqp|lbfgs|mma|ccsaq", "",
     "NLopt local gradient algorithm, all with the input box native (lbfgs: fastest measured)"},
    {"scaling", NRTRACK_PARAM_CHOICE, 1, kZero, 1, 0, 1, "curvature|box", "",
     "decision variables: unit Gauss-Newton diagonal per node (curvature) or input box -> [-1, 1]"},
    {"max_evaluations", NRTRACK_PARAM_INT, 1, kMaxEvals, 1, 1, 1e7, nullptr, "",
     "budget per solve: objective+gradient evaluations; reaching it counts a budget hit"},
    {"max_time_s", NRTRACK_PARAM_REAL, 1, kZero, 1, 0.0, 100.0, nullptr, "s",
     "wall-clock budget per solve, 0 = none (a time budget makes runs machine-dependent)"},
    {"rti_iterations", NRTRACK_PARAM_INT, 1, kZero, 1, 0, 1e6, nullptr, "",
     "> 0: real-time iteration, stop after this many evaluations (not a budget hit)"},
    {"ftol_rel", NRTRACK_PARAM_REAL, 1, kTol, 1, 0.0, 1.0, nullptr, "",
     "stop when the cost changes by less than this fraction"},
    {"xtol_rel", NRTRACK_PARAM_REAL, 1, kTol, 1, 0.0, 1.0, nullptr, "",
     "stop when the scaled inputs change by less than this fraction"},
    {"warm_start", NRTRACK_PARAM_BOOL, 1, kOne, 1, 0, 1, nullptr, "",
     "start each solve from the previous plan shifted by the elapsed time (false: from u_ref)"},
};

namespace {

// nx/nu/ny-long vector, or one value broadcast.
std::vector<double> sized(const sdk::Params& p, const char* key, int n) {
  std::vector<double> v = p.vector(key);
  if (v.size() == 1) return std::vector<double>(n, v[0]);
  if (static_cast<int>(v.size()) != n)
    throw sdk::ParamError(key, std::string("expected 1 or ") + std::to_string(n) +
                                   " values, got " + std::to_string(v.size()));
  return v;
}

}  // namespace

NmpcConfig read_config(const sdk::Params& p, const sdk::Vehicle& v) {
  const int nx = v.nx(), nu = v.nu(), ny = v.ny();
  NmpcConfig c;
  c.rate_hz = p.real("rate_hz");
  c.horizon_steps = p.integer("horizon_steps");
  c.step_s = p.real("step_s");
  c.integrator = static_cast<Integrator>(p.choice("integrator"));
  c.q_output = sized(p, "q_output", ny);
  c.q_output_rate = sized(p, "q_output_rate", ny);
  c.q_state = sized(p, "q_state", nx);
  c.r_input = sized(p, "r_input", nu);
  c.input_reference = static_cast<InputReference>(p.choice("input_reference"));
  c.u_ref = sized(p, "u_ref", nu);
  c.terminal_scale = p.real("terminal_scale");
  c.terminal_reference = static_cast<TerminalReference>(p.choice("terminal_reference"));
  c.reference_timing = static_cast<ReferenceTiming>(p.choice("reference_timing"));
  const std::vector<double> rs = p.vector("rate_states");
  if (!(rs.size() == 1 && rs[0] < 0)) {
    if (static_cast<int>(rs.size()) != ny)
      throw sdk::ParamError("rate_states", "expected -1 or " + std::to_string(ny) +
                                               " state indices, got " +
                                               std::to_string(rs.size()) + " values");
    for (double s : rs) {
      if (s < 0 || s >= nx)
        throw sdk::ParamError("rate_states", "state index " + std::to_string(int(s)) +
                                                 " outside 0.." + std::to_string(nx - 1));
      c.rate_states.push_back(static_cast<int>(s));
    }
  }
  c.wrap_yaw = p.flag("wrap_yaw");
  c.input_lower = sized(p, "input_lower", nu);
  c.input_upper = sized(p, "input_upper", nu);
  for (int i = 0; i < nu; ++i)
    if (!(c.input_lower[i] <= c.input_upper[i]))
      throw sdk::ParamError("input_upper", "input " + std::to_string(i) +
                                               ": upper bound below the lower bound");
  c.algorithm = static_cast<Algorithm>(p.choice("algorithm"));
  c.scaling = static_cast<Scaling>(p.choice("scaling"));
  c.max_evaluations = p.integer("max_evaluations");
  c.max_time_s = p.real("max_time_s");
  c.rti_iterations = p.integer("rti_iterations");
  c.ftol_rel = p.real("ftol_rel");
  c.xtol_rel = p.real("xtol_rel");
  c.warm_start = p.flag("warm_start");
  if (c.reference_timing == ReferenceTiming::kPaperLinspace && c.horizon_steps < 2)
    throw sdk::ParamError("reference_timing", "paper_linspace needs horizon_steps >= 2");
  return c;
}

}  // namespace nrtrack::nmpc
