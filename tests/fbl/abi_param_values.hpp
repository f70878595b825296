// SPDX-License-Identifier: BSD-3-Clause
// abi_param_values.hpp — nrtrack_param_value arrays for a plugin's schema from a YAML config,
// as the host would hand them to create(): the file's value where it sets a key, else the
// schema default. Only what the fbl tests and benchmark need (no validation: the host does it).
#pragma once

#include <nrtrack/abi.h>

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace nrtrack::fbl::testing {

// Index of `name` in a '|'-separated choice list, -1 if absent.
inline double choice_index(const char* choices, const std::string& name) {
  std::string all = choices ? choices : "";
  int index = 0;
  for (size_t start = 0;; ++index) {
    const size_t bar = all.find('|', start);
    if (all.substr(start, bar - start) == name) return index;
    if (bar == std::string::npos) return -1;
    start = bar + 1;
  }
}

inline std::vector<double> yaml_param(const YAML::Node& node, const nrtrack_param_spec& spec) {
  std::vector<double> out;
  auto one = [&](const YAML::Node& n) {
    if (spec.type == NRTRACK_PARAM_BOOL)
      out.push_back(n.as<bool>() ? 1.0 : 0.0);
    else if (spec.type == NRTRACK_PARAM_CHOICE)
      out.push_back(choice_index(spec.choices, n.as<std::string>()));
    else
      out.push_back(n.as<double>());
  };
  if (node.IsSequence())
    for (const auto& n : node) one(n);
  else
    one(node);
  return out;
}

struct AbiParamValues {
  std::vector<std::vector<double>> storage;
  std::vector<nrtrack_param_value> values;

  AbiParamValues(const nrtrack_plugin& p, const YAML::Node& file) {
    for (int i = 0; i < p.param_count; ++i) {
      const auto& s = p.params[i];
      storage.push_back(file && file[s.key]
                            ? yaml_param(file[s.key], s)
                            : std::vector<double>(s.defaults, s.defaults + s.default_count));
    }
    for (const auto& v : storage) values.push_back({v.data(), static_cast<int>(v.size())});
  }
};

}  // namespace nrtrack::fbl::testing
