// SPDX-License-Identifier: BSD-3-Clause
// A plugin whose shipped-file table is corrupt (a negative count): refused with the reason.
#include "stub_controller.hpp"

extern "C" NRTRACK_EXPORT const nrtrack_plugin* nrtrack_plugin_entry(void) {
  static const nrtrack_plugin p{NRTRACK_ABI_VERSION, sizeof(nrtrack_plugin), NRTRACK_KIND_CONTROLLER,
                                "bad_files", "0.0.1", "", nullptr, 0, nullptr, nullptr, "*",
                                &stub::vtable, nullptr, -1};
  return &p;
}
