// SPDX-License-Identifier: BSD-3-Clause
// quad_rule_test.cpp — the quadrotor RMSE rule of docs/replay.md#quadrotor-rmse-rule, by hand and on the logs.
#include <nrtrack/flightlog/analysis.hpp>
#include <nrtrack/flightlog/readers.hpp>
#include <nrtrack/metrics/paper.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace nrtrack::flightlog {
namespace {

// Six rows, lookahead 0.5 s:
//   r  t    state (x, y, z, yaw)    ref (x, y, z, yaw)
//   0  0.0  (0,   0,   -0.6, 0.1)   (0, 0, -0.6, 0)   hover
//   1  0.5  (0,   0,   -0.6, 0.1)   (1, 0, -1,   0)
//   2  1.0  (0.5, 0,   -0.8, 0.2)   (1, 1, -1,   1)
//   3  1.5  (1,   0.5, -1,   0.3)   (0, 1, -1,   0)
//   4  2.0  (1,   1,   -1,   0.4)   (0, 0, -0.6, 0)   hover
//   5  2.5  (0,   1,   -1,   0.5)   (0, 0, -0.6, 0)   hover
runlog::RunLog six_rows() {
  runlog::RunLog log;
  log.state_names = {"x", "y", "z", "yaw"};
  log.output_state = {0, 1, 2, 3};
  log.t = {0, 0.5, 1.0, 1.5, 2.0, 2.5};
  log.x = {0, 0, -0.6, 0.1, 0, 0, -0.6, 0.1, 0.5, 0, -0.8, 0.2,
           1, 0.5, -1, 0.3, 1, 1, -1, 0.4, 0, 1, -1, 0.5};
  log.ref = {0, 0, -0.6, 0, 1, 0, -1, 0, 1, 1, -1, 1, 0, 1, -1, 0, 0, 0, -0.6, 0, 0, 0, -0.6, 0};
  log.solve_ns.assign(6, 0);
  log.flags.assign(6, 0);
  return log;
}

metrics::QuadRule rule(bool clip, bool zero_yaw) {
  metrics::QuadRule r;
  r.lookahead_s = 0.5;
  r.clip = clip;
  r.zero_yaw_where_ref_zero = zero_yaw;
  return r;
}

TEST(QuadRule, ClippedByHand) {
  // Clip: rows with x_ref or y_ref != 0 are 1..3, so the segment is [1, 3) (end exclusive).
  // Pairs inside it: row 1 (t 0.5) -> row 2 (t 1.0); row 2 needs t >= 1.5, not in the segment.
  // Row 2's state against row 1's ref: (-0.5, 0, 0.2); yaw_ref 0 so yaw zeroed (NR): 0.29.
  const auto nr = metrics::paper_quad_rmse(six_rows(), rule(true, true));
  ASSERT_TRUE(nr.defined) << nr.why;
  EXPECT_EQ(nr.begin_row, 1u);
  EXPECT_EQ(nr.end_row, 3u);
  EXPECT_EQ(nr.pairs, 1u);
  EXPECT_NEAR(nr.rmse, std::sqrt(0.29), 1e-15);
  // NMPC rule keeps the yaw: + (0.18 * 0.2)^2 = 0.001296.
  EXPECT_NEAR(metrics::paper_quad_rmse(six_rows(), rule(true, false)).rmse, std::sqrt(0.291296), 1e-15);
}

TEST(QuadRule, WithTransientsByHand) {
  // No clip: rows [0, 5) (the utility's [0:-1]). Pairs 0->1, 1->2, 2->3, 3->4; row 4 has none.
  //   0->1: position 0; yaw_ref 0 -> zeroed                           0
  //   1->2: as above                                                  0.29
  //   2->3: (0, -0.5, 0); yaw kept (ref 1): 0.18 * (0.3 - 1) = -0.126  0.25 + 0.015876
  //   3->4: (1, 0, 0); yaw zeroed                                     1
  // mean = 1.555876 / 4.
  const auto nr = metrics::paper_quad_rmse(six_rows(), rule(false, true));
  EXPECT_EQ(nr.pairs, 4u);
  EXPECT_NEAR(nr.rmse, std::sqrt(1.555876 / 4), 1e-15);
  // NMPC: the zeroed yaws come back: 0.018^2 on 0->1, 0.036^2 on 1->2, 0.072^2 on 3->4.
  EXPECT_NEAR(metrics::paper_quad_rmse(six_rows(), rule(false, false)).rmse,
              std::sqrt((0.000324 + 0.291296 + 0.265876 + 1.005184) / 4), 1e-15);
}

TEST(QuadRule, PureHoverHasNoClippedFigure) {
  runlog::RunLog log = six_rows();
  for (size_t r = 0; r < 6; ++r) log.ref[r * 4] = log.ref[r * 4 + 1] = 0;
  const auto q = metrics::paper_quad_rmse(log, rule(true, true));
  EXPECT_FALSE(q.defined);
  EXPECT_NE(q.why.find("hover"), std::string::npos);
}

TEST(QuadRule, LookaheadPairsForNonMonotonicTime) {
  // First j in row order with t_j >= t_i + 1: a later smaller time does not count.
  const std::vector<double> t = {0, 2, 1, 3};
  const auto p = metrics::lookahead_pairs(t, 0, 4, 1.0);
  EXPECT_EQ(p, (std::vector<size_t>{1, 3, 1, 4}));
}

// The four quadrotor logs. Expected values come from an independent Python computation (csv +
// math modules only, no code shared with nrtrack): read each file with csv.DictReader; for the
// clipped figure keep rows [first, last) of those with x_ref != 0 or y_ref != 0, otherwise rows
// [0, n-1); for each kept row i find with bisect the first kept row j with t_j >= t_i + L
// (L = 0.8 NR, 3.0 NMPC; every log's time is non-decreasing); for NR set the state yaw to 0 where
// yaw_ref == 0; sum (dx^2 + dy^2 + dz^2 + (0.18 yaw - 0.18 yaw_ref)^2) and take sqrt of the mean.
// Compute times: statistics.mean / statistics.stdev of nr_time or mpc_time * 1e3 over rows[4:].
// The clipped/with-transients pair for nr_comp_0_quad_CH and mpc_CH matches docs/replay.md#paper-reference-numbers
// (.179/.178 and .113/.249).
struct QuadCase {
  const char* file;
  const char* format;
  double clipped, with_transients;
  size_t pairs_clipped, pairs_with;
  size_t begin, end;
  double compute_mean_ms, compute_std_ms;
};

class QuadLogs : public ::testing::TestWithParam<QuadCase> {};

TEST_P(QuadLogs, MatchIndependentComputation) {
  const QuadCase& c = GetParam();
  const FlightLog log = read_flight_log(std::string(NRTRACK_TEST_DATA_DIR) + "/quad/" + c.file);
  EXPECT_EQ(log.format, c.format);
  const PaperBlock p = paper_block(log);
  ASSERT_EQ(p.rule, "quadrotor");
  ASSERT_TRUE(p.quad_clipped && p.quad_clipped->defined);
  ASSERT_TRUE(p.quad_with_transients && p.quad_with_transients->defined);
  EXPECT_NEAR(p.quad_clipped->rmse, c.clipped, 1e-12);
  EXPECT_NEAR(p.quad_with_transients->rmse, c.with_transients, 1e-12);
  EXPECT_EQ(p.quad_clipped->pairs, c.pairs_clipped);
  EXPECT_EQ(p.quad_with_transients->pairs, c.pairs_with);
  EXPECT_EQ(p.quad_clipped->begin_row, c.begin);
  EXPECT_EQ(p.quad_clipped->end_row, c.end);
  EXPECT_NEAR(p.compute_ms.mean, c.compute_mean_ms, 1e-9);
  EXPECT_NEAR(p.compute_ms.std, c.compute_std_ms, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    Paper, QuadLogs,
    ::testing::Values(
        QuadCase{"nr_comp_0_quad_CH.log", "quad-nr-csv", 0.17902419983647, 0.178284533356348, 2468,
                 4152, 742, 3272, 3.78226393073, 1.34721555088},
        QuadCase{"mpc_CH.log", "quad-mpc-csv", 0.113372119824711, 0.249115274161801, 1240, 2007, 471,
                 1851, 10.1171487659, 5.37264819486},
        QuadCase{"sim_nr_circle_horz_2x.log", "quad-nr-csv", 0.201576793542927, 0.292156827795189,
                 2918, 4468, 749, 3748, 0.255423393535, 0.0597248048239},
        QuadCase{"sim_mpc_circle_horz.log", "quad-mpc-csv", 0.233635417257378, 0.301677412248252,
                 2699, 3685, 485, 3484, 2.06823333432, 1.82645979729}));

}  // namespace
}  // namespace nrtrack::flightlog
