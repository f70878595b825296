// SPDX-License-Identifier: BSD-3-Clause
// A vehicle descriptor with every function but a state count of 10^6: `model eval` once
// allocated nx^2 doubles for it and printed std::bad_alloc.
#include <nrtrack/abi.h>

namespace {
void* create(const nrtrack_param_value*, nrtrack_error*) { return nullptr; }
void destroy(void*) {}
int f(void*, const double*, const double*, double*) { return 0; }
int jvp(void*, const double*, const double*, int, const double*, const double*, double*, double*) {
  return 0;
}
int jacobian(void*, const double*, const double*, double*, double*, double*) { return 0; }
int equilibrium(void*, const double*, double*, double*) { return 0; }
const char* const kNames[] = {"x"};
const int kOutputs[] = {0, 0, 0, 0};
}  // namespace

extern "C" NRTRACK_EXPORT const nrtrack_plugin* nrtrack_plugin_entry(void) {
  static const nrtrack_vehicle_info info{1000000, 1, 4, kNames, nullptr, kNames, nullptr, kOutputs,
                                         kOutputs, nullptr, ""};
  static nrtrack_vehicle_vtable vt{};
  vt.struct_size = sizeof(nrtrack_vehicle_vtable);
  vt.create = create;
  vt.destroy = destroy;
  vt.f = f;
  vt.jvp = jvp;
  vt.jacobian = jacobian;
  vt.equilibrium = equilibrium;
  static const nrtrack_plugin p{NRTRACK_ABI_VERSION, sizeof(nrtrack_plugin), NRTRACK_KIND_VEHICLE,
                                "huge", "0.0.1", "", nullptr, 0, &info, &vt, nullptr, nullptr, nullptr, 0};
  return &p;
}
