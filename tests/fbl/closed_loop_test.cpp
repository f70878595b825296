// SPDX-License-Identifier: BSD-3-Clause
// closed_loop_test.cpp — the fbl controller in a closed loop with the blimp (local_loop: RK4 at
// 1 ms, ZOH at the controller rate) on the paper's eight trajectories.
#include "in_process_vehicles.hpp"
#include "local_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace nrtrack::fbl {
namespace {

using testing::BlimpVehicle;
using testing::LoopOptions;
using testing::PaperTrajectory;
using testing::run_local_loop;

const std::array<double, 3> kStart{0.8, 0.0, -1.3};  // the original simulator's start pose

// plugins/blimp/controllers/fbl.yaml: the paper's baseline.
FblConfig paper_config() {
  FblConfig c;
  c.feedforward = false;
  return c;
}

// d/dt of the model's output rate C f(x, 0) along x' = f(x, u): sigma-double-dot measured
// independently of the controller's A and B.
Eigen::Vector4d output_acceleration(const vehicles::BlimpModel& m, const std::array<double, 12>& x,
                                    const double* u) {
  const int out[4] = {6, 7, 8, 11};
  const double zero[4] = {0, 0, 0, 0};
  double xdot[12], fp[12], fm[12];
  m.f<double>(x.data(), u, xdot);
  std::array<double, 12> xp = x, xm = x;
  const double h = 1e-5;
  for (int i = 0; i < 12; ++i) {
    xp[i] += h * xdot[i];
    xm[i] -= h * xdot[i];
  }
  m.f<double>(xp.data(), zero, fp);
  m.f<double>(xm.data(), zero, fm);
  Eigen::Vector4d a;
  for (int i = 0; i < 4; ++i) a[i] = (fp[out[i]] - fm[out[i]]) / (2 * h);
  return a;
}

// With the barriers off the law makes sigma-double-dot = q exactly at every state: the
// designed linear dynamics e-double-dot = -k1 e - k2 e-dot (with feedforward).
TEST(FblClosedLoop, InputRealisesTheVirtualInputExactly) {
  BlimpVehicle blimp;
  FblConfig c;
  c.cbf = false;
  FblController ctrl(c, blimp.vehicle());
  PaperTrajectory traj("helix_spin", kStart);
  const nrtrack_reference cref = traj.as_reference();
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> v(-0.2, 0.2), ang(-0.3, 0.3), pos(-0.5, 0.5);
  for (int trial = 0; trial < 100; ++trial) {
    const double t = 0.5 * trial;
    std::array<double, 12> x{v(rng), v(rng), v(rng), v(rng), v(rng), v(rng),
                             pos(rng), pos(rng), -1.3 + pos(rng), ang(rng), ang(rng), 20 * ang(rng)};
    double u[4];
    ctrl.step(t, x.data(), sdk::Reference(cref), u);
    double r[4], rd[4], rdd[4];
    traj.sample(t, r, rd, rdd);
    double xdot[12];
    blimp.model.f<double>(x.data(), u, xdot);
    const int out[4] = {6, 7, 8, 11};
    const Eigen::Vector4d acc = output_acceleration(blimp.model, x, u);
    for (int i = 0; i < 4; ++i) {
      double e = x[out[i]] - r[i];
      if (i == 3) e = std::remainder(e, 2 * M_PI);
      const double q = -c.k1[i] * e - c.k2[i] * (xdot[out[i]] - rd[i]) + rdd[i];
      EXPECT_NEAR(acc[i], q, 1e-6 * (1 + std::fabs(q))) << "output " << i << " trial " << trial;
    }
  }
}

// The same in closed loop: from an initial offset the error follows the solution of
// e'' + k2 e' + k1 e = 0 (sampling at 1 kHz, so ZOH adds only a small error).
TEST(FblClosedLoop, ErrorFollowsTheDesignedSecondOrderDynamics) {
  BlimpVehicle blimp;
  FblConfig c;
  c.cbf = false;
  c.rate_hz = 1000.0;
  FblController ctrl(c, blimp.vehicle());
  PaperTrajectory traj("circle_horz", kStart);
  LoopOptions o;
  o.plant_step_s = 2.5e-4;
  o.duration_s = 20.0;
  o.initial_offset = {0.1, -0.1, 0.1, 0.3};
  const auto run = run_local_loop(ctrl, blimp.model, traj, o);
  ASSERT_FALSE(run.diverged);

  const int out[4] = {6, 7, 8, 11};
  double max_dev[4] = {}, e0[4];
  for (int i = 0; i < 4; ++i) {
    // Linear reference solution by RK4 at the tick spacing (exact to ~1e-12 at 1 ms).
    double e = run.x[0][out[i]] - run.r[0][i], ed = -run.rdot[0][i];
    e0[i] = std::max(std::fabs(e), std::fabs(ed));
    const double h = run.t[1] - run.t[0];
    auto acc = [&](double a, double b) { return -c.k1[i] * a - c.k2[i] * b; };
    for (size_t k = 0; k < run.t.size(); ++k) {
      const double actual = run.x[k][out[i]] - run.r[k][i];
      max_dev[i] = std::max(max_dev[i], std::fabs(actual - e));
      const double k1e = ed, k1v = acc(e, ed);
      const double k2e = ed + 0.5 * h * k1v, k2v = acc(e + 0.5 * h * k1e, ed + 0.5 * h * k1v);
      const double k3e = ed + 0.5 * h * k2v, k3v = acc(e + 0.5 * h * k2e, ed + 0.5 * h * k2v);
      const double k4e = ed + h * k3v, k4v = acc(e + h * k3e, ed + h * k3v);
      e += h / 6 * (k1e + 2 * k2e + 2 * k3e + k4e);
      ed += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    std::printf("output %d: |e0| %.3f, max deviation from the linear error dynamics %.2e\n", i,
                e0[i], max_dev[i]);
    EXPECT_LT(max_dev[i], 5e-3 * e0[i]) << "output " << i;
  }
}

class FblPaperTrajectory : public ::testing::TestWithParam<std::string> {};

// The paper's baseline (CBFs on, 10 deg, gamma 10, no feedforward, 40 Hz) from rest on r(0):
// roll and pitch stay within 10 deg at every plant step, and the run tracks without diverging.
TEST_P(FblPaperTrajectory, BarriersHoldAndTrackingStaysBounded) {
  BlimpVehicle blimp;
  const FblConfig c = paper_config();
  FblController ctrl(c, blimp.vehicle());
  PaperTrajectory traj(GetParam(), kStart);
  const auto run = run_local_loop(ctrl, blimp.model, traj);
  nrtrack_counter counters[8];
  const int n = ctrl.counters(counters, 8);
  std::printf("%-17s rmse %.4f  max|phi| %.4f  max|theta| %.4f  rad |", GetParam().c_str(),
              run.rmse, run.max_abs_roll, run.max_abs_pitch);
  for (int i = 0; i < n; ++i) std::printf(" %s %g", counters[i].name, counters[i].value);
  std::printf("\n");
  ASSERT_FALSE(run.diverged);
  EXPECT_LE(run.max_abs_roll, c.roll_limit * 1.001);
  EXPECT_LE(run.max_abs_pitch, c.pitch_limit * 1.001);
  EXPECT_LT(run.rmse, 0.5);
}

// The paper's trajectories never tilt the blimp past ~3.4 deg from rest, so at 10 deg the
// barriers never bind. Tighten them to 1.7 deg and start 0.5 m off the reference in x, y and z:
// the barriers bind for hundreds of ticks and must still hold at every plant step.
TEST_P(FblPaperTrajectory, TightBarriersHoldFromAnOffsetStart) {
  BlimpVehicle blimp;
  FblConfig c = paper_config();
  c.roll_limit = c.pitch_limit = 0.03;
  FblController ctrl(c, blimp.vehicle());
  PaperTrajectory traj(GetParam(), kStart);
  LoopOptions o;
  o.initial_offset = {0.5, -0.5, 0.5, 0.0};
  const auto run = run_local_loop(ctrl, blimp.model, traj, o);
  nrtrack_counter counters[8];
  ctrl.counters(counters, 8);
  ASSERT_STREQ(counters[0].name, "qp_modified");
  std::printf("%-17s 0.03 rad, 0.5 m offset: rmse %.4f  max|phi| %.5f  max|theta| %.5f  "
              "barrier-active ticks %g\n",
              GetParam().c_str(), run.rmse, run.max_abs_roll, run.max_abs_pitch,
              counters[0].value);
  ASSERT_FALSE(run.diverged);
  EXPECT_GT(counters[0].value, 50);
  EXPECT_LE(run.max_abs_roll, c.roll_limit * 1.001);
  EXPECT_LE(run.max_abs_pitch, c.pitch_limit * 1.001);
}

INSTANTIATE_TEST_SUITE_P(AllEight, FblPaperTrajectory,
                         ::testing::ValuesIn(PaperTrajectory::names()));

// The original's roll row (L_f psi1 := psi1) is not a barrier condition: in the same scenario
// roll overshoots its limit by more than 10 %, while pitch (correct in the original) holds.
TEST(FblClosedLoop, PaperRollTermLetsRollExceedItsLimit) {
  BlimpVehicle blimp;
  FblConfig c = paper_config();
  c.roll_limit = c.pitch_limit = 0.03;
  c.paper_roll_cbf = true;
  FblController ctrl(c, blimp.vehicle());
  LoopOptions o;
  o.initial_offset = {0.5, -0.5, 0.5, 0.0};
  const auto run = run_local_loop(ctrl, blimp.model, PaperTrajectory("circle_horz", kStart), o);
  ASSERT_FALSE(run.diverged);
  std::printf("paper roll term: max|phi| %.4f rad against a 0.03 rad limit\n", run.max_abs_roll);
  EXPECT_GT(run.max_abs_roll, 1.1 * c.roll_limit);
  EXPECT_LE(run.max_abs_pitch, c.pitch_limit * 1.001);
}

// With the input box on, every command stays inside it, and the run still does not diverge.
TEST(FblClosedLoop, InputBoxIsRespected) {
  BlimpVehicle blimp;
  FblConfig c = paper_config();
  c.input_box = true;
  FblController ctrl(c, blimp.vehicle());
  const auto run = run_local_loop(ctrl, blimp.model, PaperTrajectory("fig8_horz", kStart));
  ASSERT_FALSE(run.diverged);
  for (const auto& u : run.u)
    for (int k = 0; k < 4; ++k) {
      ASSERT_GE(u[k], c.input_lower[k] - 1e-15);
      ASSERT_LE(u[k], c.input_upper[k] + 1e-15);
    }
  std::printf("fig8_horz with the input box: rmse %.4f\n", run.rmse);
}

}  // namespace
}  // namespace nrtrack::fbl
