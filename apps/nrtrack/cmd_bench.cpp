// SPDX-License-Identifier: BSD-3-Clause
// cmd_bench.cpp — `nrtrack bench`: time each controller's step on states of a real closed-loop
// run, and compare with NR.
#include "subcommand.hpp"
#include <nrtrack/run/json_writer.hpp>
#include <nrtrack/run/option_numbers.hpp>
#include <nrtrack/run/resolve.hpp>

#include <nrtrack/metrics/metrics.hpp>
#include <nrtrack/sim/simulator.hpp>

#include <spdlog/spdlog.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <limits>
#include <map>
#include <optional>

namespace nrtrack::cli {
namespace {

struct BenchOptions {
  std::vector<std::string> vehicles;     // empty: every vehicle plugin found
  std::vector<std::string> controllers;  // empty: every controller supporting the vehicle
  std::string trajectory = "circle_horz";
  std::vector<std::string> sets;
  std::string config;
  int steps = 10000;
  int warmup = 500;
  bool json = false;
};

// Bounded work: the timed samples are kept in memory (8 bytes each).
constexpr int kMaxSteps = 10000000;

// Per-step counts of an iterative controller's work, from a cumulative counter it keeps since
// reset (NMPC's "evaluations" and, for gauss_newton, "iterations"), with the per-solve cap it
// reports beside it ("evaluation_budget", "iteration_budget"; NaN when none).
struct StepCounts {
  StepCounts(const char* name, const char* budget_name)
      : counter(name), budget_counter(budget_name) {}
  const char* counter;
  const char* budget_counter;
  bool counted = false;
  double before = 0.0;         // the counter before the step
  std::vector<double> values;  // per timed step
  metrics::Compute per_step;   // of values (the _us fields hold counts here)
  double budget = std::numeric_limits<double>::quiet_NaN();
};

struct BenchRow {
  std::string vehicle, controller;
  metrics::Compute stats;  // wall clock
  metrics::Compute cpu;    // the thread's CPU time: without the preemptions of a busy machine
  std::vector<StepCounts> counts;  // evaluations, iterations
  std::string controller_isa, vehicle_isa;  // the instruction-set levels the two plugins run at
};

// CPU time this thread has used, in microseconds.
double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e6 * static_cast<double>(ts.tv_sec) + 1e-3 * static_cast<double>(ts.tv_nsec);
}

// The controller's counter `name`, NaN when it keeps none.
double counter_value(const plugins::Controller& c, const char* name) {
  for (const auto& k : c.counters())
    if (k.name && std::strcmp(k.name, name) == 0) return k.value;
  return std::numeric_limits<double>::quiet_NaN();
}

BenchRow bench_one(const VehicleSetup& vehicle, ControllerSetup& ctrl, const BenchOptions& o) {
  const std::string& controller = ctrl.controller.name();
  auto traj = make_trajectory(o.trajectory, vehicle, {});
  // States from a closed-loop run of this controller, so warm starts see consecutive states.
  sim::Options sopt;
  const auto run = sim::simulate(vehicle.vehicle, ctrl.controller, *traj, sopt);
  if (run.log.rows() < 2) throw Failure("bench: the closed-loop run produced no states", kRunFailed);
  const auto ref = sim::as_reference(*traj);
  const int nx = vehicle.vehicle.nx(), nu = vehicle.vehicle.nu();
  std::vector<double> u(nu);
  std::vector<double> samples, cpu;
  samples.reserve(o.steps);
  cpu.reserve(o.steps);
  const size_t rows = run.log.rows();
  std::string error;
  // Counters are read outside the timed call: counters() allocates.
  std::vector<StepCounts> counts{{"evaluations", "evaluation_budget"},
                                 {"iterations", "iteration_budget"}};
  for (auto& c : counts) {
    c.counted = std::isfinite(counter_value(ctrl.controller, c.counter));
    if (c.counted) c.values.reserve(o.steps);
  }
  for (int i = 0; i < o.warmup + o.steps; ++i) {
    const size_t k = static_cast<size_t>(i) % rows;
    const double* x = &run.log.x[k * nx];
    if (k == 0) {
      ctrl.controller.reset(run.log.t[0], x, &run.log.u[0]);
      for (auto& c : counts) c.before = 0.0;  // reset() zeroes the controller's counters
    }
    const double cpu_start = thread_cpu_us();
    const auto start = std::chrono::steady_clock::now();
    const bool ok = ctrl.controller.step(run.log.t[k], x, ref, u.data(), &error);
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::steady_clock::now() - start).count();
    const double cpu_us = thread_cpu_us() - cpu_start;
    if (!ok) throw Failure("bench: " + controller + " failed: " + error, kRunFailed);
    if (i >= o.warmup) {
      samples.push_back(1e-3 * static_cast<double>(ns));
      cpu.push_back(cpu_us);
    }
    for (auto& c : counts) {
      if (!c.counted) continue;
      const double now = counter_value(ctrl.controller, c.counter);
      if (i >= o.warmup) c.values.push_back(now - c.before);
      c.before = now;
    }
  }
  const double period_us = 1e6 * ctrl.controller.period();
  BenchRow row{vehicle.vehicle.name(), controller, metrics::compute(std::move(samples), period_us),
               metrics::compute(std::move(cpu), period_us), std::move(counts), ctrl.plugin->isa,
               vehicle.plugin->isa};
  for (auto& c : row.counts) {
    if (!c.counted) continue;
    c.per_step = metrics::compute(std::move(c.values), 0.0);
    c.budget = counter_value(ctrl.controller, c.budget_counter);
  }
  return row;
}

void run(const BenchOptions& o, const Globals& g) {
  auto registry = open_registry(g);
  std::vector<BenchRow> rows;
  const auto vehicles = o.vehicles.empty() ? registry->names(NRTRACK_KIND_VEHICLE) : o.vehicles;
  const auto controllers =
      o.controllers.empty() ? registry->names(NRTRACK_KIND_CONTROLLER) : o.controllers;
  for (const auto& vname : vehicles) {
    auto vehicle = make_vehicle(*registry, vname);
    for (const auto& c : controllers) {
      const plugins::LoadedPlugin* plugin = nullptr;
      try {
        plugin = &registry->find(NRTRACK_KIND_CONTROLLER, c);
      } catch (const plugins::PluginError& e) {
        throw Failure(std::string("--controller: ") + e.what());
      }
      if (!plugin->supports(vehicle.vehicle.name())) {
        // Expected when every pair is tried; a warning when the user named both.
        const auto level = o.controllers.empty() || o.vehicles.empty() ? spdlog::level::info
                                                                        : spdlog::level::warn;
        spdlog::log(level, "bench: skipping {} on {}: it supports {}", c, vname,
                    plugin->desc->supported_vehicles);
        continue;
      }
      std::optional<ControllerSetup> ctrl;
      try {
        ctrl.emplace(make_controller(*registry, c, o.config, o.sets, vehicle));
      } catch (const Failure& e) {
        // A controller tried by default may still refuse a vehicle it does not know (no config
        // for it and defaults that do not suffice); one the user named makes that an error.
        if (!o.controllers.empty()) throw;
        spdlog::warn("bench: skipping {} on {}: {}", c, vname, e.what());
        continue;
      }
      spdlog::info("bench: {} on {} ({} steps)", c, vname, o.steps);
      rows.push_back(bench_one(vehicle, *ctrl, o));
    }
  }
  std::map<std::string, double> nr_median;
  for (const auto& r : rows)
    if (r.controller == "nr") nr_median[r.vehicle] = r.stats.median_us;
  if (o.json) {
    JsonWriter j;
    j.begin_array();
    for (const auto& r : rows) {
      j.begin_object().field("vehicle", r.vehicle).field("controller", r.controller)
          .field("steps", r.stats.samples).field("mean_us", r.stats.mean_us)
          .field("median_us", r.stats.median_us).field("p99_us", r.stats.p99_us)
          .field("max_us", r.stats.max_us).field("deadline_misses", r.stats.deadline_misses);
      if (nr_median.count(r.vehicle) && nr_median[r.vehicle] > 0)
        j.field("ratio_to_nr", r.stats.median_us / nr_median[r.vehicle]);
      j.key("isa").begin_object().field("controller", r.controller_isa).field("vehicle", r.vehicle_isa)
          .end_object();
      j.key("cpu").begin_object().field("median_us", r.cpu.median_us).field("p99_us", r.cpu.p99_us)
          .field("max_us", r.cpu.max_us).end_object();
      for (const auto& c : r.counts) {
        j.key(c.counter);
        if (!c.counted) {
          j.null();  // the controller keeps no such counter (NR, FBL: no iterative solve)
          continue;
        }
        const auto& e = c.per_step;
        j.begin_object().field("median", e.median_us).field("p99", e.p99_us).field("max", e.max_us)
            .field("mean", e.mean_us).field("budget", c.budget).end_object();
      }
      j.end_object();
    }
    j.end_array();
    std::cout << j.str() << "\n";
    return;
  }
  // Name columns as wide as the longest name (plugins from anywhere), at least the headers.
  int wv = 10, wc = 10;
  for (const auto& r : rows) {
    wv = std::max(wv, static_cast<int>(r.vehicle.size()));
    wc = std::max(wc, static_cast<int>(r.controller.size()));
  }
  std::printf("%-*s %-*s %8s %11s %11s %11s %11s %9s  %s\n", wv, "vehicle", wc, "controller", "steps",
              "median us", "mean us", "p99 us", "max us", "vs NR", "isa");
  for (const auto& r : rows) {
    char ratio[32] = "-";
    if (nr_median.count(r.vehicle) && nr_median[r.vehicle] > 0)
    {
      // Two significant digits below 10 (FBL is 0.021x NR), whole numbers above (NMPC 368x).
      const double q = r.stats.median_us / nr_median[r.vehicle];
      std::snprintf(ratio, sizeof ratio, q >= 10.0 ? "%.0fx" : "%.2gx", q);
    }
    // One level when both plugins run at it, else the controller's/the vehicle's.
    const std::string isa = r.controller_isa == r.vehicle_isa ? r.controller_isa
                                                              : r.controller_isa + "/" + r.vehicle_isa;
    std::printf("%-*s %-*s %8zu %11.2f %11.2f %11.2f %11.2f %9s  %s\n", wv, r.vehicle.c_str(), wc,
                r.controller.c_str(), r.stats.samples, r.stats.median_us, r.stats.mean_us,
                r.stats.p99_us, r.stats.max_us, ratio, isa.c_str());
  }
}

const Registration reg{"bench", 30, [](CLI::App& parent, Globals& g) {
  auto o = std::make_shared<BenchOptions>();
  auto* cmd = parent.add_subcommand("bench", "Time controller steps (median, p99, max) and compare with NR");
  cmd->add_option("--vehicle", o->vehicles,
                  "Vehicles to bench (repeatable; default: every vehicle plugin found)");
  cmd->add_option("--controller", o->controllers,
                  "Controllers to bench (repeatable; default: every one supporting the vehicle)");
  cmd->add_option("--trajectory,-t", o->trajectory, "Trajectory whose closed-loop states are used")
      ->capture_default_str();
  cmd->add_option("--config", o->config, "Controller config: an installed name (nr-blimp-hardware) or "
                  "a YAML file (default: the vehicle's for each controller)")->type_name("NAME|FILE");
  cmd->add_option("--set", o->sets, "Override a controller parameter")->type_name("KEY=VALUE");
  as_count_option(cmd->add_option("--steps", o->steps, "Timed steps per controller, 1 to 10^7")
                      ->capture_default_str(), 1, kMaxSteps);
  as_count_option(cmd->add_option("--warmup", o->warmup, "Untimed steps first, 0 to 10^7")
                      ->capture_default_str(), 0, kMaxSteps);
  cmd->add_flag("--json", o->json,
                "Print [{vehicle, controller, steps, mean_us, median_us, p99_us, max_us, deadline_misses, "
                "ratio_to_nr, cpu: {median_us, p99_us, max_us}, evaluations: {median, p99, max, "
                "mean, budget} | null, iterations: ... | null}]");
  cmd->callback([o, &g] { run(*o, g); });
}};

}  // namespace
}  // namespace nrtrack::cli
