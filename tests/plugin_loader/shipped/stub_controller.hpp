// SPDX-License-Identifier: BSD-3-Clause
// A do-nothing controller vtable for loader tests: every required function present.
#pragma once
#include <nrtrack/abi.h>

namespace stub {
inline void* create(const nrtrack_param_value*, const nrtrack_vehicle_model*, nrtrack_error*) {
  static int instance;
  return &instance;
}
inline void destroy(void*) {}
inline double period(void*) { return 0.01; }
inline int reset(void*, double, const double*, const double*, nrtrack_error*) { return 0; }
inline int step(void*, double, const double*, const nrtrack_reference*, double*, nrtrack_error*) {
  return 0;
}
inline int limits(void*, double*, double*) { return 0; }
inline int counters(void*, nrtrack_counter*, int) { return 0; }
inline const nrtrack_controller_vtable vtable{sizeof(nrtrack_controller_vtable), create, destroy,
                                              period, reset, step, limits, counters};
}  // namespace stub
