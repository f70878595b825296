// SPDX-License-Identifier: BSD-3-Clause
// first_order_plugin.cpp — four independent first-order lags x_i' = -a x_i + b u_i, the outputs
// the states: a plant whose NR closed loop is linear, so its alpha-stability limit is analytic
// (tune_test.cpp computes it from the eigenvalues of the one-tick map).
#include <nrtrack/sdk/vehicle.hpp>

namespace {

struct FirstOrder {
  static constexpr int nx = 4, nu = 4, ny = 4;
  double a, b;
  explicit FirstOrder(const nrtrack::sdk::Params& p) : a(p.real("a")), b(p.real("b")) {}

  template <class S>
  void f(const S* x, const S* u, S* xdot) const {
    for (int i = 0; i < 4; ++i) xdot[i] = -a * x[i] + b * u[i];
  }
  void equilibrium(const double* y, double* x, double* u) const {
    for (int i = 0; i < 4; ++i) x[i] = y[i], u[i] = a * y[i] / b;
  }
};

const double kA[] = {1.0}, kB[] = {1.0};
const nrtrack_param_spec kParams[] = {
    {"a", NRTRACK_PARAM_REAL, 1, kA, 1, 0.0, 100.0, nullptr, "1/s", "decay rate"},
    {"b", NRTRACK_PARAM_REAL, 1, kB, 1, 1e-3, 100.0, nullptr, "1/s", "input gain"}};
const char* const kStates[] = {"x", "y", "z", "w"};
const char* const kUnits[] = {"m", "m", "m", "m"};
const char* const kInputs[] = {"ux", "uy", "uz", "uw"};
const int kOutputs[] = {0, 1, 2, 3};
const int kAngles[] = {0, 0, 0, 0};
const double kLimits[] = {100, 100, 100, 100};
constexpr nrtrack_vehicle_info kInfo = nrtrack::sdk::vehicle_info<FirstOrder>(
    kStates, kUnits, kInputs, kUnits, kOutputs, kAngles, kLimits, "quadrotor");

}  // namespace

NRTRACK_VEHICLE_PLUGIN(FirstOrder, "first_order", "0.1.0",
                       "four first-order lags (test plant with an analytic NR stability limit)",
                       kInfo, kParams)
