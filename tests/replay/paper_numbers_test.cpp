// SPDX-License-Identifier: BSD-3-Clause
// paper_numbers_test.cpp — replaying the paper's blimp logs gives the paper's own numbers.
//
// Table I (blimp RMSE, Circle A) and Table II (blimp compute time, Circle A) of
// the paper (Sec. III-C), and the reference notebook's figure for the simulator log
// (docs/replay.md#paper-reference-numbers: 0.01392200406). The tables print 5 decimals for RMSE and 2 (or 3) for ms,
// so each check allows half a unit of the last printed digit. The compute times are also pinned
// to the 8 decimals the data set's notebook printed for them
// (evannsm/2025TCST_NRFlow_Data: blimp_data/final_all_data_analysis.ipynb, "Computation Time":
// pandas solve_time[4:].mean() and .std(), times 1e-6).
#include <nrtrack/flightlog/analysis.hpp>
#include <nrtrack/flightlog/readers.hpp>

#include <gtest/gtest.h>

namespace nrtrack::flightlog {
namespace {

std::string blimp(const std::string& name) { return std::string(NRTRACK_TEST_DATA_DIR) + "/blimp/" + name; }

PaperBlock paper_of(const std::string& name) { return paper_block(read_flight_log(blimp(name))); }

TEST(PaperTableI, NrCircleA) {
  const PaperBlock p = paper_of("official_NR_CH.log");
  ASSERT_EQ(p.rule, "blimp");
  ASSERT_TRUE(p.rmse_blimp);
  EXPECT_NEAR(*p.rmse_blimp, 0.07866, 0.000005);
  EXPECT_NEAR(*p.rmse_blimp, 0.078656, 5e-7);  // the notebook's 6 decimals
}

TEST(PaperTableI, NmpcCircleA) {
  const PaperBlock p = paper_of("official_NMPC_CH.log");
  EXPECT_NEAR(*p.rmse_blimp, 0.14075, 0.000005);
}

TEST(PaperTableI, FblCircleA) {
  const PaperBlock p = paper_of("official_FBL_CH.log");
  EXPECT_NEAR(*p.rmse_blimp, 0.19332, 0.000005);
}

TEST(PaperTableII, NmpcComputeTime) {
  const PaperBlock p = paper_of("official_NMPC_CH.log");
  EXPECT_EQ(p.compute_column, "solve_time");
  EXPECT_NEAR(p.compute_ms.mean, 58.67, 0.005);
  // The notebook printed 15.66496470; Table II shows 15.67 (15.665 rounded up once more), so
  // this one entry is half a unit plus a hair away from its printed value.
  EXPECT_NEAR(p.compute_ms.std, 15.67, 0.0051);
  EXPECT_NEAR(p.compute_ms.mean, 58.66512493, 5e-9);
  EXPECT_NEAR(p.compute_ms.std, 15.66496470, 5e-9);
  EXPECT_EQ(p.compute_ms.samples, 1313u - 4u);
}

TEST(PaperTableII, FblComputeTime) {
  const PaperBlock p = paper_of("official_FBL_CH.log");
  EXPECT_NEAR(p.compute_ms.mean, 10.42, 0.005);
  EXPECT_NEAR(p.compute_ms.std, 9.69, 0.005);
  EXPECT_NEAR(p.compute_ms.mean, 10.41680215, 5e-9);
  EXPECT_NEAR(p.compute_ms.std, 9.69262519, 5e-9);
}

TEST(PaperTableII, NrTimingRun) {
  const PaperBlock p = paper_of("timelog1.log");
  EXPECT_NEAR(p.compute_ms.mean, 0.84, 0.005);
  EXPECT_NEAR(p.compute_ms.std, 0.046, 0.0005);
  EXPECT_NEAR(p.compute_ms.mean, 0.83841725, 5e-9);
  EXPECT_NEAR(p.compute_ms.std, 0.04578576, 5e-9);
}

TEST(ReferenceNotebook, SimulatorLogCombinedRmse) {
  const PaperBlock p = paper_of("sim_nr_circle_horz.log");
  EXPECT_NEAR(*p.rmse_blimp, 0.01392200406, 5e-11);
}

// The `metrics` block's combined RMSE is the same figure for the blimp (no lead, no clipping).
TEST(ReplayMetrics, BlimpCombinedEqualsPaperFigure) {
  const FlightLog log = read_flight_log(blimp("official_NR_CH.log"));
  const Report r = analyse(log);
  EXPECT_NEAR(r.tracking.rmse_combined, *r.paper.rmse_blimp, 1e-12);
  EXPECT_EQ(r.tracking_rows, 1888u);
}

}  // namespace
}  // namespace nrtrack::flightlog
