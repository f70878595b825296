// SPDX-License-Identifier: BSD-3-Clause
// config_input.cpp — a config file and --set overrides checked against real plugin schemas
// (schemas.hpp). The input is the YAML file, kSeparator, then one "key=v1,v2" assignment a line,
// as `--set` passes them.
//
// Whatever was accepted must survive ParamSet::to_yaml: the written file is what a run records
// and what `tune --write` hands back to nrtrack, so it has to parse to the very same values.
#include "inputs.hpp"
#include "schemas.hpp"

#include <nrtrack/config/param_set.hpp>

#include <optional>
#include <sstream>

namespace nrtrack::fuzz {

namespace {

void check_round_trip(const config::ParamSet& params) {
  const std::string text = params.to_yaml();
  config::ParamSet again(params.plugin());
  try {
    again.apply(config::ConfigFile::parse(text, "written.yaml"));
  } catch (const config::ConfigError& e) {
    throw InvariantBroken("to_yaml wrote a config that does not read back: " + std::string(e.what()) +
                          "\n" + text);
  }
  const nrtrack_plugin& plugin = params.plugin();
  for (int i = 0; i < plugin.param_count; ++i) {
    const char* key = plugin.params[i].key;
    if (again.get(key) != params.get(key))
      throw InvariantBroken(std::string("key '") + key + "' reads back differently from\n" + text);
  }
}

}  // namespace

void config_input(Bytes input) {
  const auto [yaml, assignments] = split_input(input);
  std::optional<config::ConfigFile> file;
  try {
    file = config::ConfigFile::parse(yaml, "fuzz.yaml");
  } catch (const config::ConfigError&) {
  }
  for (const nrtrack_plugin* plugin : config_schemas()) {
    config::ParamSet params(*plugin);
    if (file) {
      try {
        params.apply(*file);
      } catch (const config::ConfigError&) {
      }
    }
    std::istringstream lines(assignments);
    for (std::string line; std::getline(lines, line);) {
      try {
        params.set(line);
      } catch (const config::ConfigError&) {
      }
    }
    check_round_trip(params);
  }
}

}  // namespace nrtrack::fuzz
