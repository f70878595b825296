// SPDX-License-Identifier: BSD-3-Clause
// actuator_lag_test.cpp — the plant's actuator lag (sdk/input_lag.hpp) against its analytic step
// response: a first-order lag reaches 1 - 1/e = 63.2 % of a step at t = tau, and the vehicle
// feels the lagged command, integrated by the plant's one RK4 with the vehicle's state.
#include "flight_setup.hpp"

#include <nrtrack/sim/plant.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace {

using namespace nrtrack;

plugins::Vehicle quadrotor(const std::string& lag) {
  const auto& plugin = nrtrack::testing::registry().find(NRTRACK_KIND_VEHICLE, "quadrotor");
  config::ParamSet p(*plugin.desc);
  p.set("mass=2");
  p.set("input_lag=" + lag);
  return plugins::Vehicle(plugin, p.values());
}

TEST(ActuatorLag, AFirstOrderStepReaches63PercentAtTau) {
  const double tau = 0.08, m = 2.0, g = 9.806, step_n = 4.0;
  const auto v = quadrotor("0.08,0,0,0");
  const auto ref = trajectory::make("quadrotor", "circle_horz", {});
  sim::Options o;  // plant step 1 ms
  sim::Disturbances d(v, o);
  sim::Plant plant(v, o, *ref, d);
  ASSERT_DOUBLE_EQ(plant.u[0], m * g);  // hovering, the actuator at rest at the command
  EXPECT_DOUBLE_EQ(plant.actuated()[0], m * g);
  const double vz0 = plant.x[5];
  sim::CommandQueue queue(4, 4);
  const double up[4] = {m * g + step_n, 0, 0, 0};
  queue.push(0.0, up);
  plant.advance(0.0, tau, queue);
  EXPECT_DOUBLE_EQ(plant.u[0], m * g + step_n);  // the command acts now
  // F(t) = m g + dF (1 - e^(-t/tau)), so F(tau) is 63.2 % of the way ...
  EXPECT_NEAR((plant.actuated()[0] - m * g) / step_n, 1.0 - std::exp(-1.0), 1e-9);
  // ... and vz' = g - F/m gives vz(tau) = -(dF/m) (tau - tau (1 - 1/e)) = -(dF/m) tau / e.
  EXPECT_NEAR(plant.x[5] - vz0, -(step_n / m) * tau * std::exp(-1.0), 1e-9);
  // Five time constants on: 99.3 %.
  plant.advance(tau, 5 * tau, queue);
  EXPECT_NEAR((plant.actuated()[0] - m * g) / step_n, 1.0 - std::exp(-5.0), 1e-9);
}

TEST(ActuatorLag, WithoutALagTheCommandActsAtOnce) {
  const auto v = quadrotor("0,0,0,0");
  const auto ref = trajectory::make("quadrotor", "circle_horz", {});
  sim::Options o;
  sim::Disturbances d(v, o);
  sim::Plant plant(v, o, *ref, d);
  sim::CommandQueue queue(4, 4);
  const double up[4] = {25.0, 0.1, 0, 0};
  queue.push(0.0, up);
  plant.advance(0.0, 0.01, queue);
  EXPECT_EQ(plant.actuated(), plant.u.data());
  EXPECT_EQ(plant.u[0], 25.0);
}

TEST(ActuatorLag, AVehicleThatStatesNoneHasNone) {
  // The blimp plugin declares no input_lag (its vtable's input_lag is NULL): every input reads 0.
  const auto& plugin = nrtrack::testing::registry().find(NRTRACK_KIND_VEHICLE, "blimp");
  const config::ParamSet p(*plugin.desc);
  const plugins::Vehicle v(plugin, p.values());
  std::vector<double> tau(static_cast<size_t>(v.nu()), -1.0);
  v.input_lag(tau.data());
  EXPECT_EQ(tau, std::vector<double>(static_cast<size_t>(v.nu()), 0.0));
  EXPECT_FALSE(sdk::ActuatorLag::of(v).lags());
}

TEST(ActuatorLag, ALagShorterThanThePlantStepIsRefused) {
  // RK4 is unstable on a lag for steps beyond 2.78 tau: the plant says so instead of diverging.
  const auto v = quadrotor("0.0005,0,0,0");
  const auto ref = trajectory::make("quadrotor", "circle_horz", {});
  sim::Options o;
  sim::Disturbances d(v, o);
  EXPECT_THROW(sim::Plant(v, o, *ref, d), std::runtime_error);
}

}  // namespace
