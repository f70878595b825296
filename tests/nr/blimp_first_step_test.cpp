// SPDX-License-Identifier: BSD-3-Clause
// The original blimp controller's first tick, docs/original-code.md#first-blimp-tick (which matches log1.log row 0).
#include "in_process_vehicle.hpp"
#include "nr_controller.hpp"
#include "paper_configs.hpp"
#include "test_reference.hpp"

#include <gtest/gtest.h>

namespace nrtrack::nr {
namespace {

using testing::Blimp;
using testing::TestReference;

class BlimpFirstStep : public ::testing::Test {
 protected:
  void SetUp() override {
    controller_ = std::make_unique<NrController>(testing::blimp_original_simulator_config(),
                                                 blimp_.vehicle());
    x_[6] = 0.8;
    x_[8] = -1.3;
    controller_->reset(0.0, x_, nullptr);
    controller_->step(0.0, x_, sdk::Reference(reference_.c()), u_);
  }

  Blimp blimp_;
  TestReference reference_{4, testing::circle_horz(0.8, 0.0)};
  std::unique_ptr<NrController> controller_;
  double x_[12] = {};
  double u_[4] = {};
};

TEST_F(BlimpFirstStep, SamplesTheReferenceAtTheTruncatedIndex) {
  // int(1.2 / 0.033) = 36 ticks ahead: 1.188 s, not 1.2 s.
  EXPECT_NEAR(reference_.last_time(), 36 * 0.033, 1e-12);
  double r[4], rdot[4];
  testing::circle_horz(0.8, 0.0)(1.188, r, rdot);
  EXPECT_NEAR(r[0], 0.79110172, 1e-8);
  EXPECT_NEAR(r[1], 0.11898765, 1e-8);
  EXPECT_NEAR(rdot[0], -0.01495243, 1e-8);
  EXPECT_NEAR(rdot[1], 0.09941277, 1e-8);
}

TEST_F(BlimpFirstStep, PredictionSensitivityAndRateTerm) {
  const Prediction& p = controller_->prediction();
  const double y[4] = {0.8, 0.0, -6.6191110, 0.0};
  const double j[4] = {-3.1148048, -3.1148048, 3.6162288, 116.677707};
  const double d[4] = {0.0, 0.0, -8.4156225, 0.0};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(p.y(i), y[i], 1e-6) << i;
    EXPECT_NEAR(p.rate(i), d[i], 1e-6) << i;
    for (int k = 0; k < 4; ++k)
      EXPECT_NEAR(p.J(i, k), i == k ? j[i] : 0.0, 1e-6 * std::abs(j[i])) << i << "," << k;
  }
}

TEST_F(BlimpFirstStep, DirectionBarrierAndCommand) {
  const CoreWork& terms = controller_->terms();
  const double phi[4] = {0.0905064, -1.1779744, 46.452897, 0.0};
  const double v[4] = {-0.0555064, 0.0, 0.0, 0.0};  // only the fx barrier acts
  const double u1[4] = {0.001155, -0.0388732, 0.0620456, 0.0};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(terms.phi[i], phi[i], 1e-6 * std::max(1.0, std::abs(phi[i]))) << i;
    EXPECT_NEAR(terms.v[i], v[i], 1e-7) << i;
    EXPECT_NEAR(u_[i], u1[i], 1e-7) << i;
  }
  nrtrack_counter c[3];
  ASSERT_EQ(controller_->counters(c, 3), 4);
  EXPECT_STREQ(c[2].name, "cbf_active");
  EXPECT_EQ(c[2].value, 1.0);
  EXPECT_EQ(c[1].value, 0.0);  // J is well conditioned here
}

TEST(BlimpSensitivityAtHover, SignOfDxDfxFlipsWithoutTheVerticalForce) {
  // docs/original-code.md#first-blimp-tick: at u = 0, dx/dfx = +3.8772775 (with fz = -1.4709 it is -3.1148048).
  Blimp blimp;
  NrConfig c = testing::blimp_paper_config();
  c.initial_input = {0, 0, 0, 0};
  NrController controller(c, blimp.vehicle());
  double x[12] = {};
  x[6] = 0.8;
  x[8] = -1.3;
  double u[4];
  TestReference ref(4, testing::circle_horz(0.8, 0.0));
  controller.reset(0.0, x, nullptr);
  controller.step(0.0, x, sdk::Reference(ref.c()), u);
  const double j[4] = {3.8772775, 3.8772775, 3.6162288, 116.677707};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(controller.prediction().J(i, i), j[i], 1e-6 * j[i]);
}

}  // namespace
}  // namespace nrtrack::nr

namespace nrtrack::nr {
namespace {

// nr's default rate term, C f(x(t+T), u), on the same first tick: the spec's d and u1 hold to the
// same tolerance, because the two methods differ by RK4's error only (sensitivity_test.cpp).
TEST(BlimpFirstStepEndStateRate, GivesTheSpecRateTermAndCommand) {
  testing::Blimp blimp;
  NrConfig c = testing::blimp_original_simulator_config();
  c.rate_term_method = RateTermMethod::kEndState;
  NrController controller(c, blimp.vehicle());
  double x[12] = {}, u[4];
  x[6] = 0.8;
  x[8] = -1.3;
  testing::TestReference ref(4, testing::circle_horz(0.8, 0.0));
  controller.reset(0.0, x, nullptr);
  controller.step(0.0, x, sdk::Reference(ref.c()), u);
  const double d[4] = {0.0, 0.0, -8.4156225, 0.0};
  const double u1[4] = {0.001155, -0.0388732, 0.0620456, 0.0};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(controller.prediction().rate(i), d[i], 1e-6) << i;
    EXPECT_NEAR(u[i], u1[i], 1e-7) << i;
  }
}

}  // namespace
}  // namespace nrtrack::nr
