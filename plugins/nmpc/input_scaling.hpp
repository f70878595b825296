// SPDX-License-Identifier: BSD-3-Clause
// input_scaling.hpp — the affine map U = center + scale * z between the inputs and NLopt's
// decision variables, chosen so the optimiser sees a well-conditioned problem.
//
// Single shooting is badly scaled by nature: an early input moves every later node, the last
// input only the terminal one, so the Hessian's diagonal spans orders of magnitude along the
// horizon (the quadrotor's pitch rate at node 0 moves x over 3 s, ~ g t^3 / 6; at node 19 over
// 0.15 s), and across inputs (the blimp's torque box is 400 times narrower than its fz box).
// Quasi-Newton methods start every solve from an identity Hessian, so they spend most of their
// evaluations learning that diagonal. Here it is computed once, at construction, from the
// Gauss-Newton Hessian of the cost linearised at the vehicle's equilibrium: scale = 1/sqrt(H_ii),
// so that H in z has a unit diagonal. A diagonal map keeps NLopt's box bounds a box.
#pragma once

#include "nmpc_config.hpp"

#include <nrtrack/sdk/controller.hpp>

#include <vector>

namespace nrtrack::nmpc {

struct InputScaling {
  std::vector<double> center, scale;  // N * nu each, node-major like U
};

// The map described above; inputs with no cost curvature at all fall back to their box half
// width (or 1 when unbounded). Centers are the box centres (0 where unbounded).
InputScaling curvature_scaling(const NmpcConfig& config, const sdk::Vehicle& vehicle);

}  // namespace nrtrack::nmpc
