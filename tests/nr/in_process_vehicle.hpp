// SPDX-License-Identifier: BSD-3-Clause
// in_process_vehicle.hpp — the blimp and quadrotor models behind the same C vtable the host hands
// a controller, without loading their plugins: the nr core is tested exactly as it runs.
#pragma once

#include "blimp_model.hpp"
#include "quadrotor_model.hpp"

#include <nrtrack/sdk/controller.hpp>
#include <nrtrack/sdk/vehicle.hpp>

namespace nrtrack::nr::testing {

// Owns a model and its description; not copyable because the handle points into it.
template <class Model>
class InProcessVehicle {
 public:
  InProcessVehicle(const nrtrack_vehicle_info& info, const Model& model) : info_(info), model_(model) {}
  InProcessVehicle(const InProcessVehicle&) = delete;
  InProcessVehicle& operator=(const InProcessVehicle&) = delete;

  nrtrack_vehicle_model handle() const {
    return {&info_, sdk::VehicleAdapter<Model>::vtable(), const_cast<Model*>(&model_)};
  }
  sdk::Vehicle vehicle() const { return sdk::Vehicle(handle()); }
  const Model& model() const { return model_; }

 private:
  nrtrack_vehicle_info info_;
  Model model_;
};

struct BlimpDescription {
  static constexpr const char* states[] = {"vx", "vy", "vz", "wx", "wy", "wz",
                                           "x",  "y",  "z",  "phi", "theta", "psi"};
  static constexpr const char* inputs[] = {"fx", "fy", "fz", "tau_z"};
  static constexpr int outputs[] = {6, 7, 8, 11};
  static constexpr int angles[] = {0, 0, 0, 1};
  static constexpr nrtrack_vehicle_info info{12,     4,      4,       states,  states, inputs,
                                             inputs, outputs, angles, nullptr, "blimp"};
};

struct QuadrotorDescription {
  static constexpr const char* states[] = {"px", "py", "pz", "vx", "vy",
                                           "vz", "phi", "theta", "psi"};
  static constexpr const char* inputs[] = {"thrust", "p", "q", "r"};
  static constexpr int outputs[] = {0, 1, 2, 8};
  static constexpr int angles[] = {0, 0, 0, 1};
  static constexpr nrtrack_vehicle_info info{9,      4,       4,      states,  states,
                                             inputs, inputs,  outputs, angles, nullptr,
                                             "quadrotor"};
};

struct Blimp : InProcessVehicle<vehicles::BlimpModel> {
  explicit Blimp(const vehicles::BlimpParams& p = {})
      : InProcessVehicle(BlimpDescription::info, vehicles::BlimpModel(p)) {}
};

struct Quadrotor : InProcessVehicle<vehicles::QuadrotorModel> {
  explicit Quadrotor(const vehicles::QuadrotorParams& p = {})
      : InProcessVehicle(QuadrotorDescription::info, vehicles::QuadrotorModel(p)) {}
};

}  // namespace nrtrack::nr::testing
