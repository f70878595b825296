// SPDX-License-Identifier: BSD-3-Clause
// root_mean_square_test.cpp — the one RMS accumulator: exact on hand-computed values, no overflow
// or underflow at the ends of double's range, and the paper rules leaving non-finite rows out.
#include "four_output_log.hpp"

#include <nrtrack/metrics/metrics.hpp>
#include <nrtrack/metrics/paper.hpp>
#include <nrtrack/metrics/root_mean_square.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace nrtrack::metrics {
namespace {

double rms_of(const std::vector<std::vector<double>>& samples) {
  RootMeanSquare r;
  for (const auto& s : samples) {
    for (double e : s) r.add(e);
    r.next_sample();
  }
  return r.value();
}

TEST(RootMeanSquare, HandComputed) {
  EXPECT_DOUBLE_EQ(rms_of({{3, 4}}), 5.0);                 // sqrt(9 + 16)
  EXPECT_DOUBLE_EQ(rms_of({{3, 4}, {0, 0}}), 5.0 / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(rms_of({{-2}, {2}, {2}, {-2}}), 2.0);
  EXPECT_TRUE(std::isnan(RootMeanSquare().value()));      // nothing measured: no figure
  EXPECT_EQ(rms_of({{0, 0}, {0}}), 0.0);                  // zeros are a figure: 0
}

TEST(RootMeanSquare, NeitherOverflowsNorUnderflows) {
  // A naive sum of squares gives inf for the first and 0 for the second.
  EXPECT_DOUBLE_EQ(rms_of({{1e300, 1e300}}), std::sqrt(2.0) * 1e300);
  EXPECT_DOUBLE_EQ(rms_of({{1e308}, {0}}), 1e308 / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(rms_of({{3e-300, 4e-300}}), 5e-300);
}

TEST(RootMeanSquare, AgreesWithTheNaiveFormulaWhereThatOneIsExact) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 0.3);
  std::vector<std::vector<double>> samples(2000, std::vector<double>(4));
  double sum = 0;
  for (auto& s : samples)
    for (double& e : s) sum += (e = n(rng)) * e;
  EXPECT_NEAR(rms_of(samples), std::sqrt(sum / 2000.0), 1e-15);
}

runlog::RunLog blimp_rows(const std::vector<double>& x_cells) {
  runlog::RunLog log = testing::four_output_log();
  for (size_t r = 0; r < x_cells.size(); ++r) {
    log.t.push_back(0.1 * static_cast<double>(r));
    log.x.insert(log.x.end(), {x_cells[r], 0, 0, 0});
    log.ref.insert(log.ref.end(), {0, 0, 0, 0});
    log.u.push_back(0);
    log.solve_ns.push_back(1);
    log.flags.push_back(0);
  }
  return log;
}

TEST(PaperBlimpRmse, LeavesNonFiniteRowsOutAndStaysFiniteOnHugeCells) {
  // #21.6: one NaN cell no longer turns the paper's figure into NaN; 1e308 no longer gives inf.
  EXPECT_DOUBLE_EQ(paper_blimp_rmse(blimp_rows({3, NAN, 4})), 5.0 / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(paper_blimp_rmse(blimp_rows({1e308, 0})), 1e308 / std::sqrt(2.0));
  EXPECT_TRUE(std::isnan(paper_blimp_rmse(blimp_rows({NAN, INFINITY}))));  // no finite row: no figure
  const Tracking t = tracking(blimp_rows({1e308, 0}), 0, 1);
  EXPECT_DOUBLE_EQ(t.rmse_position_m, 1e308 / std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(t.max_position_error_m, 1e308);
}

}  // namespace
}  // namespace nrtrack::metrics
