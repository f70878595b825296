// SPDX-License-Identifier: BSD-3-Clause
// point_mass_plugin.cpp — the smallest useful vehicle: a damped point mass with a heading,
// commanded by accelerations and a yaw rate. A template for adding your own vehicle.
#include <nrtrack/sdk/vehicle.hpp>

namespace {

struct PointMass {
  static constexpr int nx = 7, nu = 4, ny = 4;  // [x y z yaw vx vy vz], [ax ay az yaw_rate]
  double drag;
  explicit PointMass(const nrtrack::sdk::Params& p) : drag(p.real("drag")) {}

  // The one model: simulation, exact Jacobians and generated C all come from this f.
  // `force_world` (N, world frame) is wind, or null; on a unit mass it is an acceleration.
  template <class S>
  void f(const S* x, const S* u, S* xdot, const double* force_world = nullptr) const {
    xdot[0] = x[4];
    xdot[1] = x[5];
    xdot[2] = x[6];
    xdot[3] = u[3];
    for (int i = 0; i < 3; ++i) xdot[4 + i] = u[i] - drag * x[4 + i];
    if (force_world)
      for (int i = 0; i < 3; ++i) xdot[4 + i] += force_world[i];
  }
  void equilibrium(const double* y, double* x, double* u) const {
    for (int i = 0; i < nx; ++i) x[i] = i < 4 ? y[i] : 0.0;
    for (int i = 0; i < nu; ++i) u[i] = 0.0;
  }
};

const double kDrag[] = {0.5};
const nrtrack_param_spec kParams[] = {
    {"drag", NRTRACK_PARAM_REAL, 1, kDrag, 1, 0.0, 100.0, nullptr, "1/s", "linear drag rate"}};
const char* const kStates[] = {"x", "y", "z", "yaw", "vx", "vy", "vz"};
const char* const kStateUnits[] = {"m", "m", "m", "rad", "m/s", "m/s", "m/s"};
const char* const kInputs[] = {"ax", "ay", "az", "yaw_rate"};
const char* const kInputUnits[] = {"m/s^2", "m/s^2", "m/s^2", "rad/s"};
const int kOutputs[] = {0, 1, 2, 3};
const int kAngles[] = {0, 0, 0, 1};
const double kLimits[] = {1e4, 1e4, 1e4, 0, 100, 100, 100};
// Sizes from the model; each table's length is checked against them when this compiles.
constexpr nrtrack_vehicle_info kInfo = nrtrack::sdk::vehicle_info<PointMass>(
    kStates, kStateUnits, kInputs, kInputUnits, kOutputs, kAngles, kLimits, "quadrotor");

}  // namespace

NRTRACK_VEHICLE_PLUGIN(PointMass, "point_mass", "0.1.0",
                       "damped point mass with heading (out-of-tree example)", kInfo, kParams)
