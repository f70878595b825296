// SPDX-License-Identifier: BSD-3-Clause
// flight_setup.hpp — a vehicle, a controller from the repository's paper configs and a
// trajectory, wired the way `nrtrack simulate` wires them, for closed-loop tests.
#pragma once

#include <nrtrack/config/param_set.hpp>
#include <nrtrack/metrics/metrics.hpp>
#include <nrtrack/plugin_loader/instances.hpp>
#include <nrtrack/plugin_loader/registry.hpp>
#include <nrtrack/sim/simulator.hpp>
#include <nrtrack/trajectory/trajectory.hpp>

#include <memory>
#include <string>
#include <vector>

namespace nrtrack::testing {

const plugins::Registry& registry();

struct Flight {
  sim::Result result;
  metrics::Tracking metrics;
  double track_begin = 0, track_end = 0;
};

// Flies `controller` (configured from configs/controllers/<controller>-<vehicle>.yaml plus
// `sets`) on the vehicle of configs/vehicles/<vehicle>.yaml along a built-in trajectory.
Flight fly(const std::string& vehicle, const std::string& controller, const std::string& traj,
           double speed = 1.0, const std::vector<std::string>& sets = {},
           const sim::Options& options = {}, const std::string& plant = "");

}  // namespace nrtrack::testing
