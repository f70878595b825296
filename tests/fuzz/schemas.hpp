// SPDX-License-Identifier: BSD-3-Clause
// schemas.hpp — the real plugin schemas the config target checks configs against, without
// loading any plugin: nr's (plugins/nr/nr_schema.hpp: choices, booleans, lists of any length)
// and the blimp's (plugins/blimp/blimp_plugin.cpp, compiled in: fixed-length lists).
#pragma once

#include <nrtrack/abi.h>

#include <array>

namespace nrtrack::fuzz {

// Name and schema only: no vtables, as ParamSet reads nothing else.
std::array<const nrtrack_plugin*, 2> config_schemas();

}  // namespace nrtrack::fuzz
