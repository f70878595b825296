// SPDX-License-Identifier: BSD-3-Clause
// tune_output.hpp — a tune result (the header every shard shares, the points, the optimiser's
// search) as a table, JSON, CSV and a plot; the same for a sweep and for `tune merge`.
#pragma once

#include <nrtrack/run/parallel_runs.hpp>

#include <string>
#include <vector>

namespace nrtrack::cli::tune {

struct Outputs {
  bool json = false;
  std::string csv, plot;
};

// The summary of a 1-D sweep: {"stable_interval", "plateau", "best_scale" (alpha) or
// "best_lookahead_s"}; of a map, per lookahead row. Null fields (with "reason") when no point is
// stable.
Json summarize(const std::vector<Json>& points, const std::string& kind);

// Prints (and writes) the result; throws Failure(kRunFailed) after printing when a sweep found
// no stable point.
void print_outputs(const Json& header, const std::vector<Json>& points, const Json& optimized,
                   const Outputs& outputs);

}  // namespace nrtrack::cli::tune
