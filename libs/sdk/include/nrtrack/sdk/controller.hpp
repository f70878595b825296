// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sdk/controller.hpp — turn a C++ controller class into a controller plugin.
//
// A controller is a class with
//   Controller(const nrtrack::sdk::Params&, const nrtrack::sdk::Vehicle&);   // may throw
//   double period() const;                                                   // s
//   void reset(double t, const double* x, const double* u0);
//   void step(double t, const double* x, const nrtrack::sdk::Reference& ref, double* u);
//   void input_limits(double* lo, double* hi) const;
//   int counters(nrtrack_counter* out, int max) const;
// and NRTRACK_CONTROLLER_PLUGIN(Class, "name", "version", "description", "vehicles", params)
// exports it. step() must not allocate; it may throw only when no command can be produced.
#pragma once

#include <nrtrack/abi.h>
#include <nrtrack/sdk/params.hpp>
#include <nrtrack/sdk/shipped_files.hpp>
#include <nrtrack/sdk/vehicle_model.hpp>

#include <limits>

namespace nrtrack::sdk {

class Reference {
 public:
  explicit Reference(const nrtrack_reference& r) : r_(r) {}
  int ny() const { return r_.ny; }
  // r, rdot, rddot: ny values each; rdot/rddot may be null.
  bool sample(double t, double* r, double* rdot = nullptr, double* rddot = nullptr) const {
    return r_.sample(r_.ctx, t, r, rdot, rddot) == 0;
  }

 private:
  const nrtrack_reference& r_;
};

template <class C>
struct ControllerAdapter {
  static const nrtrack_param_spec*& specs() {
    static const nrtrack_param_spec* s = nullptr;
    return s;
  }
  static int& spec_count() {
    static int n = 0;
    return n;
  }
  static void* create(const nrtrack_param_value* values, const nrtrack_vehicle_model* model,
                      nrtrack_error* err) noexcept {
    C* c = nullptr;
    guarded(err, [&] { c = new C(Params(specs(), spec_count(), values), Vehicle(*model)); });
    return c;
  }
  // A destructor cannot throw (it is noexcept), so destroy needs no guard.
  static void destroy(void* self) noexcept { delete static_cast<C*>(self); }
  // The functions without an error slot catch everything too (caught), and say so by their
  // result: nothing may unwind across the C ABI.
  static double period(void* self) noexcept {
    // NaN: the host refuses a non-finite period.
    return caught(std::numeric_limits<double>::quiet_NaN(),
                  [&] { return static_cast<C*>(self)->period(); });
  }
  static int reset(void* self, double t, const double* x, const double* u0,
                   nrtrack_error* err) noexcept {
    return guarded(err, [&] { static_cast<C*>(self)->reset(t, x, u0); });
  }
  static int step(void* self, double t, const double* x, const nrtrack_reference* ref, double* u,
                  nrtrack_error* err) noexcept {
    return guarded(err, [&] { static_cast<C*>(self)->step(t, x, Reference(*ref), u); });
  }
  static int input_limits(void* self, double* lo, double* hi) noexcept {
    return caught(1, [&] {
      static_cast<C*>(self)->input_limits(lo, hi);
      return 0;
    });
  }
  static int counters(void* self, nrtrack_counter* out, int max) noexcept {
    return caught(-1, [&] { return static_cast<C*>(self)->counters(out, max); });
  }
  static const nrtrack_controller_vtable* vtable() {
    static const nrtrack_controller_vtable vt{sizeof(nrtrack_controller_vtable),
                                              &create,
                                              &destroy,
                                              &period,
                                              &reset,
                                              &step,
                                              &input_limits,
                                              &counters};
    return &vt;
  }
};

}  // namespace nrtrack::sdk

#define NRTRACK_CONTROLLER_PLUGIN(CLASS, NAME, VERSION, DESCRIPTION, VEHICLES, PARAMS)          \
  extern "C" NRTRACK_EXPORT const nrtrack_plugin* nrtrack_plugin_entry(void) {                \
    using Adapter = ::nrtrack::sdk::ControllerAdapter<CLASS>;                                  \
    Adapter::specs() = PARAMS;                                                                 \
    Adapter::spec_count() = static_cast<int>(sizeof(PARAMS) / sizeof(PARAMS[0]));              \
    static const nrtrack_plugin plugin{NRTRACK_ABI_VERSION,                                    \
                                       static_cast<uint32_t>(sizeof(nrtrack_plugin)),          \
                                       NRTRACK_KIND_CONTROLLER,                                \
                                       NAME,                                                   \
                                       VERSION,                                                \
                                       DESCRIPTION,                                            \
                                       PARAMS,                                                 \
                                       Adapter::spec_count(),                                  \
                                       nullptr,                                                \
                                       nullptr,                                                \
                                       VEHICLES,                                               \
                                       Adapter::vtable(),                                      \
                                       ::nrtrack::sdk::shipped_files(),                        \
                                       ::nrtrack::sdk::shipped_file_count()};                  \
    return &plugin;                                                                            \
  }
