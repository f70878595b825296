// SPDX-License-Identifier: BSD-3-Clause
// #21.11: the command stays inside its bounds. A huge reference error, a side-on attitude or a
// NaN reference do not give the vehicle an absurd command: every command is clamped into the
// limits by default (counted as "clamped", still a success), a non-finite reference is its own
// refusal, a non-finite initial input is refused at reset, and input_clamp: false keeps the
// paper's unclamped flow.
#include "in_process_vehicle.hpp"
#include "nr_controller.hpp"
#include "paper_configs.hpp"
#include "test_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace nrtrack::nr {
namespace {

const std::vector<double> kLevel(9, 0.0);
const double kHover[4] = {14.709, 0, 0, 0};

// One step of the paper's quadrotor controller from state x toward the fixed reference r.
struct OneStep {
  std::vector<double> u = std::vector<double>(4);
  double clamped = 0;
};

OneStep step_towards(const NrConfig& config, const std::vector<double>& x, double rx, double ry, double rz) {
  testing::Quadrotor quad;
  NrController controller(config, quad.vehicle());
  testing::TestReference ref(4, testing::fixed_point(rx, ry, rz, 0));
  controller.reset(0.0, x.data(), kHover);
  OneStep out;
  controller.step(0.0, x.data(), sdk::Reference(ref.c()), out.u.data());
  nrtrack_counter counters[4];
  EXPECT_EQ(controller.counters(counters, 4), 4);
  EXPECT_STREQ(counters[3].name, "clamped");
  out.clamped = counters[3].value;
  return out;
}

void expect_within_the_barriers_bounds(const std::vector<double>& u) {
  const NrConfig c = testing::quadrotor_paper_config();
  for (int j = 0; j < 4; ++j) {
    EXPECT_GE(u[j], c.cbf_lower[j]) << "input " << j;
    EXPECT_LE(u[j], c.cbf_upper[j]) << "input " << j;
  }
}

TEST(NrCommandLimits, AHugeReferenceErrorGivesACommandWithinTheLimits) {
  const NrConfig config = testing::quadrotor_paper_config();  // input_clamp: true, the default
  const OneStep up = step_towards(config, kLevel, 0, 0, 100);  // issue #21: thrust -92.4 N
  expect_within_the_barriers_bounds(up.u);
  EXPECT_EQ(up.clamped, 1.0);
  const OneStep far = step_towards(config, kLevel, 1e30, 0, 0);  // issue #21: q = -5.5e29
  expect_within_the_barriers_bounds(far.u);
  EXPECT_EQ(far.clamped, 1.0);
  std::vector<double> side_on = kLevel;
  side_on[6] = M_PI / 2;  // phi: issue #21: p = -1.5 rad/s in one tick
  const OneStep side = step_towards(config, side_on, 0.5, 0, 0);
  expect_within_the_barriers_bounds(side.u);
  // A small error from hover needs no clamp.
  const OneStep near = step_towards(config, kLevel, 0.01, 0, 0);
  EXPECT_EQ(near.clamped, 0.0);
}

TEST(NrCommandLimits, InputClampFalseKeepsThePapersUnclampedFlow) {
  NrConfig config = testing::quadrotor_paper_config();
  config.input_clamp = false;
  const OneStep up = step_towards(config, kLevel, 0, 0, 100);
  EXPECT_LT(up.u[0], config.cbf_lower[0]);  // the paper's flow asks for a negative thrust here
  EXPECT_EQ(up.clamped, 0.0);
}

TEST(NrCommandLimits, ANonFiniteReferenceIsRefusedAndChangesNothing) {
  testing::Quadrotor quad;
  NrController controller(testing::quadrotor_paper_config(), quad.vehicle());
  testing::TestReference ref(4, [](double, double* r, double* rdot) {
    for (int i = 0; i < 4; ++i) r[i] = i == 1 ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    if (rdot)
      for (int i = 0; i < 4; ++i) rdot[i] = 0.0;
  });
  controller.reset(0.0, kLevel.data(), kHover);
  const ChannelVector held = controller.held_input();
  double u[4];
  try {
    controller.step(0.0, kLevel.data(), sdk::Reference(ref.c()), u);
    ADD_FAILURE() << "a NaN reference was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the reference at the lookahead time is not finite (r[1] = nan"),
              std::string::npos) << e.what();
  }
  EXPECT_EQ(controller.held_input(), held);
}

TEST(NrCommandLimits, ANonFiniteInitialInputIsRefusedAtReset) {
  testing::Quadrotor quad;
  NrController controller(testing::quadrotor_paper_config(), quad.vehicle());
  const double bad[4] = {14.709, std::numeric_limits<double>::quiet_NaN(), 0, 0};
  try {
    controller.reset(0.0, kLevel.data(), bad);
    ADD_FAILURE() << "a NaN u0 was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the initial input is not finite (p = nan)"), std::string::npos)
        << e.what();
  }
  // Out of the limits it is kept, as the blimp original's initial fz = -1.4709 N is: the first
  // command is clamped, not the start.
  const double high[4] = {100, 0, 0, 0};
  controller.reset(0.0, kLevel.data(), high);
  EXPECT_EQ(controller.held_input()(0), 100.0);
}

}  // namespace
}  // namespace nrtrack::nr
