// SPDX-License-Identifier: BSD-3-Clause
// output_decoupling.cpp — A and B of the decoupled outputs from one model Jacobian.
#include "output_decoupling.hpp"

namespace nrtrack::fbl {

void decouple_outputs(const ModelDerivatives& m, const std::array<int, kOutputs>& output_state,
                      OutputDecoupling& out) {
  for (int i = 0; i < kOutputs; ++i) {
    const int row = output_state[i];
    out.sigma[i] = m.x[row];
    out.sigma_dot[i] = m.f0[row];
    out.a[i] = m.row_along(row, m.f0);
    for (int k = 0; k < kOutputs; ++k) out.b(i, k) = m.row_along(row, m.g + k * m.nx);
  }
}

}  // namespace nrtrack::fbl
