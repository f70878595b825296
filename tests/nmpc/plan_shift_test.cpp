// SPDX-License-Identifier: BSD-3-Clause
// plan_shift_test.cpp — the warm start's read-out of the previous plan.
#include <plan_shift.hpp>

#include <gtest/gtest.h>

namespace nrtrack::nmpc {
namespace {

// Three nodes of two inputs: node i holds (i, 10 i).
const double kPlan[] = {0, 0, 1, 10, 2, 20};

TEST(PlanShift, WholeStepShiftsByOneNodeAndHoldsTheLast) {
  double out[6];
  shift_plan(kPlan, 3, 2, 0.04, 0.04, out);
  const double want[] = {1, 10, 2, 20, 2, 20};
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(out[i], want[i]);
}

TEST(PlanShift, FractionalShiftBlendsNeighbours) {
  double out[6];
  shift_plan(kPlan, 3, 2, 0.01, 0.04, out);
  EXPECT_DOUBLE_EQ(out[0], 0.25);
  EXPECT_DOUBLE_EQ(out[1], 2.5);
  EXPECT_DOUBLE_EQ(out[2], 1.25);
  EXPECT_DOUBLE_EQ(out[4], 2.0);
}

TEST(PlanShift, NoOrNegativeElapsedKeepsThePlan) {
  double out[6];
  shift_plan(kPlan, 3, 2, -1.0, 0.04, out);
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(out[i], kPlan[i]);
}

TEST(PlanShift, LongStallHoldsTheLastNode) {
  double out[6];
  shift_plan(kPlan, 3, 2, 1e9, 0.04, out);
  for (int i = 0; i < 3; ++i) EXPECT_DOUBLE_EQ(out[2 * i + 1], 20.0);
}

}  // namespace
}  // namespace nrtrack::nmpc
