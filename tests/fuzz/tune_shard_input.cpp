// SPDX-License-Identifier: BSD-3-Clause
// tune_shard_input.cpp — `nrtrack tune merge A.json B.json`: tune part files through the shard
// reader, then the sweep's summary from whatever it accepted.
#include "shard_inputs.hpp"

#include <tune_output.hpp>

namespace nrtrack::fuzz {

void tune_shard_input(Bytes input) {
  const auto merged = merged_parts(input, cli::ShardKind::kTune);
  if (!merged) return;
  const std::string kind = merged->header["kind"].get<std::string>();
  const cli::Json summary = cli::tune::summarize(merged->results, kind);
  (void)cli::Json(merged->results).dump();  // --json
  // The best point is a stable point of the grid.
  const bool map = kind == "map";
  const cli::Json& best = summary[map ? "best" : kind == "alpha" ? "best_scale" : "best_lookahead_s"];
  if (best.is_null()) return;
  const cli::Json x = map ? best["scale"] : best;
  const char* x_key = kind == "lookahead" ? "lookahead_s" : "scale";
  for (const auto& p : merged->results)
    if (p[x_key] == x && p["status"] == "stable" && (!map || p["lookahead_s"] == best["lookahead_s"])) return;
  throw InvariantBroken("the best point is no stable point of the grid: " + best.dump());
}

}  // namespace nrtrack::fuzz
