// SPDX-License-Identifier: BSD-3-Clause
// compute_test.cpp — metrics::compute against hand-computed statistics.
#include <nrtrack/metrics/metrics.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace nrtrack::metrics {
namespace {

TEST(Compute, FiveSamples) {
  // {5,1,4,2,3}: mean 3; squared deviations 4+4+1+1+0 = 10, sample std sqrt(10/4);
  // median 3; p99 by nearest rank: ceil(0.99*5) = 5th smallest = 5; over 3.5: 4 and 5.
  const Compute c = compute({5, 1, 4, 2, 3}, 3.5);
  EXPECT_EQ(c.samples, 5u);
  EXPECT_DOUBLE_EQ(c.mean_us, 3.0);
  EXPECT_DOUBLE_EQ(c.std_us, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(c.median_us, 3.0);
  EXPECT_DOUBLE_EQ(c.p99_us, 5.0);
  EXPECT_DOUBLE_EQ(c.max_us, 5.0);
  EXPECT_EQ(c.deadline_misses, 2u);
}

TEST(Compute, EvenCountMedianAveragesTheMiddlePair) {
  const Compute c = compute({4, 1, 3, 2}, 0);
  EXPECT_DOUBLE_EQ(c.median_us, 2.5);
  EXPECT_EQ(c.deadline_misses, 0u);  // period 0: none counted
}

TEST(Compute, OneAndNoSamples) {
  const Compute one = compute({7}, 1);
  EXPECT_DOUBLE_EQ(one.mean_us, 7.0);
  EXPECT_TRUE(std::isnan(one.std_us));  // a sample standard deviation needs two samples
  EXPECT_EQ(one.deadline_misses, 1u);
  const Compute none = compute({}, 1);
  EXPECT_EQ(none.samples, 0u);
  // Nothing measured is no statistic, never a zero time.
  for (double v : {none.mean_us, none.std_us, none.median_us, none.p99_us, none.max_us})
    EXPECT_TRUE(std::isnan(v));
}

TEST(Percentile, NearestRank) {
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i) v.push_back(i);
  EXPECT_EQ(percentile_nearest_rank(v, 99), 99.0);  // rank ceil(99) = 99
  EXPECT_EQ(percentile_nearest_rank(v, 99.5), 100.0);
  EXPECT_EQ(percentile_nearest_rank(v, 50), 50.0);
  EXPECT_EQ(percentile_nearest_rank(v, 0), 1.0);
  EXPECT_EQ(percentile_nearest_rank(v, 100), 100.0);
  EXPECT_EQ(percentile_nearest_rank({1, 2, 3, 4}, 50), 2.0);  // rank ceil(2) = 2
  EXPECT_EQ(percentile_nearest_rank({}, 50), 0.0);
}

TEST(SolveTimes, SkipsRowsWithoutAControllerCall) {
  runlog::RunLog log;
  log.solve_ns = {1500, -1, 2500};
  const std::vector<double> us = solve_times_us(log);
  ASSERT_EQ(us.size(), 2u);
  EXPECT_DOUBLE_EQ(us[0], 1.5);
  EXPECT_DOUBLE_EQ(us[1], 2.5);
}

}  // namespace
}  // namespace nrtrack::metrics
