// SPDX-License-Identifier: BSD-3-Clause
// attitude_barrier.cpp — HOCBF row for one angle state from the model's Jacobian.
#include "attitude_barrier.hpp"

namespace nrtrack::fbl {

void attitude_barrier_row(const ModelDerivatives& m, int state, double limit, double gamma,
                          bool paper_lf, BarrierRow& row) {
  const double a = m.x[state];
  const double rate = m.f0[state];
  row.h = 0.5 * (limit * limit - a * a);
  row.psi1 = -a * rate + gamma * row.h;
  // grad psi1 = -a * (row `state` of df/dx) - c * e_state, with c = rate + gamma a.
  const double c = rate + gamma * a;
  row.lf = paper_lf ? row.psi1 : -a * m.row_along(state, m.f0) - c * rate;
  for (int k = 0; k < 4; ++k) {
    const double* gk = m.g + k * m.nx;
    // G[state] is zero for a relative-degree-2 angle (checked at construction); kept for
    // exactness of grad psi1 . G.
    row.lg[k] = -a * m.row_along(state, gk) - c * gk[state];
  }
  row.rhs = -gamma * row.psi1 - row.lf;
}

}  // namespace nrtrack::fbl
