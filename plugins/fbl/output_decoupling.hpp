// SPDX-License-Identifier: BSD-3-Clause
// output_decoupling.hpp — sigma-double-dot = A(x) + B(x) u for outputs of relative degree 2.
//
// sigma = C x, and the output rows of f do not depend on u, so sigma-dot = C f0(x) and
//   sigma-double-dot = C (df/dx) x' = C (df/dx) f0  +  C (df/dx) G u  =:  A + B u.
// Both come from the model's exact (AD) Jacobian: no hand-derived second copy of the dynamics,
// and the Euler rates are the model's own (the original read phi-dot from psi-dot,
// docs/original-code.md#fbl-decoupling).
#pragma once

#include "fbl_config.hpp"
#include "model_derivatives.hpp"

#include <Eigen/Core>

#include <array>

namespace nrtrack::fbl {

struct OutputDecoupling {
  Eigen::Vector4d sigma;      // C x
  Eigen::Vector4d sigma_dot;  // C f0(x)
  Eigen::Vector4d a;          // C (df/dx) f0
  Eigen::Matrix4d b;          // C (df/dx) G
};

void decouple_outputs(const ModelDerivatives& m, const std::array<int, kOutputs>& output_state,
                      OutputDecoupling& out);

}  // namespace nrtrack::fbl
