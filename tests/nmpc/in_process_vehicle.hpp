// SPDX-License-Identifier: BSD-3-Clause
// in_process_vehicle.hpp — a vehicle model wrapped in the C ABI without dlopen, for unit tests:
// the same VehicleAdapter the plugins use, so jvp/jacobian are the real dual-number ones.
#pragma once

#include <nrtrack/abi.h>
#include <nrtrack/sdk/controller.hpp>
#include <nrtrack/sdk/vehicle.hpp>

#include <string>
#include <vector>

namespace nrtrack::test {

// Model must satisfy the VehicleAdapter contract; Model(const sdk::Params&) is never called.
template <class Model>
class InProcessVehicle {
 public:
  // output_state / output_is_angle: ny entries each.
  InProcessVehicle(Model model, std::vector<int> output_state, std::vector<int> output_is_angle)
      : model_(std::move(model)),
        output_state_(std::move(output_state)),
        output_is_angle_(std::move(output_is_angle)) {
    info_.nx = Model::nx;
    info_.nu = Model::nu;
    info_.ny = Model::ny;
    info_.output_state = output_state_.data();
    info_.output_is_angle = output_is_angle_.data();
    info_.trajectory_set = "";
  }
  InProcessVehicle(const InProcessVehicle&) = delete;

  nrtrack_vehicle_model model() {
    return {&info_, sdk::VehicleAdapter<Model>::vtable(), &model_};
  }
  sdk::Vehicle vehicle() { return sdk::Vehicle(model()); }
  const Model& raw() const { return model_; }

 private:
  Model model_;
  std::vector<int> output_state_, output_is_angle_;
  nrtrack_vehicle_info info_{};
};

// A reference from a callable r(t) -> (r, rdot), as the simulator would hand it over.
template <class Fn>
struct FunctionReference {
  explicit FunctionReference(Fn fn, int ny = 4) : fn(std::move(fn)) {
    c.ctx = this;
    c.ny = ny;
    c.sample = &FunctionReference::call;
  }
  static int call(void* ctx, double t, double* r, double* rdot, double* rddot) {
    auto* self = static_cast<FunctionReference*>(ctx);
    double rd[4] = {}, rdd[4] = {};
    const int rc = self->fn(t, r, rdot ? rdot : rd, rddot ? rddot : rdd);
    return rc;
  }
  Fn fn;
  nrtrack_reference c{};
};

}  // namespace nrtrack::test
