// SPDX-License-Identifier: BSD-3-Clause
// shard_file.hpp — the part files that `simulate --suite ... --shard I/N --out FILE.json` and
// `tune ... --shard I/N --out FILE.json` write, and the one reader both merge commands use.
//
// A part file:
//   {"nrtrack_version": "1.2.0",    the writer's version: a part of another version is refused
//    "header": {...},                what the merged output prints besides the results
//    "job": {...},                   what else every part of the job shares (a suite's entries)
//    "shard": "2/3", "entries": N,   the slice and the job's entry count
//    "results": [{"index": i, "result": {...}}, ...]}
// The reader walks every field once against the kind's schema (types, ranges, counts: what the
// tables, JSON, CSV and plots of the merge read), so a damaged or edited part is one error line
// naming the file and the field's JSON path, never a crash or a wrong table.
#pragma once

#include <nrtrack/run/parallel_runs.hpp>

#include <string>
#include <utility>
#include <vector>

namespace nrtrack::cli {

enum class ShardKind { kSuite, kTune };

Json shard_part(const Json& header, const Json& job, const Shard& shard, size_t entries,
                const std::vector<size_t>& indices, const std::vector<Json>& results);

// The merged job: the shared header and every entry's result in index order.
struct Merged {
  Json header;
  std::vector<Json> results;
};

// Part files by (name, text): each checked against the kind's schema, then together: one
// version, header and job; no entry twice; none missing (naming them). Throws Failure (exit 2).
Merged merge_shard_texts(const std::vector<std::pair<std::string, std::string>>& parts, ShardKind kind);
// The same on files (an unreadable one is named).
Merged merge_shard_parts(const std::vector<std::string>& paths, ShardKind kind);

}  // namespace nrtrack::cli
