// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sdk/vehicle.hpp — turn one templated model class into a vehicle plugin.
//
// A model is a class with
//   static constexpr int nx, nu, ny;
//   explicit Model(const nrtrack::sdk::Params&);                  // may throw ParamError
//   template <class S>                                               // the one definition
//   void f(const S* x, const S* u, S* xdot, const double* force_world = nullptr) const;
//   void equilibrium(const double* y, double* x, double* u) const;
// and optionally
//   void input_limits(double* lo, double* hi) const;   // the actuators' limits (plant saturation)
//   void input_lag(double* tau) const;                 // the actuators' lag (plant only)
// and NRTRACK_VEHICLE_PLUGIN(Model, "name", "version", "description", info, params) exports it.
// f<double> is the simulation model; f<Dual<K>> gives exact Jacobian-vector products and
// f<codegen::Sym> the generated C (`nrtrack codegen`, docs/codegen.md). These instantiations
// live only in the plugin's own translation unit.
// `force_world` is an external force (N, world frame, 3 values) at the vehicle's reference
// point, or null: how `simulate` applies wind and gusts (the vtable's f_ext is this f with the
// force). Derivatives and generated code take f without it. A model whose f has no such
// parameter supports no wind.
#pragma once

#include <nrtrack/abi.h>
#include <nrtrack/dual.hpp>
#include <nrtrack/sdk/codegen_c_model.hpp>
#include <nrtrack/sdk/params.hpp>
#include <nrtrack/sdk/shipped_files.hpp>
#include <nrtrack/sdk/vehicle_info.hpp>

#include <array>
#include <type_traits>
#include <utility>

namespace nrtrack::sdk {

template <class Model>
struct VehicleAdapter {
  static constexpr int nx = Model::nx, nu = Model::nu;

  static const nrtrack_param_spec*& specs() {
    static const nrtrack_param_spec* s = nullptr;
    return s;
  }
  static int& spec_count() {
    static int n = 0;
    return n;
  }

  static void* create(const nrtrack_param_value* values, nrtrack_error* err) noexcept {
    Model* m = nullptr;
    if constexpr (std::is_constructible_v<Model, const Params&>) {
      guarded(err, [&] { m = new Model(Params(specs(), spec_count(), values)); });
    } else {
      // A model used in-process (tests, tools) without a parameter schema.
      fill_error(err, "", "this model is not constructible from parameters");
    }
    return m;
  }
  static void destroy(void* self) noexcept { delete static_cast<Model*>(self); }

  // Every function below catches all exceptions (caught, or guarded where there is an error
  // slot) and returns non-zero instead: nothing may unwind across the C ABI.
  static int f(void* self, const double* x, const double* u, double* xdot) noexcept {
    return caught(1, [&] {
      static_cast<const Model*>(self)->template f<double>(x, u, xdot);
      return 0;
    });
  }

  template <int K>
  static void jvp_k(const Model& m, const double* x, const double* u, const double* dx,
                    const double* du, double* xdot, double* dxdot) {
    using D = Dual<K>;
    std::array<D, nx> xd;
    std::array<D, nu> ud;
    std::array<D, nx> fd;
    load_duals(xd.data(), nx, x, dx);
    load_duals(ud.data(), nu, u, du);
    m.template f<D>(xd.data(), ud.data(), fd.data());
    store_duals(fd.data(), nx, xdot, dxdot);
  }

  using JvpFn = void (*)(const Model&, const double*, const double*, const double*,
                         const double*, double*, double*);
  template <int... I>
  static constexpr std::array<JvpFn, sizeof...(I)> jvp_table(std::integer_sequence<int, I...>) {
    return {&jvp_k<I + 1>...};
  }

  static int jvp(void* self, const double* x, const double* u, int k, const double* dx,
                 const double* du, double* xdot, double* dxdot) noexcept {
    static constexpr auto table =
        jvp_table(std::make_integer_sequence<int, NRTRACK_MAX_TANGENTS>{});
    if (k < 1 || k > NRTRACK_MAX_TANGENTS) return 1;
    return caught(1, [&] {
      table[k - 1](*static_cast<const Model*>(self), x, u, dx, du, xdot, dxdot);
      return 0;
    });
  }

  // Identity seeds over [x; u] in chunks of at most NRTRACK_MAX_TANGENTS directions.
  static int jacobian(void* self, const double* x, const double* u, double* xdot, double* A,
                      double* B) noexcept {
    constexpr int total = nx + nu;
    constexpr int chunk = total < NRTRACK_MAX_TANGENTS ? total : NRTRACK_MAX_TANGENTS;
    std::array<double, nx * chunk> dx{};
    std::array<double, nu * chunk> du{};
    std::array<double, nx * chunk> out{};
    for (int start = 0; start < total; start += chunk) {
      const int k = total - start < chunk ? total - start : chunk;
      dx.fill(0.0);
      du.fill(0.0);
      for (int j = 0; j < k; ++j) {
        const int dir = start + j;
        if (dir < nx) dx[j * nx + dir] = 1.0;
        else du[j * nu + (dir - nx)] = 1.0;
      }
      if (jvp(self, x, u, k, dx.data(), du.data(), start == 0 ? xdot : nullptr, out.data()) != 0)
        return 1;
      for (int j = 0; j < k; ++j) {
        const int dir = start + j;
        double* col = dir < nx ? A + dir * nx : B + (dir - nx) * nx;
        for (int i = 0; i < nx; ++i) col[i] = out[j * nx + i];
      }
    }
    return 0;
  }

  static int equilibrium(void* self, const double* y, double* x, double* u) noexcept {
    return caught(1, [&] {
      static_cast<const Model*>(self)->equilibrium(y, x, u);
      return 0;
    });
  }

  // f_ext is the model's own f with the force: a model whose f takes no force has no f_ext
  // (NULL in the vtable; this entry then reports failure).
  template <class M, class = void>
  struct TakesForce : std::false_type {};
  template <class M>
  struct TakesForce<M, std::void_t<decltype(std::declval<const M&>().template f<double>(
                           static_cast<const double*>(nullptr), static_cast<const double*>(nullptr),
                           static_cast<double*>(nullptr), static_cast<const double*>(nullptr)))>>
      : std::true_type {};
  static constexpr bool kTakesForce = TakesForce<Model>::value;
  static int f_ext(void* self, const double* x, const double* u, const double* force_world,
                   double* xdot) noexcept {
    return caught(1, [&] {
      if constexpr (kTakesForce)
        static_cast<const Model*>(self)->template f<double>(x, u, xdot, force_world);
      return kTakesForce ? 0 : 1;
    });
  }

  // C for f and its Jacobians, from f<codegen::Sym>: every plugin built on this adapter can
  // generate code without writing any (codegen_c_model.hpp describes the text).
  static int emit_c(void* self, const nrtrack_codegen_request* request,
                    void (*write)(void* ctx, const char* text, size_t length), void* ctx,
                    nrtrack_error* err) noexcept {
    return guarded(err, [&] {
      codegen::ModelTrace trace = codegen::trace_model(*static_cast<const Model*>(self));
      const std::string text = codegen::model_c_bundle(trace, *request);
      write(ctx, text.data(), text.size());
    });
  }

  template <class M, class = void>
  struct HasLimits : std::false_type {};
  template <class M>
  struct HasLimits<M, std::void_t<decltype(std::declval<const M&>().input_limits(
                          static_cast<double*>(nullptr), static_cast<double*>(nullptr)))>>
      : std::true_type {};
  static constexpr bool kHasLimits = HasLimits<Model>::value;
  static int input_limits(void* self, double* lo, double* hi) noexcept {
    return caught(1, [&] {
      if constexpr (kHasLimits) static_cast<const Model*>(self)->input_limits(lo, hi);
      return kHasLimits ? 0 : 1;
    });
  }

  template <class M, class = void>
  struct HasLag : std::false_type {};
  template <class M>
  struct HasLag<M, std::void_t<decltype(std::declval<const M&>().input_lag(static_cast<double*>(nullptr)))>>
      : std::true_type {};
  static constexpr bool kHasLag = HasLag<Model>::value;
  static int input_lag(void* self, double* tau) noexcept {
    return caught(1, [&] {
      if constexpr (kHasLag) static_cast<const Model*>(self)->input_lag(tau);
      return kHasLag ? 0 : 1;
    });
  }

  static const nrtrack_vehicle_vtable* vtable() {
    static const nrtrack_vehicle_vtable vt{sizeof(nrtrack_vehicle_vtable),
                                           &create,
                                           &destroy,
                                           &f,
                                           &jvp,
                                           &jacobian,
                                           &equilibrium,
                                           kTakesForce ? &f_ext : nullptr,
                                           &emit_c,
                                           kHasLimits ? &input_limits : nullptr,
                                           kHasLag ? &input_lag : nullptr};
    return &vt;
  }
};

}  // namespace nrtrack::sdk

// Exports the entry point of a vehicle plugin. `info` is a constexpr nrtrack_vehicle_info
// (best made by sdk::vehicle_info<MODEL>, vehicle_info.hpp) and `params` an array of
// nrtrack_param_spec, both with static storage; the info's sizes are checked against the model.
#define NRTRACK_VEHICLE_PLUGIN(MODEL, NAME, VERSION, DESCRIPTION, INFO, PARAMS)                 \
  static_assert(INFO.nx == MODEL::nx && INFO.nu == MODEL::nu && INFO.ny == MODEL::ny,         \
                "the vehicle info's nx, nu, ny differ from the model's");                     \
  static_assert(MODEL::ny == NRTRACK_NY, "Model::ny must be NRTRACK_NY (x, y, z, yaw)");       \
  extern "C" NRTRACK_EXPORT const nrtrack_plugin* nrtrack_plugin_entry(void) {                \
    using Adapter = ::nrtrack::sdk::VehicleAdapter<MODEL>;                                     \
    Adapter::specs() = PARAMS;                                                                 \
    Adapter::spec_count() = static_cast<int>(sizeof(PARAMS) / sizeof(PARAMS[0]));              \
    static const nrtrack_plugin plugin{NRTRACK_ABI_VERSION,                                    \
                                       static_cast<uint32_t>(sizeof(nrtrack_plugin)),          \
                                       NRTRACK_KIND_VEHICLE,                                   \
                                       NAME,                                                   \
                                       VERSION,                                                \
                                       DESCRIPTION,                                            \
                                       PARAMS,                                                 \
                                       Adapter::spec_count(),                                  \
                                       &INFO,                                                  \
                                       Adapter::vtable(),                                      \
                                       nullptr,                                                \
                                       nullptr,                                                \
                                       ::nrtrack::sdk::shipped_files(),                        \
                                       ::nrtrack::sdk::shipped_file_count()};                  \
    return &plugin;                                                                            \
  }
