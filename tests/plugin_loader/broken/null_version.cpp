// SPDX-License-Identifier: BSD-3-Clause
// A controller descriptor that is complete but for its version string (NULL): once listed as
// "(null)", and `plugins --json` threw.
#include <nrtrack/abi.h>

namespace {
void* create(const nrtrack_param_value*, const nrtrack_vehicle_model*, nrtrack_error*) { return nullptr; }
void destroy(void*) {}
double period(void*) { return 0.01; }
int reset(void*, double, const double*, const double*, nrtrack_error*) { return 0; }
int step(void*, double, const double*, const nrtrack_reference*, double*, nrtrack_error*) { return 0; }
int limits(void*, double*, double*) { return 0; }
int counters(void*, nrtrack_counter*, int) { return 0; }
}  // namespace

extern "C" NRTRACK_EXPORT const nrtrack_plugin* nrtrack_plugin_entry(void) {
  static const nrtrack_controller_vtable vt{sizeof(nrtrack_controller_vtable), create, destroy, period,
                                            reset, step, limits, counters};
  static const nrtrack_plugin p{NRTRACK_ABI_VERSION, sizeof(nrtrack_plugin), NRTRACK_KIND_CONTROLLER,
                                "versionless", nullptr, "", nullptr, 0, nullptr, nullptr, "*", &vt,
                                nullptr, 0};
  return &p;
}
