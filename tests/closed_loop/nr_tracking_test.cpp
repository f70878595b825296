// SPDX-License-Identifier: BSD-3-Clause
// NR flies every paper trajectory of both vehicles (quadrotor at 1x and 2x) in closed loop with
// the paper configs, and a few properties of the loop that follow from the algorithm.
//
// The bounds are 1.5x the RMSE measured when the test was written (clipped position RMSE, ideal
// plant, no noise). The simulation is deterministic, so the margin only has to cover
// floating-point differences between compilers and flags; a change that makes NR track
// measurably worse fails here.
#include "flight_setup.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using nrtrack::testing::fly;

struct Case {
  const char* vehicle;
  const char* trajectory;
  double speed;
  double max_rmse_m;    // clipped position RMSE bound
  double max_yaw_rad;   // yaw RMSE bound
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.vehicle << "/" << c.trajectory << " x" << c.speed;
}

class NrTracks : public ::testing::TestWithParam<Case> {};

TEST_P(NrTracks, WithinItsMeasuredBound) {
  const auto& c = GetParam();
  const auto f = fly(c.vehicle, "nr", c.trajectory, c.speed);
  ASSERT_FALSE(f.result.diverged) << f.result.message;
  EXPECT_NEAR(f.result.t_end, f.result.log.t.back(), 1e-9);
  EXPECT_LT(f.metrics.rmse_position_clipped_m, c.max_rmse_m);
  EXPECT_LT(f.metrics.rmse_yaw_rad, c.max_yaw_rad);
  EXPECT_EQ(f.result.deadline_misses, 0u);
  // Measured values, for the record in the test log.
  RecordProperty("rmse_position_clipped_m", std::to_string(f.metrics.rmse_position_clipped_m));
}

// Measured at commit: blimp 0.0134 0.0078 0.0185 0.0099 0.0094 0.0052 0.0052 0.0168 m; the two
// yawing blimp runs have 0.13 / 0.29 rad yaw RMSE because |tau_z| <= 1 mN m (I-CBF) makes the
// 0.31-0.42 rad/s spin-up slow. Quadrotor 1x 0.034 0.026 0.022 0.022 0.027 0.040 0.040 0.035
// 0.020 0.016 m; 2x 0.041 0.027 0.041 0.086 0.041 0.044 0.047 0.044 0.053 0.017 m; the 2x spins
// need 0.84 rad/s of yaw rate, above the 0.8 rad/s limit, hence ~0.46 rad yaw RMSE.
const Case kCases[] = {
    {"blimp", "circle_horz", 1, 0.020, 0.005},
    {"blimp", "circle_vert", 1, 0.012, 0.005},
    {"blimp", "fig8_horz", 1, 0.028, 0.005},
    {"blimp", "fig8_vert_short", 1, 0.015, 0.005},
    {"blimp", "fig8_vert_tall", 1, 0.014, 0.005},
    {"blimp", "helix", 1, 0.008, 0.005},
    {"blimp", "helix_spin", 1, 0.008, 0.20},
    {"blimp", "circle_horz_spin", 1, 0.025, 0.44},
    {"quadrotor", "circle_horz", 1, 0.052, 0.01},
    {"quadrotor", "circle_vert", 1, 0.040, 0.01},
    {"quadrotor", "fig8_horz", 1, 0.033, 0.01},
    {"quadrotor", "fig8_vert_short", 1, 0.033, 0.01},
    {"quadrotor", "fig8_vert_tall", 1, 0.041, 0.01},
    {"quadrotor", "helix", 1, 0.060, 0.01},
    {"quadrotor", "helix_spin", 1, 0.060, 0.03},
    {"quadrotor", "circle_horz_spin", 1, 0.052, 0.03},
    {"quadrotor", "sawtooth", 1, 0.030, 0.01},
    {"quadrotor", "triangle", 1, 0.024, 0.01},
    {"quadrotor", "circle_horz", 2, 0.062, 0.01},
    {"quadrotor", "circle_vert", 2, 0.040, 0.01},
    {"quadrotor", "fig8_horz", 2, 0.062, 0.01},
    {"quadrotor", "fig8_vert_short", 2, 0.129, 0.01},
    {"quadrotor", "fig8_vert_tall", 2, 0.062, 0.01},
    {"quadrotor", "helix", 2, 0.066, 0.01},
    {"quadrotor", "helix_spin", 2, 0.070, 0.69},
    {"quadrotor", "circle_horz_spin", 2, 0.066, 0.69},
    {"quadrotor", "sawtooth", 2, 0.080, 0.01},
    {"quadrotor", "triangle", 2, 0.026, 0.01},
};

INSTANTIATE_TEST_SUITE_P(PaperTrajectories, NrTracks, ::testing::ValuesIn(kCases),
                         [](const auto& info) {
                           return std::string(info.param.vehicle) + "_" + info.param.trajectory +
                                  "_x" + std::to_string(static_cast<int>(info.param.speed));
                         });

TEST(NrLoop, MassMismatchGivesThePredictedHeightOffset) {
  // Model 1.5 kg, plant 1.75 kg. In steady hover NR drives the *predicted* output onto the
  // reference: with thrust m_real g held, the model predicts a climb acceleration
  // a = g (m_real/m_model - 1) and Euler's 8 x 0.1 s prediction moves by a h^2 N(N-1)/2 =
  // 0.28 a, so the real vehicle settles that far below the hover point (NED z larger).
  const auto f = fly("quadrotor", "nr", "circle_horz", 1.0, {}, {}, "quadrotor_hw");
  ASSERT_FALSE(f.result.diverged) << f.result.message;
  const double expected = 0.28 * 9.806 * (1.75 / 1.5 - 1.0);
  const auto& log = f.result.log;
  double sum = 0;
  int n = 0;
  for (size_t r = 0; r < log.rows(); ++r)
    if (log.t[r] > f.track_end + 4.0) {  // the last hover cushion, after the transient
      sum += log.x[r * log.nx() + 2] - log.ref[r * 4 + 2];
      ++n;
    }
  ASSERT_GT(n, 100);
  EXPECT_NEAR(sum / n, expected, 0.03 * expected);
}

TEST(NrLoop, ConstantWindIsHeldWithABoundedOffset) {
  nrtrack::sim::Options o;
  o.wind_force_n = {0.005, 0.0, 0.0};  // 5 mN on the 0.12 kg blimp
  const auto f = fly("blimp", "nr", "circle_horz", 1.0, {}, o);
  ASSERT_FALSE(f.result.diverged) << f.result.message;
  const auto calm = fly("blimp", "nr", "circle_horz", 1.0);
  EXPECT_GT(f.metrics.rmse_position_clipped_m, calm.metrics.rmse_position_clipped_m);
  EXPECT_LT(f.metrics.rmse_position_clipped_m, 0.05);
}

TEST(NrLoop, InputsStayInsideTheBarrierBoundsFromInside) {
  // Quadrotor: the I-CBF acts before alpha, so with alpha gamma dt <= 1 the discrete update
  // cannot cross a bound from the feasible side; thrust starts at m g inside [0.5, 27] N.
  const auto f = fly("quadrotor", "nr", "fig8_vert_short", 2.0);
  ASSERT_FALSE(f.result.diverged);
  const auto& log = f.result.log;
  for (size_t r = 0; r < log.rows(); ++r) {
    EXPECT_LE(log.u[r * 4], 27.0 + 1e-9);
    EXPECT_GE(log.u[r * 4], 0.5 - 1e-9);
    for (int i = 1; i < 4; ++i) EXPECT_LE(std::fabs(log.u[r * 4 + i]), 0.8 + 1e-9);
  }
}

}  // namespace

namespace {

// The cheap blimp predictors fly like the paper's: RK4 12 x 0.1 s instead of 120 x 0.01 s, and
// the rate term by sensitivity (the original's jacfwd) instead of from the end state. Measured
// on circle_horz: the clipped RMSEs agree to about 1e-8 m (0.0134343 m in all three cases), so a
// 1e-6 m tolerance still fails any change that makes the approximations matter.
TEST(NrLoop, CheapBlimpPredictorsTrackLikeThePaperConfig) {
  const auto paper = fly("blimp", "nr", "circle_horz");
  const auto coarse = fly("blimp", "nr", "circle_horz", 1.0, {"predictor_step_s=0.1"});
  const auto jacfwd = fly("blimp", "nr", "circle_horz", 1.0, {"rate_term_method=sensitivity"});
  ASSERT_FALSE(paper.result.diverged || coarse.result.diverged || jacfwd.result.diverged);
  EXPECT_NEAR(coarse.metrics.rmse_position_clipped_m, paper.metrics.rmse_position_clipped_m, 1e-6);
  EXPECT_NEAR(jacfwd.metrics.rmse_position_clipped_m, paper.metrics.rmse_position_clipped_m, 1e-6);
  double max_du = 0.0;
  for (size_t k = 0; k < paper.result.log.u.size(); ++k)
    max_du = std::max(max_du, std::fabs(paper.result.log.u[k] - jacfwd.result.log.u[k]));
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", max_du);
  RecordProperty("max_command_difference_rate_methods", text);
  EXPECT_LT(max_du, 1e-6);  // N or N m, against commands of up to 0.035 N
}

}  // namespace
