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

namespace nrtrack::sdk {

// A vehicle instance seen from a controller: sizes, output map and the model's derivatives.
class Vehicle {
 public:
  explicit Vehicle(const nrtrack_vehicle_model& m) : m_(m) {}
  int nx() const { return m_.info->nx; }
  int nu() const { return m_.info->nu; }
  int ny() const { return m_.info->ny; }
  int output_state(int i) const { return m_.info->output_state[i]; }
  bool output_is_angle(int i) const { return m_.info->output_is_angle[i] != 0; }
  const nrtrack_vehicle_info& info() const { return *m_.info; }

  void f(const double* x, const double* u, double* xdot) const {
    m_.vt->f(m_.self, x, u, xdot);
  }
  // k <= NRTRACK_MAX_TANGENTS columns; see nrtrack_vehicle_vtable::jvp.
  void jvp(const double* x, const double* u, int k, const double* dx, const double* du,
           double* xdot, double* dxdot) const {
    m_.vt->jvp(m_.self, x, u, k, dx, du, xdot, dxdot);
  }
  void jacobian(const double* x, const double* u, double* xdot, double* A, double* B) const {
    m_.vt->jacobian(m_.self, x, u, xdot, A, B);
  }
  void equilibrium(const double* y, double* x, double* u) const {
    m_.vt->equilibrium(m_.self, y, x, u);
  }

 private:
  nrtrack_vehicle_model m_;
};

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
                      nrtrack_error* err) {
    C* c = nullptr;
    guarded(err, [&] { c = new C(Params(specs(), spec_count(), values), Vehicle(*model)); });
    return c;
  }
  static void destroy(void* self) { delete static_cast<C*>(self); }
  static double period(void* self) { return static_cast<C*>(self)->period(); }
  static int reset(void* self, double t, const double* x, const double* u0, nrtrack_error* err) {
    return guarded(err, [&] { static_cast<C*>(self)->reset(t, x, u0); });
  }
  static int step(void* self, double t, const double* x, const nrtrack_reference* ref, double* u,
                  nrtrack_error* err) {
    return guarded(err, [&] { static_cast<C*>(self)->step(t, x, Reference(*ref), u); });
  }
  static int input_limits(void* self, double* lo, double* hi) {
    static_cast<C*>(self)->input_limits(lo, hi);
    return 0;
  }
  static int counters(void* self, nrtrack_counter* out, int max) {
    return static_cast<C*>(self)->counters(out, max);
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
