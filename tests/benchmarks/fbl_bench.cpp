// SPDX-License-Identifier: BSD-3-Clause
// fbl_bench.cpp — how long one fbl tick takes, on the states of a real closed-loop flight.
//
// A paper-config flight of Circle A (local_loop, 53 s, 2121 ticks) is recorded first; every
// benchmark then replays its (t, x) pairs, so the timings include the states where the model
// is tilted and the barriers are near. Two flights are used: the paper's (barriers inactive, as
// on all eight trajectories) and one with 0.03 rad limits and a 0.5 m start offset (barriers
// active on ~20 % of ticks), which exercises the QP.
//
// Besides the Google Benchmark loops (mean time per step), the summary printed last times
// every tick individually and reports the median and p99 per step for fbl and, when the nr
// plugin is built, for nr on the same states through the same C ABI, with the FBL/NR ratio.
// NLopt's SLSQP on the same QPs is timed too: the reason the QP has its own solver.
#include "abi_param_values.hpp"
#include "barrier_qp.hpp"
#include "fbl_controller.hpp"
#include "in_process_vehicles.hpp"
#include "local_loop.hpp"

#include <benchmark/benchmark.h>
#include <nlopt.hpp>

#include <dlfcn.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace nrtrack::fbl;
using testing::BlimpVehicle;

struct Flight {
  std::vector<double> t;
  std::vector<testing::BlimpState> x;
};

FblConfig paper_config() {
  FblConfig c;
  c.feedforward = false;
  return c;
}

FblConfig tight_config() {
  FblConfig c = paper_config();
  c.roll_limit = c.pitch_limit = 0.03;
  return c;
}

const testing::PaperTrajectory& circle_a() {
  static const testing::PaperTrajectory traj("circle_horz", {0.8, 0.0, -1.3});
  return traj;
}

Flight record(const FblConfig& c, double offset) {
  BlimpVehicle blimp;
  FblController ctrl(c, blimp.vehicle());
  testing::LoopOptions o;
  o.initial_offset = {offset, -offset, offset, 0.0};
  const auto run = testing::run_local_loop(ctrl, blimp.model, circle_a(), o);
  return {run.t, run.x};
}

const Flight& paper_flight() {
  static const Flight f = record(paper_config(), 0.0);
  return f;
}
const Flight& tight_flight() {
  static const Flight f = record(tight_config(), 0.5);
  return f;
}

void run_steps(benchmark::State& state, const FblConfig& c, const Flight& flight) {
  BlimpVehicle blimp;
  FblController ctrl(c, blimp.vehicle());
  const nrtrack_reference ref = circle_a().as_reference();
  double u[4] = {0, 0, 0, 0};
  ctrl.reset(0.0, flight.x[0].data(), u);
  size_t k = 0;
  for (auto _ : state) {
    ctrl.step(flight.t[k], flight.x[k].data(), nrtrack::sdk::Reference(ref), u);
    benchmark::DoNotOptimize(u);
    if (++k == flight.t.size()) k = 0;
  }
  nrtrack_counter counters[4];
  ctrl.counters(counters, 4);
  state.counters["qp_modified_per_tick"] =
      counters[0].value / static_cast<double>(state.iterations());
}

void BM_FblStepPaperConfig(benchmark::State& s) { run_steps(s, paper_config(), paper_flight()); }
void BM_FblStepTightBarriers(benchmark::State& s) { run_steps(s, tight_config(), tight_flight()); }

// The Jacobian alone: one Dual<16> pass through the blimp model.
void BM_BlimpJacobian(benchmark::State& state) {
  BlimpVehicle blimp;
  const auto v = blimp.vehicle();
  const Flight& f = paper_flight();
  double f0[12], jx[144], g[48];
  const double zero[4] = {0, 0, 0, 0};
  size_t k = 0;
  for (auto _ : state) {
    v.jacobian(f.x[k].data(), zero, f0, jx, g);
    benchmark::DoNotOptimize(jx);
    if (++k == f.t.size()) k = 0;
  }
}

// The QPs the tight flight actually posed (those the barriers changed), by our solver and NLopt.
std::vector<BarrierQp> active_qps() {
  BlimpVehicle blimp;
  FblController ctrl(tight_config(), blimp.vehicle());
  const nrtrack_reference ref = circle_a().as_reference();
  const Flight& f = tight_flight();
  double u[4] = {0, 0, 0, 0};
  ctrl.reset(0.0, f.x[0].data(), u);
  std::vector<BarrierQp> qps;
  for (size_t k = 0; k < f.t.size(); ++k) {
    ctrl.step(f.t[k], f.x[k].data(), nrtrack::sdk::Reference(ref), u);
    if (ctrl.last_solution().modified) qps.push_back(ctrl.last_qp());
  }
  return qps;
}

const std::vector<BarrierQp>& qps() {
  static const std::vector<BarrierQp> q = active_qps();
  return q;
}

void BM_BarrierQpActiveSet(benchmark::State& state) {
  BarrierQpSolution sol;
  size_t k = 0;
  for (auto _ : state) {
    solve_barrier_qp(qps()[k], sol);
    benchmark::DoNotOptimize(sol);
    if (++k == qps().size()) k = 0;
  }
}

Eigen::Vector4d nlopt_barrier_qp(const BarrierQp& qp) {
  nlopt::opt opt(nlopt::LD_SLSQP, 4);
  auto objective = [](unsigned, const double* mu, double* grad, void* data) {
    const auto* q = static_cast<const BarrierQp*>(data);
    double f = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double d = mu[k] - q->u_nom[k];
      f += d * d;
      if (grad) grad[k] = 2 * d;
    }
    return f;
  };
  struct Row {
    const BarrierQp* qp;
    int i;
  } rows[2] = {{&qp, 0}, {&qp, 1}};
  auto constraint = [](unsigned, const double* mu, double* grad, void* data) {
    const auto* r = static_cast<const Row*>(data);
    double c = r->qp->rhs[r->i];
    for (int k = 0; k < 4; ++k) {
      c -= r->qp->lg[r->i][k] * mu[k];
      if (grad) grad[k] = -r->qp->lg[r->i][k];
    }
    return c;
  };
  opt.set_min_objective(objective, const_cast<BarrierQp*>(&qp));
  for (int i = 0; i < qp.rows; ++i) opt.add_inequality_constraint(constraint, &rows[i], 1e-12);
  opt.set_xtol_abs(1e-12);
  std::vector<double> mu(qp.u_nom.data(), qp.u_nom.data() + 4);
  double f;
  try {
    opt.optimize(mu, f);
  } catch (const std::exception&) {
  }
  return Eigen::Vector4d(mu[0], mu[1], mu[2], mu[3]);
}

void BM_BarrierQpNloptSlsqp(benchmark::State& state) {
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(nlopt_barrier_qp(qps()[k]));
    if (++k == qps().size()) k = 0;
  }
}

BENCHMARK(BM_FblStepPaperConfig)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_FblStepTightBarriers)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_BlimpJacobian)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_BarrierQpActiveSet)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_BarrierQpNloptSlsqp)->Repetitions(5)->ReportAggregatesOnly(true);

// ---- per-tick median through the C ABI, fbl against nr ----------------------------------

struct LoadedController {
  const nrtrack_plugin* plugin = nullptr;
  void* self = nullptr;
};

LoadedController load_controller(const std::string& name, const nrtrack_vehicle_model& model) {
  const std::string so = std::string(NRTRACK_PLUGIN_DIR) + "/libnrtrack_" + name + ".so";
  if (!std::filesystem::exists(so)) return {};
  void* h = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!h) return {};
  auto entry = reinterpret_cast<nrtrack_plugin_entry_fn>(dlsym(h, NRTRACK_ENTRY_SYMBOL));
  if (!entry) return {};
  LoadedController c{entry(), nullptr};
  const std::string config =
      std::string(NRTRACK_CONFIG_DIR) + "/controllers/" + name + "-blimp.yaml";
  const YAML::Node file =
      std::filesystem::exists(config) ? YAML::LoadFile(config) : YAML::Node();
  const testing::AbiParamValues params(*c.plugin, file);
  nrtrack_error err{};
  c.self = c.plugin->controller_vt->create(params.values.data(), &model, &err);
  if (!c.self) std::fprintf(stderr, "%s: create failed: %s\n", name.c_str(), err.message);
  return c;
}

struct TickTimes {
  double median_us = 0.0, p99_us = 0.0;
  bool ok = false;
};

// Times every tick of the flight separately, `passes` times over, through the vtable.
TickTimes time_ticks(const LoadedController& c, const Flight& f, int passes) {
  TickTimes out;
  if (!c.self) return out;
  const auto& vt = *c.plugin->controller_vt;
  const nrtrack_reference ref = circle_a().as_reference();
  std::vector<double> samples;
  samples.reserve(f.t.size() * passes);
  nrtrack_error err{};
  for (int pass = 0; pass < passes; ++pass) {
    double u[4] = {0, 0, 0, 0};
    if (vt.reset(c.self, 0.0, f.x[0].data(), u, &err) != 0) return out;
    for (size_t k = 0; k < f.t.size(); ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      const int rc = vt.step(c.self, f.t[k], f.x[k].data(), &ref, u, &err);
      const auto t1 = std::chrono::steady_clock::now();
      if (rc != 0) return out;
      samples.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  std::sort(samples.begin(), samples.end());
  out.median_us = samples[samples.size() / 2];
  out.p99_us = samples[samples.size() * 99 / 100];
  out.ok = true;
  return out;
}

void print_summary() {
  BlimpVehicle blimp;
  const nrtrack_vehicle_model model = blimp.handle();
  const LoadedController fbl = load_controller("fbl", model);
  const LoadedController nr = load_controller("nr", model);
  const TickTimes f_paper = time_ticks(fbl, paper_flight(), 5);
  const TickTimes f_tight = time_ticks(fbl, tight_flight(), 5);
  const TickTimes n_paper = time_ticks(nr, paper_flight(), 1);
  std::printf("\nper-tick wall time through the C ABI (Circle A flight, %zu ticks):\n",
              paper_flight().t.size());
  if (f_paper.ok)
    std::printf("  fbl, paper config          median %7.2f us   p99 %7.2f us   (goal <= 20 us)\n",
                f_paper.median_us, f_paper.p99_us);
  else
    std::printf("  fbl plugin not found in %s\n", NRTRACK_PLUGIN_DIR);
  if (f_tight.ok)
    std::printf("  fbl, barriers active       median %7.2f us   p99 %7.2f us\n",
                f_tight.median_us, f_tight.p99_us);
  if (n_paper.ok) {
    std::printf("  nr,  nr-blimp.yaml         median %7.2f us   p99 %7.2f us\n",
                n_paper.median_us, n_paper.p99_us);
    std::printf("  FBL/NR ratio of medians    %.3f   (paper, Table: ~10.4 ms / ~0.86 ms = ~12)\n",
                f_paper.median_us / n_paper.median_us);
  } else {
    std::printf("  nr plugin not built here: no FBL/NR ratio\n");
  }
  if (fbl.self) fbl.plugin->controller_vt->destroy(fbl.self);
  if (nr.self) nr.plugin->controller_vt->destroy(nr.self);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_summary();
  return 0;
}
