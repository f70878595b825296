// quadrotor_plugin.cpp — exports QuadrotorModel as the `quadrotor` vehicle plugin.
#include "quadrotor_model.hpp"

#include <nrtrack/sdk/vehicle.hpp>

namespace {

using nrtrack::vehicles::QuadrotorModel;
using nrtrack::vehicles::QuadrotorParams;

const double kMass[] = {1.5};
const double kG[] = {9.806};

const nrtrack_param_spec kParams[] = {
    {"mass", NRTRACK_PARAM_REAL, 1, kMass, 1, 1e-3, 1e3, nullptr, "kg",
     "vehicle mass (1.5 SITL iris, 1.75 Holybro X500 V2)"},
    {"g", NRTRACK_PARAM_REAL, 1, kG, 1, 0.0, 100.0, nullptr, "m/s^2", "gravity"},
};

const char* const kStateNames[] = {"px", "py", "pz", "vx", "vy", "vz", "phi", "theta", "psi"};
const char* const kStateUnits[] = {"m", "m", "m", "m/s", "m/s", "m/s", "rad", "rad", "rad"};
const char* const kInputNames[] = {"thrust", "p", "q", "r"};
const char* const kInputUnits[] = {"N", "rad/s", "rad/s", "rad/s"};
const int kOutputState[] = {0, 1, 2, 8};
const int kOutputIsAngle[] = {0, 0, 0, 1};
// theta near 90 deg makes W(phi, theta) singular; anything past these is divergence.
const double kStateLimit[] = {1e4, 1e4, 1e4, 100, 100, 100, 3.2, 1.55, 0};

const nrtrack_vehicle_info kInfo = {9,           4,           4,           kStateNames,
                                    kStateUnits, kInputNames, kInputUnits, kOutputState,
                                    kOutputIsAngle, kStateLimit, "quadrotor"};

struct QuadrotorPlugin : QuadrotorModel {
  explicit QuadrotorPlugin(const nrtrack::sdk::Params& p)
      : QuadrotorModel(QuadrotorParams{p.real("mass"), p.real("g")}) {}
};

}  // namespace

NRTRACK_VEHICLE_PLUGIN(QuadrotorPlugin, "quadrotor", "1.0.0",
                       "quadrotor, 9 states [p v Theta], inputs [thrust p q r] "
                       "(body-rate kinematics W(phi, theta))",
                       kInfo, kParams)
