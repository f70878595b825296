// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/config/param_set.hpp — YAML configuration checked against a plugin's schema.
//
// Config files are flat YAML maps: `plugin: <name>` plus the plugin's parameters. Every error
// names the file, the line and the key, e.g.
//   plugins/blimp/controllers/nr.yaml:7: key 'alpha': expected 4 values, got 3
#pragma once

#include <nrtrack/abi.h>
#include <nrtrack/error.hpp>

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace nrtrack::config {

struct ConfigError : Error {
  using Error::Error;
};

// One value as written in a file, with where it was written.
struct Entry {
  std::vector<std::string> items;  // scalar: one item; sequence: one per element
  bool sequence = false;
  int line = 0;                    // 1-based
};

// A parsed config file: top-level keys and their values.
class ConfigFile {
 public:
  // Throws ConfigError "file:line:col: <yaml message>" for syntax errors, and for anything that
  // is not a flat map of scalars and sequences of scalars.
  static ConfigFile load(const std::string& path);
  static ConfigFile parse(const std::string& text, const std::string& name);

  const std::string& path() const { return path_; }
  const std::map<std::string, Entry>& entries() const { return entries_; }
  // The `plugin:` value, or empty.
  std::string plugin() const;
  // "file:line" of a key, or the file alone.
  std::string where(const std::string& key) const;

 private:
  std::string path_;
  std::map<std::string, Entry> entries_;
};

// The parameter values handed to a plugin's create(), starting from the schema defaults.
class ParamSet {
 public:
  explicit ParamSet(const nrtrack_plugin& plugin);

  // Overlays the file's keys (all but `plugin` and `description`); unknown keys, wrong types,
  // counts, ranges or choices throw ConfigError with file, line and key.
  void apply(const ConfigFile& file);
  // One override "key=v1,v2,..." (e.g. from --set); `origin` names where it came from.
  void set(const std::string& assignment, const std::string& origin = "--set");

  const nrtrack_param_value* values() const { return values_.data(); }
  const nrtrack_plugin& plugin() const { return *plugin_; }
  // Where the key's current value came from: "file:line", "--set" or "default".
  std::string origin(const std::string& key) const;
  // Current values of a key (empty if unknown).
  std::vector<double> get(const std::string& key) const;
  // The whole set as a flat YAML map (what a run used), choices by name.
  std::string to_yaml() const;

 private:
  void assign(int index, const Entry& entry, const std::string& where);
  void rebuild_views();

  const nrtrack_plugin* plugin_;
  std::vector<std::vector<double>> storage_;
  std::vector<nrtrack_param_value> values_;
  std::vector<std::string> origins_;
};

// The config installed for a plugin: configs/controllers/<name>-<vehicle>.yaml or
// configs/controllers/<name>.yaml for controllers, configs/vehicles/<name>.yaml for vehicles.
// Searched in $NRTRACK_CONFIG_PATH (':'-separated), then <exe>/../share/nrtrack/configs, then
// the install prefix.
std::optional<std::string> find_config(nrtrack_kind kind, const std::string& name,
                                       const std::string& vehicle = "");
std::vector<std::string> config_search_path();

}  // namespace nrtrack::config
