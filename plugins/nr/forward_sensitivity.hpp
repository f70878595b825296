// SPDX-License-Identifier: BSD-3-Clause
// forward_sensitivity.hpp — the exact predictor: the lookahead integration and its derivatives in
// one forward-mode sweep (the C core's steps 1-2, core/nr_core.c predict, for C++ callers).
//
// The integrator carries, next to the state x, one tangent per input direction (seeded with
// dx = 0, du = e_j) and, with RateTerm::kSensitivity, one along the state's current motion
// (dx = f(x0, u), du = 0). Every Euler or RK4 stage evaluates the vehicle's jvp once with all
// tangents, so J is the exact derivative of the discrete integrator, not of the ODE: no
// step-size or finite-difference error. RateTerm::kEndState needs no extra tangent (see
// prediction.hpp): for the blimp that makes every evaluation Dual<4>, one vector register.
#pragma once

#include "prediction.hpp"

#include <nrtrack/sdk/controller.hpp>

#include <memory>

namespace nrtrack::nr {

// Requires nx <= kMaxStates, nu and ny <= kMaxChannels (throws std::invalid_argument).
std::unique_ptr<Predictor> make_forward_sensitivity(const sdk::Vehicle& vehicle,
                                                    const Horizon& horizon, RateTerm rate);

}  // namespace nrtrack::nr
