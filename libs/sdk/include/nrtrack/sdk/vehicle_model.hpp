// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sdk/vehicle_model.hpp — one vehicle instance behind the C ABI, seen from C++: its sizes,
// its output map and every vtable function with its result checked.
//
// A controller receives one (controller.hpp); the host's owning handle, plugins::Vehicle, is one
// too, so the host and every controller call a vehicle through this class only. A call the
// plugin reports as failed (non-zero return) throws PluginError naming the vehicle and the
// function; a call that succeeds costs one comparison and never allocates.
#pragma once

#include <nrtrack/abi.h>
#include <nrtrack/error.hpp>

#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace nrtrack::sdk {

// A plugin that refused its parameters (`key` names the one, when it said), or a plugin call
// that failed: bad input unless the caller knows better (a call failing mid-run).
struct PluginError : Error {
  using Error::Error;
};

class Vehicle {
 public:
  // `name` is the vehicle plugin's, for messages; a controller is handed the model without it.
  explicit Vehicle(const nrtrack_vehicle_model& m, std::string name = {})
      : m_(m), name_(std::move(name)) {}

  const std::string& name() const { return name_; }
  const nrtrack_vehicle_model& model() const { return m_; }
  const nrtrack_vehicle_info& info() const { return *m_.info; }
  int nx() const { return m_.info->nx; }
  int nu() const { return m_.info->nu; }
  int ny() const { return m_.info->ny; }
  int output_state(int i) const { return m_.info->output_state[i]; }
  bool output_is_angle(int i) const { return m_.info->output_is_angle[i] != 0; }

  void f(const double* x, const double* u, double* xdot) const {
    if (const int rc = m_.vt->f(m_.self, x, u, xdot)) fail("f", rc);
  }
  // k <= NRTRACK_MAX_TANGENTS columns; see nrtrack_vehicle_vtable::jvp.
  void jvp(const double* x, const double* u, int k, const double* dx, const double* du,
           double* xdot, double* dxdot) const {
    if (const int rc = m_.vt->jvp(m_.self, x, u, k, dx, du, xdot, dxdot)) fail_jvp(k, rc);
  }
  void jacobian(const double* x, const double* u, double* xdot, double* A, double* B) const {
    if (const int rc = m_.vt->jacobian(m_.self, x, u, xdot, A, B)) fail("jacobian", rc);
  }
  void equilibrium(const double* y, double* x, double* u) const {
    if (const int rc = m_.vt->equilibrium(m_.self, y, x, u)) fail("equilibrium", rc);
  }

  // Optional functions: NULL in plugins that do not provide them, and absent from tables shorter
  // than this header's (a host built before the field was appended).
  bool has_f_ext() const { return f_ext_fn() != nullptr; }
  // Throws PluginError when the vehicle has no f_ext; check has_f_ext() first.
  void f_ext(const double* x, const double* u, const double* force_world, double* xdot) const {
    const auto fn = f_ext_fn();
    if (!fn) missing("f_ext", "does not support wind forces");
    if (const int rc = fn(m_.self, x, u, force_world, xdot)) fail("f_ext", rc);
  }
  // The actuators' limits (nu each), +-infinity where the vehicle states none. False when the
  // vehicle has no limits at all; throws PluginError when it has them and the call fails.
  bool input_limits(double* lo, double* hi) const {
    for (int i = 0; i < nu(); ++i) {
      lo[i] = -std::numeric_limits<double>::infinity();
      hi[i] = std::numeric_limits<double>::infinity();
    }
    const auto fn = NRTRACK_HAS_FIELD(m_.vt->struct_size, nrtrack_vehicle_vtable, input_limits)
                        ? m_.vt->input_limits
                        : nullptr;
    if (!fn) return false;
    if (const int rc = fn(m_.self, lo, hi)) fail("input_limits", rc);
    return true;
  }
  // The actuators' first-order time constants (nu, s; 0 where a command acts at once): all 0 when
  // the vehicle states no lag. Throws PluginError when it has one and the call fails.
  void input_lag(double* tau) const {
    for (int i = 0; i < nu(); ++i) tau[i] = 0.0;
    const auto fn = NRTRACK_HAS_FIELD(m_.vt->struct_size, nrtrack_vehicle_vtable, input_lag)
                        ? m_.vt->input_lag
                        : nullptr;
    if (fn)
      if (const int rc = fn(m_.self, tau)) fail("input_lag", rc);
  }
  bool has_emit_c() const {
    return NRTRACK_HAS_FIELD(m_.vt->struct_size, nrtrack_vehicle_vtable, emit_c) &&
           m_.vt->emit_c != nullptr;
  }
  // C for the model through `write` (nrtrack_vehicle_vtable::emit_c); throws PluginError with
  // the plugin's own reason when it fails, or when the vehicle has no emit_c.
  void emit_c(const nrtrack_codegen_request& request,
              void (*write)(void* ctx, const char* text, size_t length), void* ctx) const {
    if (!has_emit_c()) missing("emit_c", "cannot generate code");
    nrtrack_error err{};
    if (const int rc = m_.vt->emit_c(m_.self, &request, write, ctx, &err))
      fail("emit_c", rc, err.message[0] ? err.message : nullptr);
  }

 protected:
  nrtrack_vehicle_model m_;  // an owner (plugins::Vehicle) sets and clears `self`
  std::string name_;

 public:
  // What a failed call throws (PluginError naming the vehicle and the call), for callers that
  // call the vtable directly, such as the nr core. Out of line in effect (cold, only on failure),
  // so the checked calls stay small.
  // Out of line in effect (cold, only on failure), so the checked calls stay small.
  [[noreturn]] void fail(const char* function, int rc, const char* reason = nullptr) const {
    std::string msg = who() + ": " + function + " failed (returned " + std::to_string(rc) + ")";
    if (reason) msg += ": " + std::string(reason);
    throw PluginError(msg);
  }
  [[noreturn]] void fail_jvp(int k, int rc) const {
    throw PluginError(who() + ": jvp with k = " + std::to_string(k) +
                      " tangent directions failed (returned " + std::to_string(rc) +
                      "; 1 <= k <= " + std::to_string(NRTRACK_MAX_TANGENTS) + ")");
  }
 private:
  using FExtFn = int (*)(void*, const double*, const double*, const double*, double*);
  FExtFn f_ext_fn() const {
    return NRTRACK_HAS_FIELD(m_.vt->struct_size, nrtrack_vehicle_vtable, f_ext) ? m_.vt->f_ext
                                                                               : nullptr;
  }
  std::string who() const { return name_.empty() ? "the vehicle" : "vehicle '" + name_ + "'"; }
  [[noreturn]] void missing(const char* function, const char* what) const {
    throw PluginError(who() + " " + what + ": its plugin provides no " + function);
  }
};

}  // namespace nrtrack::sdk
