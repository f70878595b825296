// SPDX-License-Identifier: BSD-3-Clause
// shard_inputs.hpp — the shard-file targets' common part: an input is one part file, or two split
// at kSeparator, merged the way the merge commands merge them.
#pragma once

#include "inputs.hpp"

#include <shard_file.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace nrtrack::fuzz {

// The input's parts by name: part1.json, and part2.json when there is a separator.
inline std::vector<std::pair<std::string, std::string>> shard_parts(Bytes input) {
  const auto [first, second] = split_input(input);
  std::vector<std::pair<std::string, std::string>> parts{{"part1.json", first}};
  if (!second.empty()) parts.emplace_back("part2.json", second);
  return parts;
}

// The merged job, or nullopt when the reader refused the parts as it should: one Failure with
// exit code 2 and a message naming a part. Anything else breaks an invariant.
inline std::optional<cli::Merged> merged_parts(Bytes input, cli::ShardKind kind) {
  try {
    return cli::merge_shard_texts(shard_parts(input), kind);
  } catch (const cli::Failure& f) {
    const std::string what = f.what();
    if (f.kind != cli::kBadInput) throw InvariantBroken("a refused part is not exit 2: " + what);
    if (!what.starts_with("part1.json: ") && !what.starts_with("part2.json: ") &&
        !what.starts_with("the parts lack entries"))
      throw InvariantBroken("the error names no part: " + what);
    return std::nullopt;
  }
}

}  // namespace nrtrack::fuzz
