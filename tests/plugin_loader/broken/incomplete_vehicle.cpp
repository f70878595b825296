// SPDX-License-Identifier: BSD-3-Clause
// A vehicle descriptor with the right ABI version but no functions.
#include <nrtrack/abi.h>

extern "C" NRTRACK_EXPORT const nrtrack_plugin* nrtrack_plugin_entry(void) {
  static const nrtrack_vehicle_vtable vt{sizeof(nrtrack_vehicle_vtable), nullptr, nullptr, nullptr,
                                         nullptr, nullptr, nullptr, nullptr, nullptr, nullptr};
  static const nrtrack_plugin p{NRTRACK_ABI_VERSION, sizeof(nrtrack_plugin), NRTRACK_KIND_VEHICLE,
                                "hollow", "0.0.1", "", nullptr, 0, nullptr, &vt, nullptr, nullptr, nullptr, 0};
  return &p;
}
