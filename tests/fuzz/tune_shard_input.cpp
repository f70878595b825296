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
  // A summary's best point is a stable point of the grid.
  const cli::Json& best = summary[kind == "map"     ? "best"
                                  : kind == "alpha" ? "best_scale"
                                                    : "best_lookahead_s"];
  if (!best.is_null() && !best.is_object() && !best.is_number())
    throw InvariantBroken("the best point is neither null nor a point: " + best.dump());
}

}  // namespace nrtrack::fuzz
