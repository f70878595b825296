// SPDX-License-Identifier: BSD-3-Clause
// The generated C against the nr plugin, step by step along a closed-loop run, for every shipped
// configs/controllers/nr-*.yaml and every branch the generator can emit (Euler/RK4, rate term
// off and by both methods, barrier off/one bound/both, regularised, damped pseudo-inverse).
//
// The run is flown by the simulator with the C++ plugin; the generated controller (its pil.c,
// docs/codegen.md) is then handed the same measured state at every tick, with the reference
// sampled where its own header says (t + its reference lead), and must command what the plugin
// commanded. Its held input follows its own commands, so an error anywhere in the step shows
// at once and keeps showing. Double precision: only rounding may differ.
#include "c_toolchain.hpp"

#include <nrtrack/config/param_set.hpp>
#include <nrtrack/plugin_loader/instances.hpp>
#include <nrtrack/plugin_loader/registry.hpp>
#include <nrtrack/sim/simulator.hpp>
#include <nrtrack/trajectory/trajectory.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

namespace {

using namespace codegen_test;
namespace fs = std::filesystem;

struct Variant {
  std::string name, vehicle;
  std::string config;  // a shipped YAML file, or empty for `keys`
  std::vector<std::pair<std::string, std::string>> keys;  // a branch: the base with changes
  // Events the run must show, so the branch is really exercised.
  bool expect_damped = false, expect_barrier = false;
};

// 200 ticks or 5 s from half a metre off the reference, so the flow and the barrier have work.
constexpr double kOffset = 0.5;

using Keys = std::vector<std::pair<std::string, std::string>>;

const Keys kQuadBase = {{"rate_hz", "100"}, {"lookahead_s", "0.8"}, {"alpha", "[20, 30, 30, 30]"},
                        {"cbf_lower", "[0.5, -0.8, -0.8, -0.8]"}, {"cbf_upper", "[27, 0.8, 0.8, 0.8]"}};
const Keys kBlimpBase = {{"rate_hz", "40"}, {"lookahead_s", "1.2"}, {"alpha", "[30, 30, 30, 20]"},
                         {"cbf_lower", "[-0.035, -0.035, -0.4, -0.001]"},
                         {"cbf_upper", "[0.035, 0.035, 0.4, 0.001]"}};

// `base` with `changes` applied, as a flat YAML map.
std::string yaml(Keys base, const Keys& changes) {
  for (const auto& [key, value] : changes) {
    auto at = std::find_if(base.begin(), base.end(), [&](const auto& kv) { return kv.first == key; });
    if (at != base.end()) at->second = value;
    else base.emplace_back(key, value);
  }
  std::string text = "plugin: nr\n";
  for (const auto& [key, value] : base) text += key + ": " + value + "\n";
  return text;
}

std::vector<Variant> variants() {
  std::vector<Variant> v;
  // Every shipped nr config, on the vehicle its name says.
  for (const auto& entry : fs::directory_iterator(std::string(NRTRACK_CONFIG_DIR) + "/controllers")) {
    const std::string file = entry.path().filename().string();
    if (!file.starts_with("nr-") || !file.ends_with(".yaml")) continue;
    const std::string vehicle = file.substr(3, file.find_first_of("-.", 3) - 3);
    v.push_back({file, vehicle, entry.path().string(), {}, false, vehicle == "blimp"});
  }
  std::sort(v.begin(), v.end(), [](const Variant& a, const Variant& b) { return a.name < b.name; });
  // The branches, a few changed keys each.
  const Keys euler = {{"predictor", "euler"}, {"predictor_step_s", "0.1"}};
  auto with = [](Keys a, const Keys& b) { a.insert(a.end(), b.begin(), b.end()); return a; };
  v.push_back({"euler_no_rate_inputs", "quadrotor", "",
               with(euler, {{"alpha_on", "inputs"}, {"cbf_lower", "[0.5, -0.3, -0.3, -0.3]"},
                            {"cbf_upper", "[27, 0.3, 0.3, 0.3]"}}), false, true});
  v.push_back({"euler_rate_sensitivity", "quadrotor", "",
               with(euler, {{"rate_term", "true"}, {"rate_term_method", "sensitivity"},
                            {"alpha", "[2, 2, 2, 2]"}}), false, false});
  v.push_back({"euler_rate_end_state", "quadrotor", "",
               with(euler, {{"rate_term", "true"}, {"rate_term_method", "end_state"},
                            {"alpha", "[2, 2, 2, 2]"}}), false, false});
  v.push_back({"rk4_no_cbf", "quadrotor", "",
               {{"predictor", "rk4"}, {"predictor_step_s", "0.1"}, {"alpha", "[2, 3, 3, 3]"}, {"cbf", "false"}},
               false, false});
  v.push_back({"rk4_both_bounds_damped", "quadrotor", "",
               {{"predictor", "rk4"}, {"predictor_step_s", "0.1"}, {"alpha", "[2, 3, 3, 3]"},
                {"rate_term", "true"}, {"singular_threshold", "1.0"}, {"pinv_damping", "1.0e-3"},
                {"cbf_lower", "[5, -0.2, -0.2, -0.2]"}, {"cbf_upper", "[25, 0.2, 0.2, 0.2]"},
                {"cbf_both_bounds", "true"}},
               true, true});
  v.push_back({"rk4_rate_sensitivity_12", "blimp", "",
               {{"predictor", "rk4"}, {"predictor_step_s", "0.1"}, {"rate_term", "true"},
                {"rate_term_method", "sensitivity"}},
               false, true});
  v.push_back({"rk4_rate_end_state_regularised", "blimp", "",
               {{"predictor", "rk4"}, {"predictor_step_s", "0.1"}, {"rate_term", "true"},
                {"rate_term_method", "end_state"}, {"jacobian_regularization", "1.0e-4"}, {"cbf_switch", "0"}},
               false, true});
  v.push_back({"euler_alpha_inputs_no_cbf", "blimp", "",
               {{"predictor", "euler"}, {"predictor_step_s", "0.05"}, {"alpha_on", "inputs"},
                {"alpha", "[1, 1, 1, 1]"}, {"cbf", "false"}},
               false, false});
  return v;
}

// One tick of the plugin's run, in the PIL protocol's terms.
struct Tick {
  double t;
  std::vector<double> x, u;
};

struct Run {
  std::vector<double> u0;
  std::vector<Tick> ticks;
  double damped = 0, barrier = 0;
};

Run fly_plugin(const Variant& v, const std::string& config, const nrtrack::plugins::Registry& registry,
               const nrtrack::trajectory::Trajectory& reference) {
  const auto& vp = registry.find(NRTRACK_KIND_VEHICLE, v.vehicle);
  nrtrack::config::ParamSet vparams(vp.desc[0]);
  nrtrack::plugins::Vehicle vehicle(vp, vparams.values());
  const auto& cp = registry.find(NRTRACK_KIND_CONTROLLER, "nr");
  nrtrack::config::ParamSet cparams(cp.desc[0]);
  cparams.apply(nrtrack::config::ConfigFile::load(config));
  nrtrack::plugins::Controller controller(cp, cparams.values(), vehicle);

  Run run;
  double r0[4];
  reference.sample(0.0, r0, nullptr, nullptr);
  nrtrack::sim::Options o;
  o.x0.resize(vehicle.nx());
  run.u0.resize(vehicle.nu());
  vehicle.equilibrium(r0, o.x0.data(), run.u0.data());
  o.x0[vehicle.info().output_state[0]] += kOffset;
  o.u0 = run.u0;
  o.duration_s = std::min(5.0, 199 * controller.period());
  const auto result = nrtrack::sim::simulate(vehicle, controller, reference, o);
  EXPECT_FALSE(result.diverged) << v.name << ": " << result.message;
  const auto& log = result.log;
  const int nx = log.nx(), nu = log.nu();
  for (size_t k = 0; k < log.rows(); ++k)
    run.ticks.push_back({log.t[k], {log.x.begin() + k * nx, log.x.begin() + (k + 1) * nx},
                         {log.u.begin() + k * nu, log.u.begin() + (k + 1) * nu}});
  for (const auto& c : result.counters) {
    if (std::string(c.name) == "damped_pinv") run.damped = c.value;
    if (std::string(c.name) == "cbf_active") run.barrier = c.value;
  }
  return run;
}

std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, " %.17g", v);
  return buf;
}

void check(const Variant& v) {
  SCOPED_TRACE(v.name + " (" + v.vehicle + ")");
  const std::string dir = fresh_folder("drift_" + v.name);
  std::string config = v.config;
  if (config.empty()) {
    config = dir + "/" + v.name + ".yaml";
    write_text(config, yaml(v.vehicle == "blimp" ? kBlimpBase : kQuadBase, v.keys));
  }
  nrtrack::plugins::Registry registry;
  registry.load({NRTRACK_PLUGIN_DIR});
  nrtrack::trajectory::Options topt;
  topt.cushion_s = 0.0;  // the quadrotor paths start moving at once
  const auto reference = nrtrack::trajectory::make(v.vehicle, "fig8_horz", topt);
  const Run plugin = fly_plugin(v, config, registry, *reference);
  ASSERT_GT(plugin.ticks.size(), 100u);
  if (v.expect_damped) {
    EXPECT_GT(plugin.damped, 0) << "the damped pseudo-inverse never ran";
  }
  if (v.expect_barrier) {
    EXPECT_GT(plugin.barrier, 0) << "the barrier never acted";
  }

  const auto generated = codegen_test::nrtrack("codegen --vehicle " + v.vehicle + " --config " + config + " --out " + dir + "/gen");
  ASSERT_EQ(generated.code, 0) << generated.text;
  const auto built = run("make -s -C " + dir + "/gen pil CC=" + c_compiler());
  ASSERT_EQ(built.code, 0) << built.text;

  // The generated controller's own timing, from its greeting.
  const auto hello = run("echo | " + dir + "/gen/pil");
  std::istringstream words(hello.text);
  std::string magic, version, name;
  int nx = 0, nu = 0, ny = 0, uses_rate = 0;
  double period = 0, lead = 0;
  words >> magic >> version >> name >> nx >> nu >> ny >> period >> lead >> uses_rate;
  ASSERT_EQ(magic, "NRTRACK-PIL") << hello.text;
  ASSERT_EQ(ny, 4);

  std::string input = "R";
  for (double u : plugin.u0) input += exact(u);
  input += "\n";
  for (const auto& tick : plugin.ticks) {
    double r[4], rdot[4];
    reference->sample(tick.t + lead, r, rdot, nullptr);
    input += "S" + exact(tick.t);
    for (double x : tick.x) input += exact(x);
    for (double value : r) input += exact(value);
    for (double value : rdot) input += exact(uses_rate ? value : 0.0);
    input += "\n";
  }
  write_text(dir + "/ticks.txt", input);
  const auto replay = run(dir + "/gen/pil < " + dir + "/ticks.txt");
  ASSERT_EQ(replay.code, 0) << replay.text;

  std::istringstream lines(replay.text);
  std::string line;
  size_t k = 0;
  double worst = 0, scale = 1e-3;
  for (const auto& tick : plugin.ticks)
    for (double u : tick.u) scale = std::max(scale, std::abs(u));
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] != 'U') continue;
    ASSERT_LT(k, plugin.ticks.size());
    std::istringstream in(line.substr(1));
    int rc = -1;
    double count = 0;
    in >> rc >> count;
    ASSERT_TRUE(rc == 0 || rc == 16) << "tick " << k << ": rc " << rc;  // 16: clamped, a success
    for (int j = 0; j < nu; ++j) {
      double u = NAN;
      in >> u;
      worst = std::max(worst, std::abs(u - plugin.ticks[k].u[j]));
    }
    ++k;
  }
  EXPECT_EQ(k, plugin.ticks.size());
  EXPECT_LE(worst, 1e-9 * scale) << "the generated step drifted from the plugin by " << worst
                                  << " (commands up to " << scale << ")";
  if (std::getenv("NRTRACK_CODEGEN_REPORT"))
    std::printf("drift %-34s %zu ticks, %.1e of %.3g (damped %g, barrier %g)\n", v.name.c_str(), k,
                worst, scale, plugin.damped, plugin.barrier);
}

class Drift : public ::testing::TestWithParam<Variant> {};

// Readable names in the test list instead of the parameter's bytes.
void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }

TEST_P(Drift, GeneratedStepEqualsThePluginsAlongAClosedLoopRun) { check(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Codegen, Drift, ::testing::ValuesIn(variants()),
                         [](const ::testing::TestParamInfo<Variant>& info) {
                           std::string n = info.param.name;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
