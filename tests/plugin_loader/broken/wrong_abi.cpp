// SPDX-License-Identifier: BSD-3-Clause
// A plugin built for another ABI (42): the loader must refuse it by version alone.
#include <nrtrack/abi.h>

extern "C" NRTRACK_EXPORT const nrtrack_plugin* nrtrack_plugin_entry(void) {
  static const nrtrack_plugin p{42, sizeof(nrtrack_plugin),
                                NRTRACK_KIND_VEHICLE, "future", "9.9.9", "", nullptr, 0,
                                nullptr, nullptr, nullptr, nullptr, nullptr, 0};
  return &p;
}
