// blimp_plugin.cpp — exports BlimpModel as the `blimp` vehicle plugin: its parameter schema
// (paper values as defaults) and the state/input description.
#include "blimp_model.hpp"

#include <nrtrack/sdk/input_limits.hpp>
#include <nrtrack/sdk/vehicle.hpp>

namespace {

using nrtrack::vehicles::BlimpModel;
using nrtrack::vehicles::BlimpParams;

const double kMass[] = {0.1249};
const double kInertia[] = {0.005821};
const double kAddedMass[] = {0.0466, 0.0466, 0.0545, 0.0, 0.0, 0.0};
const double kDamping[] = {0.0125, 0.0125, 0.0480, 0.000862, 0.000862, 0.000862};
const double kRz[] = {0.05};
const double kLever[] = {0.245};
const double kG[] = {9.8};
const double kYawTorqueGain[] = {1.0};
// The actuators: +-0.035 N surge/sway, +-0.4 N heave (the widest any of the paper's controllers
// was allowed: NR's I-CBF bound), +-0.001 N m yaw (docs/models.md#blimp-actuator-limits-and-the-flown-blimp).
const double kInputLower[] = {-0.035, -0.035, -0.4, -0.001};
const double kInputUpper[] = {0.035, 0.035, 0.4, 0.001};

const nrtrack_param_spec kParams[] = {
    {"m_rb", NRTRACK_PARAM_REAL, 1, kMass, 1, 1e-6, 1e3, nullptr, "kg", "rigid-body mass"},
    {"i_rb", NRTRACK_PARAM_REAL, 1, kInertia, 1, 1e-9, 1e3, nullptr, "kg m^2",
     "rigid-body inertia about the CG (all three axes)"},
    {"added_mass", NRTRACK_PARAM_REAL, 6, kAddedMass, 6, 0.0, 1e3, nullptr, "kg, kg m^2",
     "added mass [x y z] and added inertia [roll pitch yaw]"},
    {"damping", NRTRACK_PARAM_REAL, 6, kDamping, 6, 0.0, 1e3, nullptr, "N s/m, N m s",
     "linear damping [x y z roll pitch yaw]"},
    {"r_z", NRTRACK_PARAM_REAL, 1, kRz, 1, -10.0, 10.0, nullptr, "m",
     "CG below the centre of buoyancy (body +z)"},
    {"thrust_lever", NRTRACK_PARAM_REAL, 1, kLever, 1, -10.0, 10.0, nullptr, "m",
     "moment arm of fx, fy about the CB (the authors use CG->thrust point 0.245)"},
    {"g", NRTRACK_PARAM_REAL, 1, kG, 1, 0.0, 100.0, nullptr, "m/s^2", "gravity"},
    {"yaw_torque_gain", NRTRACK_PARAM_REAL, 1, kYawTorqueGain, 1, 1e-3, 1e3, nullptr, "",
     "yaw torque on the hull per commanded tau_z (1 nominal; 2.90 fitted to the flights, "
     "docs/fidelity.md)"},
    {"input_lower", NRTRACK_PARAM_REAL, 4, kInputLower, 4, -1e4, 1e4, nullptr, "N, N, N, N m",
     "actuator limits: the simulated blimp saturates every command here"},
    {"input_upper", NRTRACK_PARAM_REAL, 4, kInputUpper, 4, -1e4, 1e4, nullptr, "N, N, N, N m",
     "actuator limits: the simulated blimp saturates every command here"},
};

const char* const kStateNames[] = {"vx", "vy", "vz", "wx", "wy", "wz",
                                   "x",  "y",  "z",  "phi", "theta", "psi"};
const char* const kStateUnits[] = {"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s",
                                   "m",   "m",   "m",   "rad",   "rad",   "rad"};
const char* const kInputNames[] = {"fx", "fy", "fz", "tau_z"};
const char* const kInputUnits[] = {"N", "N", "N", "N m"};
const int kOutputState[] = {6, 7, 8, 11};
const int kOutputIsAngle[] = {0, 0, 0, 1};
// |x_i| beyond these is divergence: theta near 90 deg makes the Euler rates singular.
const double kStateLimit[] = {20, 20, 20, 50, 50, 50, 1e4, 1e4, 1e4, 0, 1.55, 0};

const nrtrack_vehicle_info kInfo = {12,           4,           4,         kStateNames,
                                    kStateUnits,  kInputNames, kInputUnits, kOutputState,
                                    kOutputIsAngle, kStateLimit, "blimp"};

struct BlimpPlugin : BlimpModel, nrtrack::sdk::InputLimits<4> {
  explicit BlimpPlugin(const nrtrack::sdk::Params& p) : BlimpModel(from(p)), InputLimits(p) {}
  static BlimpParams from(const nrtrack::sdk::Params& p) {
    BlimpParams b;
    b.m_rb = p.real("m_rb");
    b.i_rb = p.real("i_rb");
    b.added_mass = p.array<6>("added_mass");
    b.damping = p.array<6>("damping");
    b.r_z = p.real("r_z");
    b.thrust_lever = p.real("thrust_lever");
    b.g = p.real("g");
    b.yaw_torque_gain = p.real("yaw_torque_gain");
    return b;
  }
};

}  // namespace

NRTRACK_VEHICLE_PLUGIN(BlimpPlugin, "blimp", "1.0.0",
                       "miniature blimp, 12 states [v w p Theta], inputs [fx fy fz tau_z] "
                       "(Morales-Cuadrado et al.)",
                       kInfo, kParams)
