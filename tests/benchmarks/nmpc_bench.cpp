// SPDX-License-Identifier: BSD-3-Clause
// nmpc_bench.cpp — NMPC solve times per NLopt algorithm on both paper configs, measured where
// they matter: every tick of a closed-loop flight of the paper trajectory (warm starts, the
// hover-to-trajectory step, saturation), through the real plugins and simulator.
//
// One benchmark iteration is one flight; the reported time is the median solve (wall), and the
// counters give median, p99 and max solve time (us, wall and thread CPU), evaluations per solve,
// budget hits and the flight's RMSE. Run e.g.
//   nmpc_bench --benchmark_filter='blimp' --benchmark_counters_tabular=true
#include "closed_loop.hpp"
#include "config_loading.hpp"
#include "test_vehicles.hpp"

#include <nmpc_controller.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

struct Case {
  const char* vehicle;
  const char* config;
  const char* trajectory;
  double duration_s;  // the blimp's whole Circle A; the quadrotor's hover, step in and 12 s of circle
};

const Case kBlimp{"blimp", "nmpc-blimp", "circle_horz", 53.0};
const Case kQuadrotor{"quadrotor", "nmpc-quadrotor", "circle_horz", 20.0};

// NMPC_BENCH_SET="key=value;key=value" adds overrides to every flight (quick experiments).
std::vector<std::string> env_overrides() {
  std::vector<std::string> out;
  const char* env = std::getenv("NMPC_BENCH_SET");
  std::string item;
  for (const char* p = env ? env : ""; ; ++p) {
    if (*p == ';' || *p == '\0') {
      if (!item.empty()) out.push_back(item);
      item.clear();
      if (*p == '\0') break;
    } else {
      item += *p;
    }
  }
  return out;
}

void fly_case(benchmark::State& state, const Case& c, const std::string& algorithm,
              std::vector<std::string> extra) {
  extra.push_back("algorithm=" + algorithm);
  for (const auto& o : env_overrides()) extra.push_back(o);
  nrtrack::test::FlightOptions o;
  o.sim.duration_s = c.duration_s;
  o.cpu_timing = true;
  nrtrack::test::Flight f;
  for (auto _ : state) {
    f = nrtrack::test::fly(c.vehicle, c.trajectory, c.config, extra, o);
    state.SetIterationTime(1e-6 * f.compute.median_us);
  }
  // Wall clock as `nrtrack simulate` sees it, and thread CPU time (robust to a busy machine).
  state.counters["median_us"] = f.compute.median_us;
  state.counters["p99_us"] = f.compute.p99_us;
  state.counters["max_us"] = f.compute.max_us;
  state.counters["cpu_median_us"] = f.compute_cpu.median_us;
  state.counters["cpu_p99_us"] = f.compute_cpu.p99_us;
  state.counters["cpu_max_us"] = f.compute_cpu.max_us;
  state.counters["evals"] = f.counters.at("evaluations_per_solve");
  state.counters["budget_hits"] = f.counters.at("budget_hits");
  state.counters["fallbacks"] = f.counters.at("fallbacks");
  state.counters["rmse_m"] = f.tracking.rmse_position_m;
  state.counters["diverged"] = f.result.diverged ? 1 : 0;
}

int circle(double t, double* r, double* rd, double*) {
  r[0] = 0.6 * std::cos(0.5 * t);
  r[1] = 0.6 * std::sin(0.5 * t);
  r[2] = -0.7;
  r[3] = 0.0;
  rd[0] = -0.3 * std::sin(0.5 * t);
  rd[1] = 0.3 * std::cos(0.5 * t);
  rd[2] = rd[3] = 0.0;
  return 0;
}

// One J(U) with its adjoint gradient: the unit of work every NLopt evaluation costs.
template <class Vehicle>
void objective_and_gradient(benchmark::State& state, Vehicle v, const char* config) {
  nrtrack::nmpc::NmpcController c(nrtrack::test::load_nmpc_config(config, v.vehicle()),
                                  v.vehicle());
  nrtrack::test::FunctionReference ref(&circle);
  c.targets().sample(nrtrack::sdk::Reference(ref.c), 0.0);
  const auto& cfg = c.config();
  const int nu = v.vehicle().nu(), n = cfg.horizon_steps * nu;
  std::vector<double> x(v.vehicle().nx(), 0.0), U(n), g(n);
  x[v.vehicle().output_state(2)] = -0.6;
  for (int i = 0; i < n; ++i) {
    const int k = i % nu;
    U[i] = 0.5 * (cfg.input_lower[k] + cfg.input_upper[k]) +
           0.1 * (cfg.input_upper[k] - cfg.input_lower[k]) * std::sin(i);
  }
  c.shooting().set_initial_state(x.data());
  for (auto _ : state) benchmark::DoNotOptimize(c.shooting().evaluate(U.data(), g.data()));
}

void register_all() {
  benchmark::RegisterBenchmark("objective_gradient/nmpc-blimp", [](benchmark::State& s) {
    objective_and_gradient(s, nrtrack::test::make_blimp(), "nmpc-blimp");
  });
  benchmark::RegisterBenchmark("objective_gradient/nmpc-quadrotor", [](benchmark::State& s) {
    objective_and_gradient(s, nrtrack::test::make_quadrotor(), "nmpc-quadrotor");
  });
  for (const Case* c : {&kBlimp, &kQuadrotor})
    for (const char* algorithm : {"slsqp", "lbfgs", "mma", "ccsaq"}) {
      const std::string name = std::string(c->config) + "/" + algorithm;
      benchmark::RegisterBenchmark(name.c_str(),
                                   [c, algorithm](benchmark::State& s) {
                                     fly_case(s, *c, algorithm, {});
                                   })
          ->UseManualTime()
          ->Iterations(1)
          ->Unit(benchmark::kMicrosecond);
    }
  // Budget and real-time-iteration sweeps with the default algorithm: what the tail costs.
  for (const Case* c : {&kBlimp, &kQuadrotor})
    for (const char* variant : {"max_evaluations=50", "max_evaluations=100", "rti_iterations=3",
                                "rti_iterations=10"}) {
      const std::string name = std::string(c->config) + "/lbfgs/" + variant;
      benchmark::RegisterBenchmark(name.c_str(),
                                   [c, variant](benchmark::State& s) {
                                     fly_case(s, *c, "lbfgs", {variant});
                                   })
          ->UseManualTime()
          ->Iterations(1)
          ->Unit(benchmark::kMicrosecond);
    }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
