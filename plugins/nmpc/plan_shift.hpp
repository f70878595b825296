// SPDX-License-Identifier: BSD-3-Clause
// plan_shift.hpp — the warm start: last tick's input plan moved forward by the time that passed.
#pragma once

namespace nrtrack::nmpc {

// out[i] = the plan `prev` (n nodes of nu inputs, node spacing h) read at node i + shift, where
// shift = elapsed / h. Between nodes the two neighbours are blended linearly, which reduces to
// the plain one-node shift when the control period equals h, and keeps the warm start moving
// smoothly when it does not (quadrotor: 0.01 s ticks on 0.15 s nodes). Past the end the last
// node is held. out must not alias prev.
void shift_plan(const double* prev, int n, int nu, double elapsed_s, double h, double* out);

}  // namespace nrtrack::nmpc
