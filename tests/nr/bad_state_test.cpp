// SPDX-License-Identifier: BSD-3-Clause
// A measurement with a NaN or an infinity is refused before anything changes: step throws (the
// plugin boundary turns that into a failed step with its message), the held input and the
// counters stay as they were, and the next good measurement is served normally.
#include "in_process_vehicle.hpp"
#include "nr_controller.hpp"
#include "paper_configs.hpp"
#include "test_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace nrtrack::nr {
namespace {

TEST(NrBadState, NonFiniteMeasurementIsRefusedAndChangesNothing) {
  testing::Quadrotor quad;
  NrController controller(testing::quadrotor_paper_config(), quad.vehicle());
  testing::TestReference ref(4, testing::fixed_point(0.5, 0, -1.2, 0.3));
  const std::vector<double> good = {0, 0, -1, 0, 0, 0, 0, 0, 0};
  const double u0[4] = {14.709, 0, 0, 0};
  controller.reset(0.0, good.data(), u0);
  double u[4];
  controller.step(0.0, good.data(), sdk::Reference(ref.c()), u);
  const ChannelVector held = controller.held_input();

  const double inf = std::numeric_limits<double>::infinity();
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), inf, -inf}) {
    std::vector<double> x = good;
    x[4] = bad;  // vy
    try {
      controller.step(0.01, x.data(), sdk::Reference(ref.c()), u);
      ADD_FAILURE() << "a state with " << bad << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("measured state is not finite (vy"), std::string::npos)
          << e.what();
    }
    EXPECT_EQ(controller.held_input(), held);
  }
  nrtrack_counter counters[3];
  ASSERT_EQ(controller.counters(counters, 3), 4);
  EXPECT_EQ(counters[0].value, 1.0);  // ticks: only the good step

  controller.step(0.01, good.data(), sdk::Reference(ref.c()), u);
  for (double v : u) EXPECT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace nrtrack::nr
