// SPDX-License-Identifier: BSD-3-Clause
// quadrotor_plugin.cpp — exports QuadrotorModel as the `quadrotor` vehicle plugin.
#include "quadrotor_model.hpp"

#include <nrtrack/sdk/input_lag.hpp>
#include <nrtrack/sdk/input_limits.hpp>
#include <nrtrack/sdk/param_table.hpp>
#include <nrtrack/sdk/vehicle.hpp>

namespace {

using nrtrack::vehicles::QuadrotorModel;
using nrtrack::vehicles::QuadrotorParams;

// Thrust 0..27 N (the thrust that PX4's normalised command maps to, as both paper controllers
// use it) and the body rates PX4 accepts by default (MC_ROLLRATE_MAX, MC_PITCHRATE_MAX 220 deg/s,
// MC_YAWRATE_MAX 200 deg/s).
const double kInputLower[] = {0.0, -3.8397, -3.8397, -3.4907};
const double kInputUpper[] = {27.0, 3.8397, 3.8397, 3.4907};
// No actuator lag by default: the commands act at once (the paper's model, eq. (23)).
const double kNoLag[] = {0.0, 0.0, 0.0, 0.0};

// Each key bound to its QuadrotorParams member; the defaults are its initializers
// (quadrotor_model.hpp), their only copy. configs/vehicles/quadrotor.yaml writes them out and
// tests/vehicles checks that it agrees. input_lower and input_upper are read by sdk::InputLimits,
// input_lag by sdk::InputLag.
// clang-format off
const nrtrack::sdk::ParamTable kParams{{
    nrtrack::sdk::field(&QuadrotorParams::mass, "mass", 1e-3, 1e3, "kg",
                        "vehicle mass (1.5 SITL iris, 1.75 Holybro X500 V2)"),
    nrtrack::sdk::field(&QuadrotorParams::g, "g", 0.0, 100.0, "m/s^2", "gravity"),
    nrtrack::sdk::unbound<QuadrotorParams>(
        {"input_lower", NRTRACK_PARAM_REAL, 4, kInputLower, 4, -1e4, 1e4, nullptr, "N, rad/s",
         "actuator limits [thrust p q r]: the simulated quadrotor saturates every command here"}),
    nrtrack::sdk::unbound<QuadrotorParams>(
        {"input_upper", NRTRACK_PARAM_REAL, 4, kInputUpper, 4, -1e4, 1e4, nullptr, "N, rad/s",
         "actuator limits [thrust p q r]: the simulated quadrotor saturates every command here"}),
    nrtrack::sdk::unbound<QuadrotorParams>(
        {"input_lag", NRTRACK_PARAM_REAL, 4, kNoLag, 4, 0.0, 10.0, nullptr, "s",
         "plant only: first-order lag of each input [thrust p q r] between the command and the rigid body "
         "(the motors, PX4's rate loop); the controllers' model does not see it"}),
}};
// clang-format on

const char* const kStateNames[] = {"px", "py", "pz", "vx", "vy", "vz", "phi", "theta", "psi"};
const char* const kStateUnits[] = {"m", "m", "m", "m/s", "m/s", "m/s", "rad", "rad", "rad"};
const char* const kInputNames[] = {"thrust", "p", "q", "r"};
const char* const kInputUnits[] = {"N", "rad/s", "rad/s", "rad/s"};
const int kOutputState[] = {0, 1, 2, 8};
const int kOutputIsAngle[] = {0, 0, 0, 1};
// theta near 90 deg makes W(phi, theta) singular; anything past these is divergence.
const double kStateLimit[] = {1e4, 1e4, 1e4, 100, 100, 100, 3.2, 1.55, 0};

constexpr nrtrack_vehicle_info kInfo = nrtrack::sdk::vehicle_info<QuadrotorModel>(
    kStateNames, kStateUnits, kInputNames, kInputUnits, kOutputState, kOutputIsAngle, kStateLimit,
    "quadrotor");

struct QuadrotorPlugin : QuadrotorModel, nrtrack::sdk::InputLimits<4>, nrtrack::sdk::InputLag<4> {
  explicit QuadrotorPlugin(const nrtrack::sdk::Params& p)
      : QuadrotorModel(kParams.read(p)), InputLimits(p), InputLag(p) {}
};

}  // namespace

NRTRACK_VEHICLE_PLUGIN(QuadrotorPlugin, "quadrotor", "1.0.0",
                       "quadrotor, 9 states [p v Theta], inputs [thrust p q r] "
                       "(body-rate kinematics W(phi, theta))",
                       kInfo, kParams.specs())
