// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sdk/shipped_files.hpp — the files a plugin carries inside itself (nrtrack_shipped_file).
//
// nrtrack_add_plugin(NAME ... FILES controllers/nr.yaml trajectories/square.yaml) in CMake
// compiles the listed files of the plugin's folder into the plugin as the two symbols below;
// a plugin built without FILES leaves them undefined, and being weak they read as "none". The
// NRTRACK_*_PLUGIN macros put them into the descriptor (docs/plugins.md, "Files a plugin ships").
#pragma once

#include <nrtrack/abi.h>

extern "C" {
__attribute__((weak, visibility("hidden"))) extern const nrtrack_shipped_file nrtrack_plugin_files[];
__attribute__((weak, visibility("hidden"))) extern const int nrtrack_plugin_file_count;
}

namespace nrtrack::sdk {

inline const nrtrack_shipped_file* shipped_files() {
  return &nrtrack_plugin_file_count != nullptr ? nrtrack_plugin_files : nullptr;
}
inline int shipped_file_count() {
  return &nrtrack_plugin_file_count != nullptr ? nrtrack_plugin_file_count : 0;
}

}  // namespace nrtrack::sdk
