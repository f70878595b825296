// SPDX-License-Identifier: BSD-3-Clause
// platform.hpp — `--platform NAME|FILE.yaml`: the computer the controllers run on
// (configs/platforms/, docs/platforms.md). Per controller, vehicle and trajectory: a compute-time
// model, the control architecture and a power figure for an energy estimate.
#pragma once

#include <nrtrack/sim/simulator.hpp>

#include <optional>
#include <string>
#include <vector>

namespace nrtrack::cli {

struct ComputeEntry {
  // Which runs it covers; empty matches any. The first matching entry of the file wins.
  std::string controller, vehicle, trajectory;
  sim::Latency latency;          // mode, times and architecture (prediction_model set per run)
  std::optional<double> power_w; // CPU power while the step runs, for the energy estimate
  std::string where;             // file:line, for messages
};

struct Platform {
  std::string name;
  std::string description;
  std::string path;
  std::vector<ComputeEntry> entries;

  // The entry for a run: the first that matches it. For a trajectory the platform does not list
  // (a file, a shipped one), the controller's entries on that vehicle pooled into one: the
  // mixture's mean and std as a lognormal (or their one fixed time), when they agree on model,
  // architecture and power. Nothing when the platform says nothing about the run; throws
  // Failure when its entries for the controller cannot be pooled.
  std::optional<ComputeEntry> find(const std::string& controller, const std::string& vehicle,
                                   const std::string& trajectory) const;
};

// `spec` is an installed platform name (configs/platforms/NAME.yaml) or a YAML file. Throws
// Failure naming the file, line and key.
Platform load_platform(const std::string& spec);

// One line describing an entry's compute model, e.g. "lognormal 0.84 +- 0.046 ms, blocking".
std::string describe(const sim::Latency& latency);

}  // namespace nrtrack::cli
