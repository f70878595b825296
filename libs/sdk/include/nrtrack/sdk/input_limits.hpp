// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sdk/input_limits.hpp — a vehicle's actuator limits read from its `input_lower` and
// `input_upper` parameters. A vehicle plugin that derives from it saturates in simulation
// (nrtrack_vehicle_vtable::input_limits), whatever a controller commands.
#pragma once

#include <nrtrack/sdk/params.hpp>

#include <array>
#include <string>

namespace nrtrack::sdk {

template <int NU>
class InputLimits {
 public:
  explicit InputLimits(const Params& p)
      : lower_(p.array<NU>("input_lower")), upper_(p.array<NU>("input_upper")) {
    for (int i = 0; i < NU; ++i)
      if (!(lower_[i] <= upper_[i]))
        throw ParamError("input_lower", "input " + std::to_string(i + 1) +
                                            ": lower limit above the upper one in input_upper");
  }
  void input_limits(double* lo, double* hi) const {
    for (int i = 0; i < NU; ++i) lo[i] = lower_[i], hi[i] = upper_[i];
  }

 private:
  std::array<double, NU> lower_, upper_;
};

}  // namespace nrtrack::sdk
