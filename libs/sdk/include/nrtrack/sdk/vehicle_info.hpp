// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sdk/vehicle_info.hpp — a vehicle's description (nrtrack_vehicle_info) whose sizes are
// the model's own, with every table's length checked against them at compile time:
//
//   constexpr nrtrack_vehicle_info kInfo = nrtrack::sdk::vehicle_info<Model>(
//       kStateNames, kStateUnits, kInputNames, kInputUnits, kOutputState, kOutputIsAngle,
//       kStateLimit, "quadrotor");
//
// NRTRACK_VEHICLE_PLUGIN checks the sizes of whatever info it is given against the model too.
#pragma once

#include <nrtrack/abi.h>

#include <cstddef>

namespace nrtrack::sdk {

template <class Model, size_t kNames, size_t kStateUnits, size_t kInputs, size_t kInputUnits,
          size_t kOutputs, size_t kAngles, size_t kLimits>
constexpr nrtrack_vehicle_info vehicle_info(const char* const (&state_names)[kNames],
                                            const char* const (&state_units)[kStateUnits],
                                            const char* const (&input_names)[kInputs],
                                            const char* const (&input_units)[kInputUnits],
                                            const int (&output_state)[kOutputs],
                                            const int (&output_is_angle)[kAngles],
                                            const double (&state_limit)[kLimits],
                                            const char* trajectory_set) {
  static_assert(kNames == Model::nx && kStateUnits == Model::nx && kLimits == Model::nx,
                "state_names, state_units and state_limit need Model::nx entries each");
  static_assert(kInputs == Model::nu && kInputUnits == Model::nu,
                "input_names and input_units need Model::nu entries each");
  static_assert(kOutputs == Model::ny && kAngles == Model::ny,
                "output_state and output_is_angle need Model::ny entries each");
  return {Model::nx,   Model::nu,    Model::ny,       state_names, state_units, input_names,
          input_units, output_state, output_is_angle, state_limit, trajectory_set};
}

}  // namespace nrtrack::sdk
