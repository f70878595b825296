// SPDX-License-Identifier: BSD-3-Clause
// vehicle_structure.hpp — what fbl needs to know about a vehicle, found and checked once.
//
// Feedback linearisation of sigma = C x needs: as many inputs as outputs, every output of
// relative degree 2 (its row of f does not depend on u, and its second derivative does, through
// an invertible B), and f affine in u so sigma-double-dot = A(x) + B(x) u holds exactly. The
// barriers need the roll and pitch states (named "phi" and "theta") to be of relative degree 2
// too. Any vehicle with that structure works; the plugin advertises only the blimp.
#pragma once

#include "fbl_config.hpp"

#include <nrtrack/sdk/controller.hpp>

#include <array>

namespace nrtrack::fbl {

struct VehicleStructure {
  int nx = 0;
  std::array<int, kOutputs> output_state{};
  std::array<bool, kOutputs> output_is_angle{};
  int roll_state = -1;   // index of "phi", -1 if the vehicle has none
  int pitch_state = -1;  // index of "theta"
};

// Throws std::invalid_argument with a message saying which requirement fails and why (e.g. the
// quadrotor: its yaw rate depends on the body-rate input directly, relative degree 1).
VehicleStructure inspect_vehicle(const sdk::Vehicle& vehicle, bool need_attitude_states);

}  // namespace nrtrack::fbl
