// SPDX-License-Identifier: BSD-3-Clause
// tracking_test.cpp — metrics::tracking against values worked out by hand (in the comments).
#include "four_output_log.hpp"

#include <nrtrack/metrics/metrics.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace nrtrack::metrics {
namespace {

using std::numbers::pi;

// Three rows, states (x, y, z, yaw), one input limited to [-1, 1]:
//   t  position error   yaw, yaw_ref   u
//   0  (1, 0, 0)         3.0, -3.0      1.0          (at the upper limit)
//   1  (0, 2, 0)         0.5,  0.0      0.0
//   2  (0, 0, 2)         0.0,  0.0     -1 + 1e-10    (within the 1e-9 tolerance of the lower limit)
runlog::RunLog three_rows() {
  runlog::RunLog log = testing::four_output_log();
  log.t = {0, 1, 2};
  log.x = {1, 0, 0, 3.0, /**/ 0, 2, 0, 0.5, /**/ 0, 0, 2, 0};
  log.ref = {0, 0, 0, -3.0, /**/ 0, 0, 0, 0, /**/ 0, 0, 0, 0};
  log.u = {1.0, 0.0, -1 + 1e-10};
  log.solve_ns = {1, 2, 3};
  log.flags = {0, 0, 0};
  return log;
}

TEST(Tracking, HandComputedThreeRows) {
  const Tracking m = tracking(three_rows(), 0.5, 2.0);
  // position: sqrt((1 + 4 + 4) / 3) = sqrt(3)
  EXPECT_NEAR(m.rmse_position_m, std::sqrt(3.0), 1e-15);
  // yaw: raw 6.0 wraps to 6 - 2*pi = -0.2831853071795862; sqrt((0.28318...^2 + 0.25 + 0) / 3)
  EXPECT_NEAR(m.rmse_yaw_rad, std::sqrt((std::pow(6.0 - 2 * pi, 2) + 0.25) / 3.0), 1e-15);
  EXPECT_NEAR(m.rmse_yaw_rad, 0.33175991, 1e-8);
  // combined keeps the raw 6.0: sqrt((1 + 36 + 4 + 0.25 + 4) / 3) = sqrt(45.25 / 3)
  EXPECT_NEAR(m.rmse_combined, std::sqrt(45.25 / 3.0), 1e-15);
  // clipped to t in [0.5, 2]: rows 1 and 2, sqrt(8 / 2) = 2
  EXPECT_NEAR(m.rmse_position_clipped_m, 2.0, 1e-15);
  EXPECT_NEAR(m.max_position_error_m, 2.0, 1e-15);
  // rows 0 and 2 are saturated
  EXPECT_NEAR(m.saturation_fraction, 2.0 / 3.0, 1e-15);
}

TEST(Tracking, ClipWindowBoundsAreInclusiveAndAnEmptyWindowIsNoFigure) {
  EXPECT_NEAR(tracking(three_rows(), 1.0, 1.0).rmse_position_clipped_m, 2.0, 1e-15);
  const Tracking empty = tracking(three_rows(), 5.0, 6.0);
  EXPECT_TRUE(std::isnan(empty.rmse_position_clipped_m));
  EXPECT_EQ(empty.clipped_rows, 0u);
  EXPECT_EQ(empty.clipped_why_not, "no row in the tracked window [5, 6] s");
  EXPECT_FALSE(std::isnan(empty.rmse_position_m));  // the other figures still stand
}

TEST(Tracking, NonFiniteRowsAreLeftOutOfEveryFigureAndCounted) {
  runlog::RunLog log = three_rows();
  const Tracking all = tracking(log, 0, 2);
  log.x[0] = NAN;  // row 0's x
  const Tracking m = tracking(log, 0, 2);
  EXPECT_EQ(m.non_finite_rows, 1u);
  EXPECT_EQ(m.rows, 2u);
  for (double v : {m.rmse_position_m, m.rmse_yaw_rad, m.rmse_combined, m.rmse_position_clipped_m})
    EXPECT_TRUE(std::isfinite(v));
  EXPECT_NEAR(m.rmse_position_m, 2.0, 1e-15);  // rows 1 and 2: sqrt((4 + 4) / 2)
  EXPECT_NEAR(all.rmse_position_m, std::sqrt(3.0), 1e-15);
}

TEST(Tracking, InfiniteLimitsNeverSaturate) {
  runlog::RunLog log = three_rows();
  log.input_lo = {-INFINITY};
  log.input_hi = {INFINITY};
  log.u = {1e308, -1e308, 0};
  EXPECT_EQ(tracking(log, 0, 2).saturation_fraction, 0.0);
}

TEST(Tracking, ToleranceScalesWithTheLimit) {
  runlog::RunLog log = three_rows();
  log.input_lo = {-1000};
  log.input_hi = {1000};
  // 1e-9 * 1000 = 1e-6: 999.9999995 counts, 999.99999 does not.
  log.u = {999.9999995, 999.99999, -999.9999995};
  EXPECT_NEAR(tracking(log, 0, 2).saturation_fraction, 2.0 / 3.0, 1e-15);
}

TEST(Tracking, AnEmptyLogHasNoFigures) {
  runlog::RunLog log = three_rows();
  log.t.clear();
  log.x.clear();
  log.ref.clear();
  log.u.clear();
  log.solve_ns.clear();
  log.flags.clear();
  const Tracking m = tracking(log, 0, 1);
  for (double v : {m.rmse_position_m, m.rmse_yaw_rad, m.rmse_combined, m.rmse_position_clipped_m,
                   m.max_position_error_m, m.saturation_fraction})
    EXPECT_TRUE(std::isnan(v));
  EXPECT_EQ(m.why_not, "no rows");
  EXPECT_EQ(m.rows, 0u);
}

TEST(Tracking, RejectsInconsistentLog) {
  runlog::RunLog log = three_rows();
  log.output_state = {0, 1, 2};
  EXPECT_THROW(tracking(log, 0, 1), runlog::LogError);
  log = three_rows();
  log.x.pop_back();
  EXPECT_THROW(tracking(log, 0, 1), runlog::LogError);
}

TEST(WrapAngle, IntervalIsOpenBelowClosedAbove) {
  EXPECT_DOUBLE_EQ(wrap_angle(pi), pi);
  EXPECT_DOUBLE_EQ(wrap_angle(-pi), pi);
  EXPECT_NEAR(wrap_angle(3 * pi), pi, 1e-12);
  EXPECT_NEAR(wrap_angle(-1.5 * pi), 0.5 * pi, 1e-12);
  EXPECT_NEAR(wrap_angle(7.0), 7.0 - 2 * pi, 1e-15);
  EXPECT_EQ(wrap_angle(0.25), 0.25);
}

}  // namespace
}  // namespace nrtrack::metrics
