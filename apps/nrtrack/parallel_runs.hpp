// parallel_runs.hpp — many independent runs on a pool of threads (suites, tune sweeps), and the
// shards that spread them over machines. Results come back in task order whatever the thread
// count, so a result never depends on --jobs.
#pragma once

#include "subcommand.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace nrtrack::cli {

using Json = nlohmann::ordered_json;

constexpr int kMaxJobs = 1024;  // the --jobs range: 0 (all cores) to this

// Calls task(i) for i in [0, count) on `jobs` threads (0: all cores). The first Failure (by
// task index) is rethrown after every thread stopped; after a failure no new task starts.
// `progress(done, count)` (may be empty) is called under a lock after each task.
void run_parallel(size_t count, int jobs, const std::function<void(size_t)>& task,
                  const std::function<void(size_t, size_t)>& progress = {});

// --shard I/N: entries I-1, I-1+N, ... of a list (I from 1 to N).
struct Shard {
  size_t index = 1, count = 1;
  bool covers(size_t entry) const { return entry % count == index - 1; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};
// "" is the whole list; throws Failure for anything but I/N with 1 <= I <= N.
Shard parse_shard(const std::string& text);

// Checks an output path before any work: its folder must be writable (else exit 3) and it must
// not be one of `inputs` (exit 2: nrtrack never overwrites an input).
void check_output_path(const std::string& path, const std::string& option,
                       const std::vector<std::string>& inputs);
// Refuses two outputs (option, path) that name the same file (one would overwrite the other).
void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

}  // namespace nrtrack::cli
