// SPDX-License-Identifier: BSD-3-Clause
// local_loop.hpp — a minimal closed loop for the fbl tests and benchmark: the blimp integrated by
// RK4 at a fine step, the controller sampled at its own period with zero-order hold. Stands in
// for libs/sim (same defaults: 1 ms plant step, start at rest on r(0)) without the plugin loader.
#pragma once

#include "fbl_controller.hpp"
#include "paper_trajectories.hpp"

#include "blimp_model.hpp"

#include <array>
#include <vector>

namespace nrtrack::fbl::testing {

using BlimpState = std::array<double, 12>;
using BlimpInput = std::array<double, 4>;

struct LoopOptions {
  double plant_step_s = 1e-3;
  double duration_s = -1.0;  // < 0: the trajectory's duration
  std::array<double, 4> initial_offset{};  // added to [x y z psi] of the rest state on r(0)
};

struct LoopResult {
  std::vector<double> t;               // controller ticks
  std::vector<BlimpState> x;           // state at each tick
  std::vector<BlimpInput> u;           // command computed at each tick
  std::vector<std::array<double, 4>> r, rdot;  // reference at each tick
  double rmse = 0.0;                   // the paper's 4-D RMSE over all ticks (yaw unwrapped)
  double max_abs_roll = 0.0, max_abs_pitch = 0.0;
  bool diverged = false;               // non-finite state or |theta| past 1.55 rad
};

LoopResult run_local_loop(FblController& controller, const vehicles::BlimpModel& plant,
                          const PaperTrajectory& reference, const LoopOptions& options = {});

}  // namespace nrtrack::fbl::testing
