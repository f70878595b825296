// SPDX-License-Identifier: BSD-3-Clause
// closed_loop.hpp — one simulated flight with the real plugins (dlopen'ed from the build tree),
// the shipped configs, the shared trajectories and the shared simulator: what `nrtrack simulate`
// does, minus the command line.
#pragma once

#include "cpu_timed_nmpc.hpp"

#include <nrtrack/config/param_set.hpp>
#include <nrtrack/metrics/metrics.hpp>
#include <nrtrack/plugin_loader/instances.hpp>
#include <nrtrack/plugin_loader/registry.hpp>
#include <nrtrack/sim/simulator.hpp>
#include <nrtrack/trajectory/trajectory.hpp>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace nrtrack::test {

struct Flight {
  sim::Result result;
  metrics::Tracking tracking;
  metrics::Compute compute;      // wall clock, as the simulator measured it
  metrics::Compute compute_cpu;  // thread CPU time (FlightOptions::cpu_timing only)
  std::map<std::string, double> counters;
};

struct FlightOptions {
  sim::Options sim;
  bool cpu_timing = false;  // run the in-process CPU-timed controller instead of the plugin
};

inline plugins::Registry& plugin_registry() {
  static plugins::Registry* r = [] {
    auto* reg = new plugins::Registry();  // lives until exit: instances close before it
    reg->load({NRTRACK_PLUGIN_DIR});
    return reg;
  }();
  return *r;
}

// `vehicle` and trajectory set share a name ("blimp", "quadrotor"); `config` is a file in
// configs/controllers without .yaml; overrides are "key=value".
inline Flight fly(const std::string& vehicle, const std::string& trajectory,
                  const std::string& config, const std::vector<std::string>& overrides = {},
                  const FlightOptions& options = {}) {
  auto& reg = plugin_registry();
  const auto& vp = reg.find(NRTRACK_KIND_VEHICLE, vehicle);
  config::ParamSet vparams(*vp.desc);
  plugins::Vehicle plant(vp, vparams.values());
  plugins::Vehicle model(vp, vparams.values());
  const auto& cp =
      options.cpu_timing ? cpu_timed_nmpc_plugin() : reg.find(NRTRACK_KIND_CONTROLLER, "nmpc");
  config::ParamSet cparams(*cp.desc);
  cparams.apply(config::ConfigFile::load(std::string(NRTRACK_CONFIG_DIR) +
                                         "/controllers/" + config + ".yaml"));
  for (const auto& o : overrides) cparams.set(o, "test");
  plugins::Controller controller(cp, cparams.values(), model);
  const auto ref = trajectory::make(vehicle, trajectory);
  Flight f;
  cpu_times_us().clear();
  if (options.cpu_timing) cpu_times_us().reserve(1000000);
  f.result = sim::simulate(plant, controller, *ref, options.sim);
  f.compute_cpu = metrics::compute(cpu_times_us(), 1e6 * controller.period());
  f.tracking = metrics::tracking(f.result.log, ref->track_begin(), ref->track_end());
  f.compute = metrics::compute(metrics::solve_times_us(f.result.log), 1e6 * controller.period());
  for (const auto& c : f.result.counters) f.counters[c.name] = c.value;
  return f;
}

}  // namespace nrtrack::test
