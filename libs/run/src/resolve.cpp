// SPDX-License-Identifier: BSD-3-Clause
// resolve.cpp — names and files to instances (see resolve.hpp).
#include "resolve.hpp"
#include "terminal_text.hpp"

#include <nrtrack/runlog/atomic_file.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace nrtrack::cli {

namespace fs = std::filesystem;

std::unique_ptr<plugins::Registry> open_registry(const std::vector<std::string>& plugin_dirs) {
  for (const auto& d : plugin_dirs) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) throw Failure("--plugin-dir " + d + ": not a folder");
  }
  std::vector<std::string> isa_preference;
  try {
    isa_preference = plugins::isa::preference_from_environment();
  } catch (const plugins::isa::IsaError& e) {
    throw Failure("NRTRACK_ISA=" + terminal_safe(e.value) + ": " + e.what());
  }
  auto registry = std::make_unique<plugins::Registry>(std::move(isa_preference));
  registry->load(plugins::Registry::search_path(plugin_dirs));
  return registry;
}

namespace {

bool looks_like_file(const std::string& spec) {
  return spec.find('/') != std::string::npos || spec.ends_with(".yaml") || spec.ends_with(".yml");
}

// A plugin's refusal, blamed on what the user wrote: "file:line: key 'k': message" when the
// key's value is at fault; the overrides (--set ...) when the config without them is accepted,
// since one override can make another key's value invalid (input_lower above a file's
// input_upper). `accepted_without_sets` re-creates the plugin from the config alone; `path` is
// the config's (or empty).
[[noreturn]] void rethrow_with_origin(const plugins::PluginError& e, const config::ParamSet& p,
                                      const std::string& path,
                                      const std::vector<std::string>& sets, const std::string& sets_option,
                                      const std::function<bool()>& accepted_without_sets) {
  const std::string origin = e.key.empty() ? "" : p.origin(e.key);
  if (!sets.empty() && origin != sets_option && accepted_without_sets()) {
    std::string given;
    for (const auto& s : sets) given += (given.empty() ? "" : " ") + sets_option + " " + s;
    throw Failure(given + ": " + e.what() +
                  (origin.empty() ? "" : " (with key '" + e.key + "' from " + origin + ")"));
  }
  if (origin == "default")
    throw Failure((path.empty() ? "" : path + ": ") + "key '" + e.key + "' is not set (the plugin's "
                  "default applies): " + e.what(), kBadInput, e.key);
  if (!origin.empty()) throw Failure(origin + ": key '" + e.key + "': " + e.what(), kBadInput, e.key);
  throw Failure(e.what(), kBadInput, e.key);  // refused parameters are the user's input
}

config::ParamSet configured(const nrtrack_plugin& plugin, const std::optional<config::ConfigFile>& file,
                            const std::vector<std::string>& sets, const std::string& sets_option) {
  config::ParamSet params(plugin);
  if (file) params.apply(*file);
  for (const auto& s : sets) params.set(s, sets_option);
  return params;
}

// A config file the user named: a folder or a file without a single key is said so, about that
// file (an empty --config would otherwise run on the plugin's defaults as if it were one).
std::optional<config::ConfigFile> load_config(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Failure(path + ": is a folder, not a config file");
  auto file = config::ConfigFile::load(path);
  if (file.entries().empty())
    throw Failure(path + ": has no keys (an empty config file; give 'plugin: <name>' and its parameters)");
  return file;
}

}  // namespace

VehicleSetup make_vehicle(const plugins::Registry& registry, const std::string& spec,
                          const std::vector<std::string>& sets, const std::string& sets_option) {
  std::string path, plugin_name = spec;
  if (looks_like_file(spec)) {
    path = spec;
  } else if (auto found = config::find_config(NRTRACK_KIND_VEHICLE, spec)) {
    path = *found;
  } else if (std::error_code ec; fs::exists(spec, ec)) {
    // Not an installed name: a file or folder of that name in this folder, unless a plugin is.
    const auto plugins = registry.names(NRTRACK_KIND_VEHICLE);
    if (std::find(plugins.begin(), plugins.end(), spec) == plugins.end()) path = spec;
  }
  std::optional<config::ConfigFile> file;
  if (!path.empty()) {
    file = load_config(path);
    plugin_name = file->plugin();
    if (plugin_name.empty()) {
      if (looks_like_file(spec))
        throw Failure(path + ": missing 'plugin: <vehicle>' line naming the vehicle plugin");
      plugin_name = spec;
    }
  }
  const plugins::LoadedPlugin* plugin = nullptr;
  try {
    plugin = &registry.find(NRTRACK_KIND_VEHICLE, plugin_name);
  } catch (const plugins::PluginError& e) {
    throw Failure(file ? file->where("plugin") + ": " + e.what() : std::string(e.what()));
  }
  auto params = configured(*plugin->desc, file, sets, sets_option);
  try {
    plugins::Vehicle v(*plugin, params.values());
    spdlog::debug("vehicle '{}' from {}", plugin_name, path.empty() ? "plugin defaults" : path);
    return VehicleSetup{spec, path, std::move(params), std::move(v), plugin};
  } catch (const plugins::PluginError& e) {
    rethrow_with_origin(e, params, path, sets, sets_option, [&] {
      try {
        plugins::Vehicle alone(*plugin, configured(*plugin->desc, file, {}, sets_option).values());
        return true;
      } catch (const plugins::PluginError&) {
        return false;
      }
    });
  }
}

ControllerSetup make_controller(const plugins::Registry& registry, const std::string& name,
                                const std::string& config_path,
                                const std::vector<std::string>& sets, const VehicleSetup& model) {
  std::string path = config_path;
  if (!path.empty() && !looks_like_file(path)) {
    // A bare name is an installed config (--config nr-blimp-hardware); else a file or folder of
    // that name is meant.
    const auto found = config::find_config(NRTRACK_KIND_CONTROLLER, path, "");
    std::error_code ec;
    if (!found && !fs::exists(path, ec))
      throw Failure("--config '" + path + "': no installed controller config of that name "
                    "(configs/controllers/) and not a YAML file");
    if (found) path = *found;
  }
  std::optional<config::ConfigFile> file;
  std::string plugin_name = name;
  if (!path.empty()) {
    file = load_config(path);
    if (!file->plugin().empty()) {
      if (!name.empty() && file->plugin() != name)
        throw Failure(file->where("plugin") + ": config is for controller '" + file->plugin() +
                      "', not '" + name + "'");
      plugin_name = file->plugin();
    }
  }
  const plugins::LoadedPlugin* plugin = nullptr;
  try {
    plugin = &registry.find(NRTRACK_KIND_CONTROLLER, plugin_name);
  } catch (const plugins::PluginError& e) {
    throw Failure(e.what(), kBadInput);  // a name the user gave; a plugin call failing is a failed run
  }
  if (!plugin->supports(model.vehicle.name()))
    throw Failure("controller '" + plugin_name + "' does not support vehicle '" +
                  model.vehicle.name() + "' (it supports: " + plugin->desc->supported_vehicles +
                  ")");
  const std::string shipped_path = "controllers/" + plugin_name + ".yaml";
  const plugins::ShippedFile* shipped = model.plugin ? model.plugin->shipped(shipped_path) : nullptr;
  if (path.empty()) {
    if (auto found = config::find_config(NRTRACK_KIND_CONTROLLER, plugin_name, model.vehicle.name())) {
      path = *found;
      file = load_config(path);
    } else if (shipped) {
      // The vehicle's own defaults for this controller, named as the file in its plugin folder.
      path = "<" + model.vehicle.name() + " plugin>/" + shipped_path;
      file = config::ConfigFile::parse(shipped->text, path);
      if (!file->plugin().empty() && file->plugin() != plugin_name)
        throw Failure(file->where("plugin") + ": config is for controller '" + file->plugin() +
                      "', not '" + plugin_name + "'");
    } else {
      spdlog::warn("no config for controller '{}' on '{}' found; using the plugin's defaults",
                   plugin_name, model.vehicle.name());
    }
  }
  auto params = configured(*plugin->desc, file, sets, "--set");
  try {
    plugins::Controller c(*plugin, params.values(), model.vehicle);
    spdlog::debug("controller '{}' from {}", plugin_name, path.empty() ? "plugin defaults" : path);
    return ControllerSetup{path, std::move(params), std::move(c), plugin};
  } catch (const plugins::PluginError& e) {
    rethrow_with_origin(e, params, path, sets, "--set", [&] {
      try {
        plugins::Controller alone(*plugin, configured(*plugin->desc, file, {}, "--set").values(), model.vehicle);
        return true;
      } catch (const plugins::PluginError&) {
        return false;
      }
    });
  }
}

std::vector<std::string> shipped_trajectories(const plugins::LoadedPlugin& vehicle) {
  std::vector<std::string> names;
  for (const auto& f : vehicle.files) {
    const std::string_view p = f.path;
    if (!p.starts_with("trajectories/")) continue;
    const std::string_view file = p.substr(13);
    const auto dot = file.rfind('.');
    if (dot == std::string_view::npos || file.find('/') != std::string_view::npos) continue;
    const std::string_view ext = file.substr(dot);
    if (ext == ".yaml" || ext == ".yml" || ext == ".csv") names.emplace_back(file.substr(0, dot));
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::unique_ptr<trajectory::Trajectory> make_trajectory(const std::string& spec,
                                                        const VehicleSetup& vehicle,
                                                        const trajectory::Options& options) {
  const std::string vehicle_set = vehicle.vehicle.info().trajectory_set
                                      ? vehicle.vehicle.info().trajectory_set
                                      : "";
  // A file or a shipped trajectory is flown as written: what reshapes a built-in one cannot act.
  auto as_written = [&](const std::string& what) {
    if (options.speed != 1.0) throw Failure("--speed does not apply to " + what + " (flown as written)");
    if (options.cushion_s)
      throw Failure("--cushion does not apply to " + what + " (flown as written)");
    if (options.start) throw Failure("--start does not apply to " + what + " (flown as written)");
  };
  try {
    if (vehicle.plugin && spec.find_first_of("./") == std::string::npos) {
      for (const char* ext : {".yaml", ".yml", ".csv"}) {
        const std::string relative = "trajectories/" + spec + ext;
        if (const auto* f = vehicle.plugin->shipped(relative)) {
          const std::string name = "<" + vehicle.vehicle.name() + " plugin>/" + relative;
          as_written("a trajectory the vehicle ships (" + name + ")");
          return trajectory::parse_file(name, f->text);
        }
      }
      if (vehicle_set.empty()) {
        std::string known;
        for (const auto& n : shipped_trajectories(*vehicle.plugin)) known += (known.empty() ? "" : ", ") + n;
        throw Failure("unknown trajectory '" + spec + "' for vehicle '" + vehicle.vehicle.name() +
                      "'; it ships: " + (known.empty() ? "none (give a file)" : known));
      }
    }
    std::error_code ec;
    const bool is_file = std::filesystem::is_regular_file(spec, ec);
    if (is_file || spec.ends_with(".yaml") || spec.ends_with(".yml") || spec.ends_with(".csv")) {
      as_written("a trajectory file (" + spec + ")");
      return trajectory::load_file(spec);
    }
    const auto slash = spec.find('/');
    if (slash != std::string::npos)
      return trajectory::make(spec.substr(0, slash), spec.substr(slash + 1), options);
    return trajectory::make(vehicle_set, spec, options);
  } catch (const trajectory::TrajectoryError& e) {
    // No trajectory of that name; a folder of that name is the likelier slip, and said so.
    if (std::error_code ec; fs::is_directory(spec, ec)) throw Failure(spec + ": is a folder, not a trajectory file");
    std::string also;
    if (vehicle.plugin)
      for (const auto& n : shipped_trajectories(*vehicle.plugin)) also += (also.empty() ? "" : ", ") + n;
    if (also.empty() || spec.find_first_of("./") != std::string::npos) throw;
    throw Failure(std::string(e.what()) + "; vehicle '" + vehicle.vehicle.name() + "' ships: " + also);
  }
}

std::vector<double> parse_numbers(const std::string& text, size_t n, const std::string& what) {
  std::vector<double> out;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b == std::string::npos) throw Failure(what + ": empty element in '" + text + "'");
    item = item.substr(b, e - b + 1);
    double v = 0;
    auto [p, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (ec != std::errc() || p != item.data() + item.size() || !std::isfinite(v))
      throw Failure(what + ": '" + item + "' is not a number");
    out.push_back(v);
  }
  if (n && out.size() != n)
    throw Failure(what + ": expected " + std::to_string(n) + " comma-separated values, got " +
                  std::to_string(out.size()));
  return out;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  runlog::AtomicFile file(path, "file");
  file.write(text);
  file.commit();
}

}  // namespace nrtrack::cli
