// SPDX-License-Identifier: BSD-3-Clause
// End to end: `nrtrack codegen` for both vehicles in double and float, the generated C compiled
// strictly (warnings are errors, no heap, no writable globals), run on fixed inputs, and
// compared with the C++ side: the vehicle plugins' f and Jacobians, and the nr plugin's steps
// through the plugin loader.
#include "c_toolchain.hpp"

#include <nrtrack/config/param_set.hpp>
#include <nrtrack/plugin_loader/instances.hpp>
#include <nrtrack/plugin_loader/registry.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace {

using namespace codegen_test;

struct Point {
  std::vector<double> x, u, r, rdot, u0;
};

struct Case {
  std::string name, vehicle, config;
  std::vector<Point> points;
};

constexpr int kTicks = 3;

// docs/original-code.md#blimp-nr: the authors' blimp configuration (RK4 120 x 0.01 s, rate term, I-CBF,
// +1e-4 I) at 1/0.033 Hz, with the spec's test vector as the first point.
Case blimp_case() {
  Case c;
  c.name = "blimp";
  c.vehicle = "blimp";
  c.config = R"(plugin: nr
rate_hz: 30.303030303030305
lookahead_s: 1.2
predictor: rk4
predictor_step_s: 0.01
alpha: [30, 30, 30, 20]
alpha_on: outputs
rate_term: true
jacobian_regularization: 1.0e-4
cbf: true
cbf_lower: [-0.035, -0.035, -0.4, -0.001]
cbf_upper: [0.035, 0.035, 0.4, 0.001]
cbf_gamma: 1.0
cbf_switch: 0
initial_input: [0, 0, -1.4709, 0]
)";
  Point spec;
  spec.x = {0, 0, 0, 0, 0, 0, 0.8, 0, -1.3, 0, 0, 0};
  spec.u = {0.01, -0.02, 0.05, 0.0005};
  spec.r = {0.79110172, 0.11898765, -1.3, 0};
  spec.rdot = {-0.01495243, 0.09941277, 0, 0};
  spec.u0 = {0, 0, 0, 0};
  Point moving;
  moving.x = {0.1, -0.05, 0.02, 0.01, -0.02, 0.03, 0.5, -0.3, -1.2, 0.05, -0.04, 0.6};
  moving.u = {-0.02, 0.03, -0.1, 0.0008};
  moving.r = {0.6, -0.2, -1.25, 0.7};
  moving.rdot = {0.05, 0.02, 0, 0.01};
  moving.u0 = {0, 0, 0, 0};
  c.points = {spec, moving};
  return c;
}

// docs/original-code.md#quadrotor-nr: TCST-NR (Euler 8 x 0.1 s, alpha on the inputs, I-CBF, no rate term).
Case quadrotor_case() {
  Case c;
  c.name = "quadrotor";
  c.vehicle = "quadrotor";
  c.config = R"(plugin: nr
rate_hz: 100
lookahead_s: 0.8
predictor: euler
predictor_step_s: 0.1
alpha: [20, 30, 30, 30]
alpha_on: inputs
cbf: true
cbf_lower: [0.5, -0.8, -0.8, -0.8]
cbf_upper: [27, 0.8, 0.8, 0.8]
cbf_gamma: 1.0
cbf_switch: 0
)";
  Point hover;
  hover.x = {0, 0, -1, 0, 0, 0, 0, 0, 0};
  hover.u = {14.709, 0, 0, 0};
  hover.r = {0.5, 0, -1.2, 0.3};
  hover.rdot = {0, 0, 0, 0};
  hover.u0 = {14.709, 0, 0, 0};
  Point moving;
  moving.x = {0.3, -0.2, -1.0, 0.2, 0.1, -0.05, 0.1, -0.05, 0.7};
  moving.u = {15, 0.1, -0.05, 0.2};
  moving.r = {0.8, -0.4, -1.5, 7.0};  // a yaw reference a turn away: the error wraps
  moving.rdot = {0.1, 0, 0, 0.2};
  moving.u0 = {15, 0.1, -0.05, 0.79};  // next to the rate bound: the barrier acts
  c.points = {hover, moving};
  return c;
}

// The paths the first two leave out: RK4 with the rate term on the quadrotor, the damped
// least-squares solve (forced by a threshold no J passes), both barrier bounds.
Case damped_case() {
  Case c = quadrotor_case();
  c.name = "quadrotor_damped";
  c.config = R"(plugin: nr
rate_hz: 50
lookahead_s: 0.6
predictor: rk4
predictor_step_s: 0.05
alpha: [2, 3, 3, 3]
alpha_on: outputs
rate_term: true
singular_threshold: 1.0
pinv_damping: 1.0e-3
cbf: true
cbf_lower: [5, -0.5, -0.5, -0.5]
cbf_upper: [25, 0.5, 0.5, 0.5]
cbf_gamma: [1, 2, 2, 2]
cbf_both_bounds: true
)";
  return c;
}

std::string check_program(const Case& c, const std::string& p) {
  const size_t n = c.points.size();
  auto table = [&](const char* name, auto member) {
    std::string t = "static const double " + std::string(name) + "[" + std::to_string(n) + "][" +
                    std::to_string((c.points[0].*member).size()) + "] = {";
    for (size_t k = 0; k < n; ++k) t += (k ? ", " : "") + c_doubles(c.points[k].*member);
    return t + "};\n";
  };
  std::string s = "#include \"" + p + "nr.h\"\n#include <stdio.h>\n";
  s += table("xs", &Point::x) + table("us", &Point::u) + table("rs", &Point::r) +
       table("rdots", &Point::rdot) + table("u0s", &Point::u0);
  s += "#define NPOINTS " + std::to_string(n) + "\n#define TICKS " + std::to_string(kTicks) + "\n";
  std::string body = R"(
static void print(const char* name, int k, const @real* v, int n) {
  int i;
  printf("%s%d", name, k);
  for (i = 0; i < n; ++i) printf(" %.17g", (double)v[i]);
  printf("\n");
}
int main(void) {
  int k, i, tick;
  for (k = 0; k < NPOINTS; ++k) {
    @real x[@NX], u[@NU], xdot[@NX], A[@NX * @NX], B[@NX * @NU];
    @real dx[@NX * 2], du[@NU * 2], jv[@NX * 2], r[@NY], rdot[@NY], u0[@NU], cmd[@NU];
    @nr_state s;
    for (i = 0; i < @NX; ++i) x[i] = (@real)xs[k][i];
    for (i = 0; i < @NU; ++i) u[i] = (@real)us[k][i];
    for (i = 0; i < @NY; ++i) r[i] = (@real)rs[k][i];
    for (i = 0; i < @NY; ++i) rdot[i] = (@real)rdots[k][i];
    for (i = 0; i < @NU; ++i) u0[i] = (@real)u0s[k][i];
    /* Two fixed directions: a ramp over the states, and the inputs alternating. */
    for (i = 0; i < @NX * 2; ++i) dx[i] = (@real)(i < @NX ? 0.1 * (i + 1) : (i % 3) - 1.0);
    for (i = 0; i < @NU * 2; ++i) du[i] = (@real)(i % 2 ? -0.5 : 1.0);
    @f(x, u, xdot);
    print("f", k, xdot, @NX);
    @jacobian(x, u, NULL, A, B);
    print("A", k, A, @NX * @NX);
    print("B", k, B, @NX * @NU);
    @jvp(x, u, 2, dx, du, NULL, jv);
    print("jvp", k, jv, @NX * 2);
    @nr_reset(&s, u0);
    print("held", k, s.u, @NU);
    for (tick = 0; tick < TICKS; ++tick) {
      const int rc = @nr_step(&s, x, r, rdot, cmd);
      printf("rc%d_%d %d\n", k, tick, rc);
      printf("u%d_", k);
      print("", tick, cmd, @NU);
    }
    printf("damped%d %lu\ncbf%d %lu\n", k, s.damped_pinv, k, s.cbf_active);
  }
  return 0;
}
)";
  // @real, @NX, ... -> the prefixed names.
  const std::string macro = [&] {
    std::string m = p;
    for (auto& ch : m) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return m;
  }();
  auto replace_all = [](std::string& text, const std::string& from, const std::string& to) {
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  };
  replace_all(body, "@NX", macro + "NX");
  replace_all(body, "@NU", macro + "NU");
  replace_all(body, "@NY", macro + "NY");
  replace_all(body, "@real", p + "real");
  replace_all(body, "@", p);
  return s + body;
}

// The C++ side of one point: model values from the vehicle plugin, steps from the nr plugin.
struct Expected {
  std::vector<double> f, A, B, jvp;
  std::vector<double> held;             // the input reset() holds
  std::vector<std::vector<double>> u;  // per tick
  double damped = 0, cbf = 0;
};

struct ConstantReference {
  std::vector<double> r, rdot;
  static int sample(void* ctx, double, double* r, double* rdot, double*) {
    auto* self = static_cast<ConstantReference*>(ctx);
    std::copy(self->r.begin(), self->r.end(), r);
    if (rdot) std::copy(self->rdot.begin(), self->rdot.end(), rdot);
    return 0;
  }
};

Expected expected(const Case& c, const Point& p, const std::string& config_path) {
  nrtrack::plugins::Registry registry;
  registry.load({NRTRACK_PLUGIN_DIR});
  const auto& vp = registry.find(NRTRACK_KIND_VEHICLE, c.vehicle);
  nrtrack::config::ParamSet vparams(*vp.desc);
  nrtrack::plugins::Vehicle v(vp, vparams.values());
  const int nx = v.nx(), nu = v.nu();
  Expected e;
  e.f.resize(nx);
  e.A.resize(nx * nx);
  e.B.resize(nx * nu);
  v.f(p.x.data(), p.u.data(), e.f.data());
  v.jacobian(p.x.data(), p.u.data(), nullptr, e.A.data(), e.B.data());
  e.jvp.assign(nx * 2, 0.0);
  for (int col = 0; col < 2; ++col)
    for (int i = 0; i < nx; ++i) {
      double s = 0;
      for (int j = 0; j < nx; ++j) {
        const int at = col * nx + j;
        s += e.A[j * nx + i] * (at < nx ? 0.1 * (at + 1) : (at % 3) - 1.0);
      }
      for (int j = 0; j < nu; ++j) s += e.B[j * nx + i] * ((col * nu + j) % 2 ? -0.5 : 1.0);
      e.jvp[col * nx + i] = s;
    }

  const auto& cp = registry.find(NRTRACK_KIND_CONTROLLER, "nr");
  nrtrack::config::ParamSet cparams(*cp.desc);
  cparams.apply(nrtrack::config::ConfigFile::load(config_path));
  nrtrack::plugins::Controller controller(cp, cparams.values(), v);
  ConstantReference ref{p.r, p.rdot};
  const nrtrack_reference abi_ref{&ref, v.ny(), &ConstantReference::sample};
  controller.reset(0.0, p.x.data(), p.u0.data());
  e.held = cparams.get("initial_input").empty() ? p.u0 : cparams.get("initial_input");
  for (int tick = 0; tick < kTicks; ++tick) {
    std::vector<double> u(nu);
    std::string error;
    EXPECT_TRUE(controller.step(tick * controller.period(), p.x.data(), abi_ref, u.data(), &error))
        << error;
    e.u.push_back(u);
  }
  for (const auto& counter : controller.counters()) {
    if (std::string(counter.name) == "damped_pinv") e.damped = counter.value;
    if (std::string(counter.name) == "cbf_active") e.cbf = counter.value;
  }
  return e;
}

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// |c - cpp| <= tol * max(|cpp|_inf, floor), entry by entry: relative to the vector's scale, so
// structural zeros and tiny entries do not demand more than the arithmetic can give.
void expect_close(const std::vector<double>& c, const std::vector<double>& cpp, double tol,
                  double floor, const std::string& what) {
  ASSERT_EQ(c.size(), cpp.size()) << what;
  const double scale = std::max(max_abs(cpp), floor);
  double worst = 0;
  for (size_t i = 0; i < c.size(); ++i) worst = std::max(worst, std::abs(c[i] - cpp[i]));
  EXPECT_LE(worst, tol * scale) << what << ": worst difference " << worst << " at scale " << scale;
  // NRTRACK_CODEGEN_REPORT=1 prints the agreement reached, for docs/codegen.md.
  if (std::getenv("NRTRACK_CODEGEN_REPORT"))
    std::printf("agreement %-36s %.2e\n", what.c_str(), worst / scale);
}

void run_case(const Case& c, bool single) {
  const std::string dir = fresh_folder(c.name + (single ? "_float" : "_double"));
  const std::string config = dir + "/nr.yaml", gen = dir + "/generated", p = c.vehicle + "_";
  write_text(config, c.config);
  const auto generated = run(std::string(NRTRACK_BINARY_DIR) + "/bin/nrtrack codegen --vehicle " +
                             c.vehicle + " --config " + config + (single ? " --float" : " --double") +
                             " --out " + gen);
  ASSERT_EQ(generated.code, 0) << generated.text;
  for (const char* f : {"model.h", "model.c", "nr.h", "nr.c"})
    ASSERT_TRUE(std::filesystem::exists(gen + "/" + p + f)) << p + f;
  for (const char* f : {"main.c", "CMakeLists.txt", "Makefile"})
    ASSERT_TRUE(std::filesystem::exists(gen + "/" + f)) << f;

  // Warning-free under strict flags; no heap and no writable globals in the objects.
  const std::vector<std::string> sources = {p + "model.c", p + "nr.c"};
  ASSERT_EQ(compile_objects(gen, sources, single), "");
  for (const auto& s : sources) {
    EXPECT_EQ(heap_calls(gen + "/" + s + ".o"), std::vector<std::string>{}) << s;
    EXPECT_EQ(writable_data(gen + "/" + s + ".o"), std::vector<std::string>{}) << s;
  }

  write_text(dir + "/check.c", check_program(c, p));
  const auto ran = build_and_run(dir, "check.c", sources, gen);
  ASSERT_EQ(ran.code, 0) << ran.text;
  const auto out = parse_named_numbers(ran.text);

  // Double: the same arithmetic up to rounding. Float: single-precision rounding through
  // hundreds of integrator stages and a 4 x 4 solve.
  const double model_tol = single ? 1e-5 : 1e-13;
  const double nr_tol = single ? 1e-4 : 1e-12;
  for (size_t k = 0; k < c.points.size(); ++k) {
    const std::string key = std::to_string(k);
    SCOPED_TRACE(c.name + (single ? " float" : " double") + ", point " + key);
    const Expected e = expected(c, c.points[k], config);
    const std::string label = c.name + (single ? " float " : " double ") + key + " ";
    expect_close(out.at("f" + key), e.f, model_tol, 1.0, label + "f");
    expect_close(out.at("A" + key), e.A, model_tol, 1.0, label + "A");
    expect_close(out.at("B" + key), e.B, model_tol, 1.0, label + "B");
    expect_close(out.at("jvp" + key), e.jvp, model_tol, 1.0, label + "jvp");
    expect_close(out.at("held" + key), e.held, single ? 1e-7 : 0.0, 1.0, label + "held input");
    for (int tick = 0; tick < kTicks; ++tick) {
      const std::string t = key + "_" + std::to_string(tick);
      const double rc = out.at("rc" + t).at(0);
      ASSERT_TRUE(rc == 0 || rc == 16) << "rc " << rc;  // 16: clamped into the limits, a success
      const auto& c_u = out.at("u" + t);
      expect_close(c_u, e.u[tick], nr_tol, 1e-3, label + "u tick " + std::to_string(tick));
      // The update itself, dt u', against its own size: u can be large next to its change
      // (hover thrust), which would hide an error in the flow.
      const auto& c_before = tick ? out.at("u" + key + "_" + std::to_string(tick - 1)) : out.at("held" + key);
      const auto& cpp_before = tick ? e.u[tick - 1] : e.held;
      std::vector<double> c_step(c_u.size()), cpp_step(c_u.size());
      for (size_t j = 0; j < c_u.size(); ++j) {
        c_step[j] = c_u[j] - c_before[j];
        cpp_step[j] = e.u[tick][j] - cpp_before[j];
      }
      expect_close(c_step, cpp_step, single ? 1e-4 : 1e-12, 1e-6,
                   label + "du tick " + std::to_string(tick));
    }
    if (!single) {
      EXPECT_EQ(out.at("damped" + key)[0], e.damped);
      EXPECT_EQ(out.at("cbf" + key)[0], e.cbf);
    }
  }
}

TEST(GeneratedC, BlimpDouble) { run_case(blimp_case(), false); }
TEST(GeneratedC, BlimpFloat) { run_case(blimp_case(), true); }
TEST(GeneratedC, QuadrotorDouble) { run_case(quadrotor_case(), false); }
TEST(GeneratedC, QuadrotorFloat) { run_case(quadrotor_case(), true); }
TEST(GeneratedC, DampedSolveBothBoundsDouble) { run_case(damped_case(), false); }
TEST(GeneratedC, DampedSolveBothBoundsFloat) { run_case(damped_case(), true); }

// docs/original-code.md#first-blimp-tick: the authors' first command from the test state, to its digits.
TEST(GeneratedC, BlimpReproducesTheSpecTestVector) {
  for (bool single : {false, true}) {
    const Case c = blimp_case();
    const std::string dir = fresh_folder(std::string("first_blimp_tick_") + (single ? "float" : "double"));
    write_text(dir + "/nr.yaml", c.config + "input_clamp: false  # the original's: fy passes its bound\n");
    const auto generated = run(std::string(NRTRACK_BINARY_DIR) + "/bin/nrtrack codegen --vehicle blimp --config " +
                               dir + "/nr.yaml" + (single ? " --float" : "") + " --out " + dir + "/generated");
    ASSERT_EQ(generated.code, 0) << generated.text;
    write_text(dir + "/check.c", check_program(c, "blimp_"));
    const auto ran = build_and_run(dir, "check.c", {"blimp_model.c", "blimp_nr.c"}, dir + "/generated");
    ASSERT_EQ(ran.code, 0) << ran.text;
    const auto u1 = parse_named_numbers(ran.text).at("u0_0");
    const std::vector<double> spec = {0.001155, -0.0388732, 0.0620456, 0.0};
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(u1[i], spec[i], single ? 1e-5 : 6e-7) << "u" << i;
  }
}

}  // namespace
