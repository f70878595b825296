// SPDX-License-Identifier: BSD-3-Clause
// A vehicle plugin whose model throws from the one function its `fail` parameter names (f, jvp,
// equilibrium, f_ext or input_limits): the SDK adapter must turn that into a non-zero return
// and the host into an error naming the plugin and the function.
#include <nrtrack/sdk/vehicle.hpp>

#include <stdexcept>
#include <type_traits>

namespace {

enum Fail { kNone, kF, kJvp, kEquilibrium, kFExt, kInputLimits };

struct FailingVehicle {
  static constexpr int nx = 4, nu = 4, ny = 4;  // x' = u, the outputs the states
  int fail;
  explicit FailingVehicle(const nrtrack::sdk::Params& p) : fail(p.choice("fail")) {}

  // f<double> is f (f_ext when given a force); f<Dual<K>> is what jvp (and jacobian) evaluate.
  template <class S>
  void f(const S* x, const S* u, S* xdot, const double* force_world = nullptr) const {
    const int throws = !std::is_same_v<S, double> ? kJvp : force_world ? kFExt : kF;
    if (fail == throws) throw std::runtime_error("model f threw");
    for (int i = 0; i < nx; ++i) xdot[i] = u[i] + 0.0 * x[i];
  }
  void equilibrium(const double* y, double* x, double* u) const {
    if (fail == kEquilibrium) throw std::runtime_error("model equilibrium threw");
    for (int i = 0; i < nx; ++i) x[i] = y[i], u[i] = 0.0;
  }
  void input_limits(double* lo, double* hi) const {
    if (fail == kInputLimits) throw std::runtime_error("model input_limits threw");
    for (int i = 0; i < nu; ++i) lo[i] = -1.0, hi[i] = 1.0;
  }
};

const double kNoFailure[] = {kNone};
const nrtrack_param_spec kParams[] = {
    {"fail", NRTRACK_PARAM_CHOICE, 1, kNoFailure, 1, 0, 5,
     "none|f|jvp|equilibrium|f_ext|input_limits", "", "the model function that throws"}};
// The names serve as units and input names too: a double needs no better ones.
const char* const kNames[] = {"a", "b", "c", "d"};
const int kOutputs[] = {0, 1, 2, 3};
const int kAngles[] = {0, 0, 0, 1};
const double kNoLimits[] = {0, 0, 0, 0};
constexpr nrtrack_vehicle_info kInfo = nrtrack::sdk::vehicle_info<FailingVehicle>(
    kNames, kNames, kNames, kNames, kOutputs, kAngles, kNoLimits, "quadrotor");

}  // namespace

NRTRACK_VEHICLE_PLUGIN(FailingVehicle, "failing_vehicle", "0.0.1",
                       "test double: the model function named by `fail` throws", kInfo, kParams)
