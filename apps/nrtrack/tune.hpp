// SPDX-License-Identifier: BSD-3-Clause
// tune.hpp — `nrtrack tune`: NR's speed-up alpha and lookahead T swept (1-D, or the alpha x T map)
// or optimised, every point a set of full closed-loop runs classified stable / saturated /
// unstable / diverged / invalid (docs/tune.md).
#pragma once

#include <nrtrack/run/parallel_runs.hpp>
#include <nrtrack/run/platform.hpp>
#include <nrtrack/run/simulate_run.hpp>

#include <optional>
#include <string>
#include <vector>

namespace nrtrack::cli::tune {

// One grid point (or optimiser evaluation): the gains and lookahead it flies.
struct Point {
  double scale = 1.0;                // alpha = scale x the config's (0 for matrix points)
  std::vector<double> alpha;         // the vector flown (empty with a matrix)
  std::vector<double> alpha_matrix;  // n x n row-major, or empty
  double lookahead_s = 0.0;
};

// What a point's runs share.
struct Job {
  SimulateOptions base;              // the config, vehicle, plant, noise, ... of every run
  std::vector<std::string> trajectories;
  std::vector<uint64_t> seeds;
  const Platform* platform = nullptr;
  std::string objective = "rmse_position_clipped_m";  // a key of a run's "metrics"
};

// Flies every run of each point (trajectories x seeds) on `jobs` threads and returns one JSON
// object per point, in order: {"scale", "alpha", "alpha_matrix"?, "lookahead_s", "status",
// "reason", the four RMSE figures (mean over the runs; null unless stable), "objective",
// "runs": [...]}.
std::vector<Json> evaluate(const Job& job, const std::vector<Point>& points,
                           const plugins::Registry& registry, int jobs, bool progress);

// Classifies one run from its output (exposed for tests): "stable", "saturated", "unstable" or
// "diverged", with the reason.
struct Verdict {
  std::string status, reason;
};
Verdict classify(const RunOutput& run);

}  // namespace nrtrack::cli::tune
