// A plugin built for a future ABI: the loader must refuse it by version alone.
#include <nrtrack/abi.h>

extern "C" NRTRACK_EXPORT const nrtrack_plugin* nrtrack_plugin_entry(void) {
  static const nrtrack_plugin p{NRTRACK_ABI_VERSION + 41, sizeof(nrtrack_plugin),
                                NRTRACK_KIND_VEHICLE, "future", "9.9.9", "", nullptr, 0,
                                nullptr, nullptr, nullptr, nullptr};
  return &p;
}
