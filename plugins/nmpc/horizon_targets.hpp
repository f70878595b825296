// SPDX-License-Identifier: BSD-3-Clause
// horizon_targets.hpp — what each shooting node is compared with: r, rdot, the equilibrium
// state x_eq(r) and the input reference, sampled from the trajectory once per solve.
#pragma once

#include "nmpc_config.hpp"

#include <nrtrack/sdk/controller.hpp>

#include <vector>

namespace nrtrack::nmpc {

class HorizonTargets {
 public:
  // Sizes every buffer for N + 1 nodes; nothing allocates afterwards.
  HorizonTargets(const NmpcConfig& config, const sdk::Vehicle& vehicle);

  // Samples node i = 0..N at the configured times after t. Returns false when the reference
  // refuses a time or returns a non-finite value (the targets are then unusable).
  bool sample(const sdk::Reference& reference, double t);

  // Node time of node i relative to the solve time (for tests and the docs' table).
  double node_offset(int i) const;

  const double* r(int i) const { return &r_[i * ny_]; }
  const double* rdot(int i) const { return &rdot_[i * ny_]; }
  const double* x_ref(int i) const { return &x_ref_[i * nx_]; }
  const double* u_ref(int i) const { return &u_ref_[i * nu_]; }

  // Direct write access for tests that pose a problem without a trajectory.
  double* mutable_r(int i) { return &r_[i * ny_]; }
  double* mutable_rdot(int i) { return &rdot_[i * ny_]; }
  double* mutable_x_ref(int i) { return &x_ref_[i * nx_]; }
  double* mutable_u_ref(int i) { return &u_ref_[i * nu_]; }

 private:
  const NmpcConfig& config_;
  const sdk::Vehicle& vehicle_;
  int nx_, nu_, ny_, n_;
  std::vector<double> r_, rdot_, x_ref_, u_ref_;  // (N+1) rows each; u_ref's last row unused
  std::vector<double> u_scratch_;
};

}  // namespace nrtrack::nmpc
