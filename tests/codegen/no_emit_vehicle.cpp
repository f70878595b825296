// SPDX-License-Identifier: BSD-3-Clause
// no_emit_vehicle.cpp — a vehicle plugin built before emit_c joined the vtable: its
// struct_size ends before that field. `nrtrack codegen` must refuse it with a clear message, and
// the host must not read the bytes beyond the declared size (here a trap that would abort).
#include <nrtrack/sdk/vehicle.hpp>

#include <cstddef>
#include <cstdio>
#include <cstdlib>

namespace {

struct Drifter {
  static constexpr int nx = 4, nu = 4, ny = 4;
  explicit Drifter(const nrtrack::sdk::Params&) {}
  template <class S>
  void f(const S* x, const S* u, S* xdot) const {
    for (int i = 0; i < nx; ++i) xdot[i] = u[i] - 0.1 * x[i];
  }
  void equilibrium(const double* y, double* x, double* u) const {
    for (int i = 0; i < nx; ++i) x[i] = y[i], u[i] = 0.1 * y[i];
  }
};

using Adapter = nrtrack::sdk::VehicleAdapter<Drifter>;

int trap(void*, const nrtrack_codegen_request*, void (*)(void*, const char*, size_t), void*,
         nrtrack_error*) {
  std::fputs("the host called a vtable entry beyond the plugin's struct_size\n", stderr);
  std::abort();
}

const double kUnused[] = {0.0};
const nrtrack_param_spec kParams[] = {
    {"unused", NRTRACK_PARAM_REAL, 1, kUnused, 1, -1.0, 1.0, nullptr, "", "nothing"}};
const char* const kNames[] = {"x", "y", "z", "yaw"};
const char* const kUnits[] = {"m", "m", "m", "rad"};
const int kOutputs[] = {0, 1, 2, 3};
const int kAngles[] = {0, 0, 0, 1};
const double kLimits[] = {0, 0, 0, 0};
const nrtrack_vehicle_info kInfo = {4, 4, 4, kNames, kUnits, kNames, kUnits,
                                    kOutputs, kAngles, kLimits, "quadrotor"};
const nrtrack_vehicle_vtable kVtable = {
    static_cast<uint32_t>(offsetof(nrtrack_vehicle_vtable, emit_c)),
    &Adapter::create,
    &Adapter::destroy,
    &Adapter::f,
    &Adapter::jvp,
    &Adapter::jacobian,
    &Adapter::equilibrium,
    nullptr,  // f_ext: no wind
    &trap,
    &Adapter::input_limits};

}  // namespace

extern "C" NRTRACK_EXPORT const nrtrack_plugin* nrtrack_plugin_entry(void) {
  Adapter::specs() = kParams;
  Adapter::spec_count() = 1;
  static const nrtrack_plugin plugin{NRTRACK_ABI_VERSION, sizeof(nrtrack_plugin),
                                     NRTRACK_KIND_VEHICLE, "no_emit_vehicle", "0.0.1",
                                     "a vehicle without code generation", kParams, 1, &kInfo,
                                     &kVtable, nullptr, nullptr, nullptr, 0};
  return &plugin;
}
