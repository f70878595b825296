// SPDX-License-Identifier: BSD-3-Clause
// suite.hpp — `simulate --suite NAME|FILE.yaml`: every (vehicle, controller, trajectory, speed)
// of a suite file flown in parallel, the named flight logs replayed beside them, the paper's
// tables printed and an HTML report (docs/suites.md). `--shard I/N --out FILE` runs a slice and
// `--merge A.json B.json ...` puts the slices back together, byte for byte as one run would.
#pragma once

#include <nrtrack/run/platform.hpp>
#include <nrtrack/run/simulate_run.hpp>

#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace nrtrack::cli {

using Json = nlohmann::ordered_json;

// A column group of the tables: a key of a run's "metrics" and the flight figure that matches it.
struct SuiteFigure {
  std::string label;   // "combined RMSE"
  std::string run;     // key in a run's "metrics", e.g. "rmse_combined"
  std::string flight;  // key in a replayed flight's "paper" block, e.g. "rmse_blimp"; "" none
};

struct SuiteEntry {
  enum class Kind { kRun, kFlight } kind = Kind::kRun;
  SimulateOptions options;  // kRun: the whole run; kFlight: controller, trajectory, speed only
  std::string log_path;     // kFlight
  bool twins = false;       // kFlight: fly its twin and every suite controller's counterfactual twin
};

struct Suite {
  std::string name, description, path;
  std::string platform;                // default --platform, "" none
  std::vector<std::string> notes;      // printed under the tables and in the report
  std::vector<SuiteFigure> figures;
  std::vector<std::string> controllers;  // column order of the tables
  std::vector<SuiteEntry> entries;     // runs first, then flights, in file order
};

struct SuiteCommand {
  std::string suite;                   // NAME or FILE.yaml
  std::vector<std::string> merge;      // --merge parts
  std::string platform;                // --platform, overrides the suite's
  int jobs = 0;                        // 0: all cores
  std::string shard;                   // "I/N"
  std::string out;                     // --out FILE.json (shard results)
  std::string report;                  // --report FILE.html
  bool json = false;
  bool progress = false;
  // Options given on the command line, applied to every run over the file's values.
  SimulateOptions cli;
  std::vector<std::string> cli_keys;
};

// `spec` is an installed suite name (configs/suites/NAME.yaml) or a YAML file; `cli` options
// named in `cli_keys` override every run's. Throws Failure naming the file, line and key.
Suite load_suite(const std::string& spec, const SimulateOptions& cli,
                 const std::vector<std::string>& cli_keys);

// Runs (or merges) and prints; throws Failure with the exit code.
void run_suite_command(const SuiteCommand& command, const plugins::Registry* registry);

}  // namespace nrtrack::cli
