// SPDX-License-Identifier: BSD-3-Clause
// schemas.cpp — nr's schema as a plugin table, and the blimp's through its own entry point.
#include "schemas.hpp"

#include "nr_schema.hpp"

extern "C" const nrtrack_plugin* nrtrack_plugin_entry(void);  // plugins/blimp/blimp_plugin.cpp

namespace nrtrack::fuzz {

std::array<const nrtrack_plugin*, 2> config_schemas() {
  static const nrtrack_plugin nr{NRTRACK_ABI_VERSION,
                                 static_cast<uint32_t>(sizeof(nrtrack_plugin)),
                                 NRTRACK_KIND_CONTROLLER,
                                 "nr",
                                 "fuzz",
                                 "",
                                 nr::schema::kParams,
                                 nr::schema::kParamCount,
                                 nullptr,
                                 nullptr,
                                 "*",
                                 nullptr,
                                 nullptr,
                                 0};
  return {&nr, nrtrack_plugin_entry()};
}

}  // namespace nrtrack::fuzz
