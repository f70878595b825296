// SPDX-License-Identifier: BSD-3-Clause
// Must not compile: a vehicle description whose sizes disagree with its model. CMake compiles it
// once per case (-DCASE=n) and expects the SDK's static_assert message (tests/plugin_loader).
#include <nrtrack/sdk/vehicle.hpp>

namespace {

struct ThreeStates {
  static constexpr int nx = 3, nu = 4, ny = 4;
  explicit ThreeStates(const nrtrack::sdk::Params&) {}
  template <class S>
  void f(const S*, const S*, S* xdot) const {
    for (int i = 0; i < nx; ++i) xdot[i] = S(0.0);
  }
  void equilibrium(const double*, double*, double*) const {}
};

const nrtrack_param_spec kParams[] = {
    {"unused", NRTRACK_PARAM_REAL, 1, nullptr, 0, 0, 1, nullptr, "", "unused"}};
const char* const kNames[] = {"a", "b", "c", "d"};
const int kOutputs[] = {0, 1, 2, 2};
const int kAngles[] = {0, 0, 0, 0};
const double kLimits[] = {0, 0, 0};

#if CASE == 1
// Four state names for three states: vehicle_info refuses the table.
constexpr nrtrack_vehicle_info kInfo = nrtrack::sdk::vehicle_info<ThreeStates>(
    kNames, kNames, kNames, kNames, kOutputs, kAngles, kLimits, "quadrotor");
#else
// Sizes restated by hand, and wrong: the plugin macro refuses them.
constexpr nrtrack_vehicle_info kInfo = {4,        4,       4,       kNames, kNames,     kNames,
                                        kNames,   kOutputs, kAngles, kLimits, "quadrotor"};
#endif

}  // namespace

NRTRACK_VEHICLE_PLUGIN(ThreeStates, "three_states", "0.0.1", "", kInfo, kParams)
