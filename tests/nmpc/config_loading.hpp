// SPDX-License-Identifier: BSD-3-Clause
// config_loading.hpp — the shipped YAML configs read through the real config parser and the
// plugin's schema, in-process, so unit tests run exactly the formulations users get.
#pragma once

#include <nmpc_config.hpp>
#include <nmpc_schema.hpp>

#include <nrtrack/config/param_set.hpp>

#include <string>
#include <vector>

namespace nrtrack::test {

inline const nrtrack_plugin& nmpc_descriptor() {
  static const nrtrack_plugin p{NRTRACK_ABI_VERSION, sizeof(nrtrack_plugin),
                                NRTRACK_KIND_CONTROLLER, "nmpc", "test", "", nmpc::kSchema,
                                nmpc::kSchemaSize, nullptr, nullptr, "*", nullptr, nullptr, 0};
  return p;
}

// configs/controllers/<name>.yaml with "key=value" overrides applied on top.
inline nmpc::NmpcConfig load_nmpc_config(const std::string& name, const sdk::Vehicle& vehicle,
                                         const std::vector<std::string>& overrides = {}) {
  config::ParamSet set(nmpc_descriptor());
  set.apply(config::ConfigFile::load(std::string(NRTRACK_CONFIG_DIR) + "/controllers/" +
                                     name + ".yaml"));
  for (const auto& o : overrides) set.set(o, "test");
  return nmpc::read_config(sdk::Params(nmpc::kSchema, nmpc::kSchemaSize, set.values()), vehicle);
}

}  // namespace nrtrack::test
