// SPDX-License-Identifier: BSD-3-Clause
// closed_loop_test.cpp — NMPC flying the paper trajectories in the shared simulator, and the two
// remarks of the paper made reproducible: a long horizon without a compute limit tracks the blimp
// better than the 0.52 s one, and a CPU slow enough to overrun the period misses deadlines and
// tracks worse. Directions are asserted, never times.
#include "closed_loop.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace nrtrack::test {
namespace {

void report(const char* what, const Flight& f) {
  std::printf("[ rmse     ] %-40s position %.4f m (clipped %.4f), yaw %.4f rad, combined %.4f; "
              "solve median %.0f us, p99 %.0f us; misses %zu; evals/solve %.1f, budget %g, "
              "fallbacks %g\n",
              what, f.tracking.rmse_position_m, f.tracking.rmse_position_clipped_m,
              f.tracking.rmse_yaw_rad, f.tracking.rmse_combined, f.compute.median_us,
              f.compute.p99_us, f.result.deadline_misses, f.counters.at("evaluations_per_solve"),
              f.counters.at("budget_hits"), f.counters.at("fallbacks"));
}

void expect_healthy(const Flight& f) {
  EXPECT_FALSE(f.result.diverged) << f.result.message;
  EXPECT_EQ(f.counters.at("failures"), 0);
  EXPECT_EQ(f.counters.at("nan"), 0);
  EXPECT_EQ(f.counters.at("fallbacks"), 0);
}

TEST(NmpcClosedLoop, BlimpTracksCircleA) {
  const Flight f = fly("blimp", "circle_horz", "nmpc-blimp");
  report("blimp circle_horz nmpc-blimp", f);
  expect_healthy(f);
  EXPECT_LT(f.tracking.rmse_position_m, 0.1);
}

TEST(NmpcClosedLoop, BlimpTracksYawingCircleC) {
  const Flight f = fly("blimp", "circle_horz_spin", "nmpc-blimp");
  report("blimp circle_horz_spin nmpc-blimp", f);
  expect_healthy(f);
  EXPECT_LT(f.tracking.rmse_position_m, 0.2);
}

TEST(NmpcClosedLoop, QuadrotorTracksCircleA) {
  const Flight f = fly("quadrotor", "circle_horz", "nmpc-quadrotor");
  report("quadrotor circle_horz nmpc-quadrotor", f);
  expect_healthy(f);
  EXPECT_LT(f.tracking.rmse_position_clipped_m, 0.1);
}

TEST(NmpcClosedLoop, QuadrotorTracksYawingHelixB) {
  const Flight f = fly("quadrotor", "helix_spin", "nmpc-quadrotor");
  report("quadrotor helix_spin nmpc-quadrotor", f);
  expect_healthy(f);
  EXPECT_LT(f.tracking.rmse_position_clipped_m, 0.15);
}

// The paper: "with real-time requirements removed and a 3 s lookahead, the NMPC controller
// achieves the lowest tracking error". 3 s here is 30 nodes of 0.1 s (the reference is sampled
// on the nodes, so a step longer than the period is exact), solved to convergence.
TEST(NmpcClosedLoop, LongHorizonTracksTheBlimpBetterThanThePaperHorizon) {
  FlightOptions o;
  o.sim.duration_s = 30.0;
  const Flight paper = fly("blimp", "circle_horz", "nmpc-blimp", {}, o);
  const Flight longer = fly("blimp", "circle_horz", "nmpc-blimp",
                            {"horizon_steps=30", "step_s=0.1", "max_evaluations=2000"}, o);
  report("blimp circle_horz N 13 x 0.04 s", paper);
  report("blimp circle_horz N 30 x 0.1 s (3 s)", longer);
  expect_healthy(longer);
  EXPECT_LT(longer.tracking.rmse_combined, paper.tracking.rmse_combined);
}

// The deadline story: scale the measured solve time until it overruns the 40 ms period. The
// simulator then skips ticks while the "slow CPU" computes and applies each command late.
TEST(NmpcClosedLoop, OverrunningThePeriodMissesDeadlinesAndTracksWorse) {
  FlightOptions o;
  o.sim.duration_s = 30.0;
  const Flight fast = fly("blimp", "circle_horz", "nmpc-blimp", {}, o);
  const double period_us = 40000.0;
  o.sim.latency.mode = sim::Latency::Mode::kMeasured;
  o.sim.latency.cpu_scale = 3.0 * period_us / std::max(fast.compute.median_us, 1.0);
  const Flight slow = fly("blimp", "circle_horz", "nmpc-blimp", {}, o);
  report("blimp circle_horz, real time", fast);
  report("blimp circle_horz, CPU scaled past the period", slow);
  EXPECT_EQ(fast.result.deadline_misses, 0u);
  EXPECT_GT(slow.result.deadline_misses, slow.result.ticks / 3);
  EXPECT_GT(slow.tracking.rmse_combined, fast.tracking.rmse_combined);
}

}  // namespace
}  // namespace nrtrack::test
