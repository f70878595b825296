// SPDX-License-Identifier: BSD-3-Clause
// reference_adapter.cpp — a Trajectory seen through the C ABI's nrtrack_reference.
#include <nrtrack/sim/simulator.hpp>

namespace nrtrack::sim {

static_assert(trajectory::kOutputs == NRTRACK_NY,
              "a trajectory's outputs are the ABI's tracked outputs (x, y, z, yaw)");

namespace {
int sample_trajectory(void* ctx, double t, double* r, double* rdot, double* rddot) {
  static_cast<const trajectory::Trajectory*>(ctx)->sample(t, r, rdot, rddot);
  return 0;
}
}  // namespace

nrtrack_reference as_reference(const trajectory::Trajectory& trajectory) {
  return {const_cast<trajectory::Trajectory*>(&trajectory), trajectory::kOutputs,
          &sample_trajectory};
}

}  // namespace nrtrack::sim
