// SPDX-License-Identifier: BSD-3-Clause
// A controller plugin whose class throws from the one function its `throw_in` parameter names
// (period, input_limits or counters: the ABI functions without an error slot): the SDK adapter
// must answer with its failure value, and the host turn that into an error naming the plugin.
#include <nrtrack/sdk/controller.hpp>

#include <stdexcept>

namespace {

enum Throw { kNone, kPeriod, kInputLimits, kCounters };

class ThrowingController {
 public:
  ThrowingController(const nrtrack::sdk::Params& p, const nrtrack::sdk::Vehicle& v)
      : throw_in_(p.choice("throw_in")), nu_(v.nu()) {}
  double period() const {
    if (throw_in_ == kPeriod) throw std::runtime_error("period threw");
    return 0.1;
  }
  void reset(double, const double*, const double*) {}
  void step(double, const double*, const nrtrack::sdk::Reference&, double* u) {
    for (int i = 0; i < nu_; ++i) u[i] = 0.0;
  }
  void input_limits(double* lo, double* hi) const {
    if (throw_in_ == kInputLimits) throw std::runtime_error("input_limits threw");
    for (int i = 0; i < nu_; ++i) lo[i] = -1.0, hi[i] = 1.0;
  }
  int counters(nrtrack_counter* out, int max) const {
    if (throw_in_ == kCounters) throw std::runtime_error("counters threw");
    if (max > 0) out[0] = {"ticks", 0.0};
    return 1;
  }

 private:
  int throw_in_;
  int nu_;
};

const double kNothing[] = {kNone};
const nrtrack_param_spec kParams[] = {
    {"throw_in", NRTRACK_PARAM_CHOICE, 1, kNothing, 1, 0, 3, "none|period|input_limits|counters",
     "", "the function that throws"}};

}  // namespace

NRTRACK_CONTROLLER_PLUGIN(ThrowingController, "throwing_controller", "0.0.1",
                          "test double: the function named by `throw_in` throws", "*", kParams)
