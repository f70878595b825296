// SPDX-License-Identifier: BSD-3-Clause
// The PIL controller's step in process: the per-tick path (reference, request line, socket,
// reply parsing, count) allocates nothing once the run is set up, as every controller step.
#include "c_toolchain.hpp"
#include <nrtrack/run/pil_controller.hpp>

#include <allocation_counter.hpp>

#include <nrtrack/config/param_set.hpp>
#include <nrtrack/plugin_loader/registry.hpp>
#include <nrtrack/sim/simulator.hpp>
#include <nrtrack/trajectory/trajectory.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace {

TEST(ProcessorInTheLoopStep, StepsDoNotAllocate) {
  nrtrack::plugins::Registry registry;
  registry.load({NRTRACK_PLUGIN_DIR});
  const auto& vp = registry.find(NRTRACK_KIND_VEHICLE, "quadrotor");
  nrtrack::config::ParamSet vparams(vp.desc[0]);
  nrtrack::plugins::Vehicle vehicle(vp, vparams.values());
  // Echoes a hover command with a count that grows by one per step.
  const std::string script = codegen_test::fresh_folder("pil_step") + "/counting_pil.sh";
  codegen_test::write_text(script, R"(#!/bin/sh
echo "NRTRACK-PIL 1 counting 9 4 4 0.01 0.5 1 cycles"
n=0
while read -r cmd rest; do
  case $cmd in
    R) echo "R 0" ;;
    S) n=$((n + 1)); echo "U 0 $n 14.715 0.25 -0.125 1e-3" ;;
  esac
done
)");
  nrtrack::cli::PilController pil("sh " + script, 10.0, vehicle);
  EXPECT_EQ(pil.hello().name, "counting");
  EXPECT_EQ(pil.hello().lead_s, 0.5);
  EXPECT_TRUE(pil.hello().uses_rdot);
  EXPECT_EQ(pil.controller().period(), 0.01);
  pil.reserve(101);

  nrtrack::trajectory::Options topt;
  const auto traj = nrtrack::trajectory::make("quadrotor", "circle_horz", topt);
  const nrtrack_reference ref = nrtrack::sim::as_reference(*traj);
  std::vector<double> x(vehicle.nx()), u(vehicle.nu()), r0(4);
  traj->sample(0.0, r0.data(), nullptr, nullptr);
  vehicle.equilibrium(r0.data(), x.data(), u.data());
  pil.controller().reset(0.0, x.data(), u.data());

  allocation_counter::Window window;
  bool ok = true;
  for (int k = 0; k < 100 && ok; ++k) ok = pil.controller().step(0.01 * k, x.data(), ref, u.data());
  const long allocations = window.close();
  ASSERT_TRUE(ok);
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(u, (std::vector<double>{14.715, 0.25, -0.125, 1e-3}));
  EXPECT_EQ(pil.last_count(), 100u);
  const auto counts = pil.counts();
  EXPECT_EQ(counts.samples, 100u);
  EXPECT_EQ(counts.median, 50.5);
  EXPECT_EQ(counts.max, 100);
}

}  // namespace
