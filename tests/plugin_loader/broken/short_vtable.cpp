// SPDX-License-Identifier: BSD-3-Clause
// A controller whose vtable claims fewer bytes than this ABI's required functions need (as a
// plugin that filled struct_size wrongly would): refused before any function is called.
#include <nrtrack/abi.h>

extern "C" NRTRACK_EXPORT const nrtrack_plugin* nrtrack_plugin_entry(void) {
  static const nrtrack_controller_vtable vt{8,       nullptr, nullptr, nullptr,
                                            nullptr, nullptr, nullptr, nullptr};
  static const nrtrack_plugin p{NRTRACK_ABI_VERSION, sizeof(nrtrack_plugin),
                                NRTRACK_KIND_CONTROLLER, "stub", "0.0.1", "", nullptr, 0,
                                nullptr, nullptr, "*", &vt, nullptr, 0};
  return &p;
}
