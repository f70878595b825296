// SPDX-License-Identifier: BSD-3-Clause
// step_allocation_test.cpp — step() must not allocate (the ABI's rule for a control tick):
// counts operator new calls around steps, with the barriers binding and the QP relaxing.
#include "allocation_counter.hpp"
#include "fbl_controller.hpp"
#include "in_process_vehicles.hpp"
#include "paper_trajectories.hpp"

#include <gtest/gtest.h>

namespace nrtrack::fbl {
namespace {

TEST(FblStep, DoesNotAllocate) {
  testing::BlimpVehicle blimp;
  FblConfig c;
  c.roll_limit = c.pitch_limit = 0.03;
  c.input_box = true;
  FblController ctrl(c, blimp.vehicle());
  testing::PaperTrajectory traj("fig8_horz", {0.8, 0.0, -1.3});
  const nrtrack_reference ref = traj.as_reference();
  double x[12] = {0.05, -0.04, 0.02, 0.3, -0.2, 0.1, 0.3, 0.2, -1.0, 0.029, -0.029, 0.4};
  double u[4] = {0, 0, 0, 0};
  ctrl.reset(0.0, x, u);
  allocation_counter::Window window;
  for (int k = 0; k < 200; ++k) {
    x[9] = (k % 2 ? 1 : -1) * 0.0299;  // near the roll limit, rolling outwards
    ctrl.step(0.025 * k, x, sdk::Reference(ref), u);
  }
  EXPECT_EQ(window.close(), 0);
  nrtrack_counter counters[4];
  ctrl.counters(counters, 4);
  EXPECT_GT(counters[0].value, 0);  // the barrier QP was exercised
}

}  // namespace
}  // namespace nrtrack::fbl
