// SPDX-License-Identifier: BSD-3-Clause
// in_process_vehicles.hpp — the blimp and quadrotor models wrapped as nrtrack_vehicle_model
// without loading their plugins, so the controller core can be tested in-process through the
// same C vtable the host hands it.
#pragma once

#include "blimp_model.hpp"
#include "quadrotor_model.hpp"

#include <nrtrack/sdk/controller.hpp>
#include <nrtrack/sdk/vehicle.hpp>

namespace nrtrack::fbl::testing {

struct BlimpVehicle {
  static constexpr const char* state_names[] = {"vx", "vy", "vz", "wx", "wy", "wz",
                                                "x",  "y",  "z",  "phi", "theta", "psi"};
  static constexpr const char* input_names[] = {"fx", "fy", "fz", "tau_z"};
  static constexpr int output_state[] = {6, 7, 8, 11};
  static constexpr int output_is_angle[] = {0, 0, 0, 1};

  vehicles::BlimpModel model;
  nrtrack_vehicle_info info{12, 4, 4, state_names, state_names, input_names, input_names,
                            output_state, output_is_angle, nullptr, "blimp"};

  nrtrack_vehicle_model handle() {
    return {&info, sdk::VehicleAdapter<vehicles::BlimpModel>::vtable(), &model};
  }
  sdk::Vehicle vehicle() { return sdk::Vehicle(handle()); }
};

struct QuadrotorVehicle {
  static constexpr const char* state_names[] = {"px", "py", "pz", "vx", "vy",
                                                "vz", "phi", "theta", "psi"};
  static constexpr const char* input_names[] = {"thrust", "p", "q", "r"};
  static constexpr int output_state[] = {0, 1, 2, 8};
  static constexpr int output_is_angle[] = {0, 0, 0, 1};

  vehicles::QuadrotorModel model;
  nrtrack_vehicle_info info{9, 4, 4, state_names, state_names, input_names, input_names,
                            output_state, output_is_angle, nullptr, "quadrotor"};

  nrtrack_vehicle_model handle() {
    return {&info, sdk::VehicleAdapter<vehicles::QuadrotorModel>::vtable(), &model};
  }
  sdk::Vehicle vehicle() { return sdk::Vehicle(handle()); }
};

}  // namespace nrtrack::fbl::testing
