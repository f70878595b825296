// SPDX-License-Identifier: BSD-3-Clause
// parallel_runs.hpp — many independent runs on a pool of threads (suites, tune sweeps), and the
// shards that spread them over machines. Results come back in task order whatever the thread
// count, so a result never depends on --jobs.
#pragma once

#include "failure.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace nrtrack::cli {

using Json = nlohmann::ordered_json;

constexpr int kMaxJobs = 1024;  // the --jobs range: 0 (all cores) to this

// Calls task(i) for i in [0, count) on `jobs` threads (0: all cores). The first exception (by
// task index) is rethrown after every thread stopped; after a failure no new task starts.
// `progress(done, count)` (may be empty) is called under a lock after each task.
void run_parallel(size_t count, int jobs, const std::function<void(size_t)>& task,
                  const std::function<void(size_t, size_t)>& progress = {});

// --shard I/N: entries I-1, I-1+N, ... of a list (I from 1 to N).
// Bounded work: the most runs one command (a suite, a sweep, an optimisation) flies on one machine,
// counted before any is built; beyond it the work is hours long and is spread with --shard.
constexpr size_t kMaxRunsPerJob = 100000;

struct Shard {
  size_t index = 1, count = 1;
  bool covers(size_t entry) const { return entry % count == index - 1; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};
// "" is the whole list; throws Failure for anything but I/N with 1 <= I <= N.
Shard parse_shard(const std::string& text);

// Checks a command's outputs (option, path; an empty path is not given) before any work: each
// one's folder writable (else exit 3), none of them one of `inputs` (exit 2: nrtrack never
// overwrites an input), no two the same file (one would overwrite the other). Files are compared
// by identity, not spelling: "x.csv", "./x.csv", its absolute path, a symlink or a hard link.
void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs,
                   const std::vector<std::string>& inputs);

}  // namespace nrtrack::cli
