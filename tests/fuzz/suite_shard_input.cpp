// SPDX-License-Identifier: BSD-3-Clause
// suite_shard_input.cpp — `nrtrack simulate --merge A.json B.json`: suite part files through the
// shard reader, then what the merge prints (the result and its tables) from whatever it accepted.
#include "shard_inputs.hpp"

#include <suite_output.hpp>

namespace nrtrack::fuzz {

void suite_shard_input(Bytes input) {
  const auto merged = merged_parts(input, cli::ShardKind::kSuite);
  if (!merged) return;
  const cli::Json result = cli::suite_result(merged->header, merged->results);
  (void)result.dump();  // --json
  // Accepted parts print: the tables read every field they need without a type error.
  for (const auto& table : cli::suite_tables(result))
    for (const auto& row : table.cells)
      if (row.size() != table.columns.size()) throw InvariantBroken("a table row of another width");
}

}  // namespace nrtrack::fuzz
