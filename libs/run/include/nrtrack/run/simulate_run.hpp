// SPDX-License-Identifier: BSD-3-Clause
// simulate_run.hpp — one `nrtrack simulate` run from its options: the piece that the single
// command, the suites (suite.hpp) and `tune` share, so a suite's run is exactly the single run.
#pragma once

#include "json_writer.hpp"
#include "pil_controller.hpp"
#include "platform.hpp"
#include "failure.hpp"
#include "resolve.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <nrtrack/metrics/metrics.hpp>
#include <nrtrack/plugin_loader/registry.hpp>
#include <nrtrack/runlog/run_log.hpp>
#include <nrtrack/sim/simulator.hpp>
#include <nrtrack/trajectory/trajectory.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace YAML {
class Node;
}

namespace nrtrack::cli {

// Everything that shapes one run. The spellings are the command line's (without "--"): a suite
// file's keys are the same (simulate_option_keys()).
struct SimulateOptions {
  std::string vehicle = "blimp";
  std::string plant;  // empty: the controller's vehicle
  std::string controller = "nr";
  std::string config;
  std::vector<std::string> sets, vehicle_sets, plant_sets;
  std::string trajectory = "circle_horz";
  double speed = 1.0;
  std::optional<double> cushion;   // unset: the trajectory set's
  std::optional<double> duration;  // unset: the trajectory's length
  double plant_step_ms = 1.0;
  uint64_t seed = 1;
  std::string noise, wind, x0, u0;
  std::string start;  // "x,y,z,yaw": the pose a built-in blimp trajectory starts from
  double gust = 0.0, gust_tau = 2.0;
  double input_delay_ms = 0.0;
  std::string latency;
  double cpu_scale = 1.0;
  // A processor in the loop (pil_controller.hpp): the command whose process is the controller,
  // the clock its counts are cycles of (then they are the compute time), s per protocol line.
  std::string pil;
  std::optional<double> mcu_hz;
  std::optional<double> pil_timeout;  // unset: kDefaultPilTimeoutS
};
constexpr double kDefaultPilTimeoutS = 10.0;

// The option keys a suite file may set, in the order --help lists them.
const std::vector<std::string>& simulate_option_keys();
// Sets option `key` from a YAML scalar or list (lists of numbers join with commas); `where`
// ("file:line") prefixes errors. Throws Failure for an unknown key or a bad value.
void set_simulate_option(SimulateOptions& o, const std::string& key, const YAML::Node& value,
                         const std::string& where);
// Declares every run option (--<key> of simulate_option_keys(), with units and defaults in the
// help) on `cmd`, bound to `o`; returns them by key, so a caller can tell which were given.
// Keys in `skip` are not declared (a command that spells one differently, e.g. tune's list of
// trajectories).
std::map<std::string, CLI::Option*> add_run_options(CLI::App* cmd, SimulateOptions& o,
                                                    const std::vector<std::string>& skip = {});
// The value(s) of option `key` as the command line would spell them; empty when unset.
std::vector<std::string> simulate_option_values(const SimulateOptions& o, const std::string& key);
// Copies option `key` from `from` into `to`.
void copy_simulate_option(SimulateOptions& to, const SimulateOptions& from, const std::string& key);

// What a run gives, typed: the log with its metadata, the statistics and what the JSON summary
// reports (run_json()). Suites, tune and the Python module read these fields, not the JSON.
// The instruction-set level each plugin of a run was loaded at, by role (vehicle, plant,
// controller; none for a PIL process), and as the log's `isa` metadata spells them.
using IsaLevels = std::vector<std::pair<std::string, std::optional<std::string>>>;
std::string isa_text(const IsaLevels& levels);

struct RunOutput {
  runlog::RunLog log;      // with the run's metadata
  metrics::Tracking tracking;
  metrics::Compute compute;
  double period_s = 0;
  double track_begin_s = 0, track_end_s = 0;
  double duration_s = 0;   // simulated time (up to the stop of a diverged run)
  bool diverged = false;
  std::string message;     // why the run stopped early
  std::vector<std::pair<std::string, double>> events;  // the controller's counters at the end
  std::string vehicle, plant, controller, trajectory;  // the plugins' and the trajectory's names
  double speed = 1;
  uint64_t seed = 1;
  // The configs that flew, by file ("defaults" for a plugin's own; the PIL command for a process).
  std::string vehicle_config, plant_config, controller_config;
  bool compute_emulated = false;  // a compute model set the times, not this machine's clock
  std::string compute_model;      // its one-line description
  std::string platform, platform_entry;  // the --platform's name and the entry used (file:line)
  IsaLevels isa;                          // the level each plugin was loaded at
  struct Pil {
    std::string command, unit;
    PilCounts counts;
    std::optional<double> mcu_hz;
  };
  std::optional<Pil> pil;
  // The energy estimate: the platform's CPU power for as long as each step computes.
  struct Energy {
    std::optional<double> per_step_uj_mean, per_step_uj_std, power_w;
    std::string reason;  // why there is no figure
  } energy;
};

// What a rerun checks before it flies: the fingerprint a log recorded for each file the run read
// (metadata key -> "fnv1a64:..."), so an edited trajectory or config is never rerun silently.
struct RerunCheck {
  std::string log;  // the log's path, for messages
  std::map<std::string, std::string> fingerprints;
  bool force = false;  // --force: fly with the files as they are now
  std::string isa;     // the instruction-set levels the run was flown at (metadata "isa"), or empty
};
// The metadata keys of those fingerprints, in the order runs record them.
const std::vector<std::string>& file_fingerprint_keys();

// What a caller hands a run as data rather than by name: a flight twin's reference (the log's
// own samples, in place of --trajectory) and compute times (the log's own timing column, drawn
// per step with the run's seed, in place of --latency/--platform).
struct GivenInputs {
  std::shared_ptr<const trajectory::Trajectory> reference;  // null: the option's trajectory
  std::vector<double> compute_samples_s;                     // empty: the options' compute model
  sim::Latency::Architecture architecture = sim::Latency::Architecture::kBlocking;
  std::string compute_description;                           // e.g. "the log's solve_time, 1884 steps"
};

// One run resolved and checked, before it flies: the plugins instantiated, the trajectory built,
// every option converted to its typed value (noise, wind, gusts, delays, x0, u0 and the compute
// model in `sim`), the files it reads fingerprinted. Built in place (the compute model points into
// it), so neither copied nor moved.
struct RunSpec {
  // `platform` (may be null) sets the compute model unless --latency is given; `rerun` (may be
  // null) refuses, before the work, a file that changed since the log recorded it; `given` (may be
  // null, else it outlives the spec) replaces the trajectory and compute model by data. Throws
  // Failure.
  RunSpec(const SimulateOptions& options, const plugins::Registry& registry, const Platform* platform,
          const RerunCheck* rerun = nullptr, const GivenInputs* given = nullptr);
  RunSpec(const RunSpec&) = delete;
  RunSpec& operator=(const RunSpec&) = delete;
  ~RunSpec();

  SimulateOptions options;
  VehicleSetup model;                        // the controller's model of the vehicle
  std::optional<VehicleSetup> plant_setup;   // --plant / --plant-set: the simulated vehicle
  std::optional<ControllerSetup> controller_setup;
  std::unique_ptr<PilController> pil;        // --pil: the process is the controller
  std::shared_ptr<const trajectory::Trajectory> trajectory;
  sim::Options sim;
  std::optional<ComputeEntry> platform_entry;
  std::string platform_name, platform_option;  // the --platform's name and as the option spells it
  std::string compute_model;
  std::map<std::string, std::string> fingerprints;  // file_fingerprint_keys() of the files read
  IsaLevels isa;

  const plugins::Vehicle& plant() const { return plant_setup ? plant_setup->vehicle : model.vehicle; }
  plugins::Controller& controller();
  std::string controller_config() const;  // the config path, "pil: COMMAND", or "" (defaults)
};

// Flies a spec; `progress` (may be empty) is called with the simulated and final time and may
// throw to stop the run. A spec flies once (its controller keeps its state).
RunOutput fly(RunSpec& spec, const std::function<void(double, double)>& progress = {});

// Flies one run: RunSpec then fly(). Throws Failure.
RunOutput simulate_run(const SimulateOptions& options, const plugins::Registry& registry,
                       const Platform* platform,
                       const std::function<void(double, double)>& progress = {},
                       const RerunCheck* rerun = nullptr, const GivenInputs* given = nullptr);

// The `simulate --json` object of a run (docs/simulate.md): into `j`'s open object, or whole.
void write_run_fields(JsonWriter& j, const RunOutput& run);
std::string run_json(const RunOutput& run);
// The same object as JSON values (numbers as the text prints them), for suites.
nlohmann::ordered_json run_json_tree(const RunOutput& run);

// The pieces of a run that `plant --dds` and `fly` share with it: the simulator's options (noise,
// wind, gusts, delays, x0, u0 checked and converted), the trajectory's options (--speed, --cushion,
// --start checked) and the start at rest on --start's pose unless --x0 is given.
sim::Options sim_options(const SimulateOptions& o, int nx, int nu);
trajectory::Options trajectory_options(const SimulateOptions& o, const VehicleSetup& model);
void start_at(const std::optional<trajectory::Vec4>& start, const plugins::Vehicle& plant, sim::Options& sopt);

// The table `simulate` prints for one run.
void print_run_table(const RunOutput& run);

}  // namespace nrtrack::cli
