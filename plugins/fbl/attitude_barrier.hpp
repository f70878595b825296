// SPDX-License-Identifier: BSD-3-Clause
// attitude_barrier.hpp — the high-order CBF that keeps one angle state (roll or pitch) within
// |angle| <= limit (docs/original-code.md#fbl-barriers), as one linear QP row in the input.
//
//   h    = (limit^2 - a^2) / 2                 a = x[state], a-dot = f0[state] (model rate)
//   psi1 = h-dot + g h = -a f0[state] + g h
//   grad psi1 = -a (d f0[state]/dx) - (f0[state] + g a) e_state
//   L_f psi1 = grad psi1 . f0,   L_g psi1 = grad psi1 . G
//   row:  L_g psi1 . u >= -g psi1 - L_f psi1     (psi1-dot + g psi1 >= 0)
// The angle rate comes from the model, so roll uses phi-dot, not psi-dot (the original's bug,
// docs/original-code.md#fbl-decoupling), and L_f psi1 is a real Lie derivative (the original's roll row used psi1 itself,
// docs/original-code.md#fbl-roll-term).
#pragma once

#include "model_derivatives.hpp"

#include <Eigen/Core>

namespace nrtrack::fbl {

struct BarrierRow {
  Eigen::Vector4d lg;  // L_g psi1
  double lf = 0.0;     // L_f psi1 (or the original's psi1, see below)
  double h = 0.0;
  double psi1 = 0.0;
  double rhs = 0.0;    // the row reads lg . u >= rhs
};

// `paper_lf` reproduces the original's roll term L_f psi1 := psi1 (for comparisons only).
void attitude_barrier_row(const ModelDerivatives& m, int state, double limit, double gamma,
                          bool paper_lf, BarrierRow& row);

}  // namespace nrtrack::fbl
