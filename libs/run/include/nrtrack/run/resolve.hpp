// SPDX-License-Identifier: BSD-3-Clause
// resolve.hpp — turn what a user typed (names, files, overrides) into plugin instances and
// trajectories, with errors that say what is available and where a bad value was written.
#pragma once

#include "failure.hpp"

#include <nrtrack/config/param_set.hpp>
#include <nrtrack/plugin_loader/instances.hpp>
#include <nrtrack/plugin_loader/registry.hpp>
#include <nrtrack/trajectory/trajectory.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace nrtrack::cli {

// Opens every plugin on the search path, `plugin_dirs` (--plugin-dir) first, each at the best
// instruction-set level this CPU supports or the one $NRTRACK_ISA names (a bad one is an error).
std::unique_ptr<plugins::Registry> open_registry(const std::vector<std::string>& plugin_dirs);

struct VehicleSetup {
  std::string spec;         // what the user named
  std::string config_path;  // YAML used, or empty
  config::ParamSet params;
  plugins::Vehicle vehicle;
  const plugins::LoadedPlugin* plugin = nullptr;  // its files: controller defaults, trajectories
};

// `spec` is a plugin name ("blimp"), the name of an installed vehicle config
// ("quadrotor_hw" -> configs/vehicles/quadrotor_hw.yaml) or a path to a YAML file with
// `plugin: <name>`. `sets` are key=value overrides, reported as coming from `sets_option`.
VehicleSetup make_vehicle(const plugins::Registry& registry, const std::string& spec,
                          const std::vector<std::string>& sets = {},
                          const std::string& sets_option = "--vehicle-set");

struct ControllerSetup {
  std::string config_path;
  config::ParamSet params;
  plugins::Controller controller;
  const plugins::LoadedPlugin* plugin = nullptr;  // its file and instruction-set level
};

// The controller `name` on `model`, configured from `config_path` if given, else the installed
// configs/controllers/<name>-<vehicle plugin>.yaml, else the vehicle plugin's shipped
// controllers/<name>.yaml, else the controller plugin's defaults.
ControllerSetup make_controller(const plugins::Registry& registry, const std::string& name,
                                const std::string& config_path,
                                const std::vector<std::string>& sets, const VehicleSetup& model);

// A trajectory the vehicle plugin ships (trajectories/<spec>.yaml or .csv), a built-in name of
// the vehicle's trajectory set ("circle_horz"), "set/name", or a file.
std::unique_ptr<trajectory::Trajectory> make_trajectory(const std::string& spec,
                                                        const VehicleSetup& vehicle,
                                                        const trajectory::Options& options);
// The names of the trajectories `vehicle` ships, sorted.
std::vector<std::string> shipped_trajectories(const plugins::LoadedPlugin& vehicle);

// "a,b,c" -> numbers; throws Failure naming `what` if not exactly `n` numbers (n = 0: any).
std::vector<double> parse_numbers(const std::string& text, size_t n, const std::string& what);

// Writes `text` to `path` atomically (temporary file + rename); throws Failure(kOutputFailed).
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace nrtrack::cli
