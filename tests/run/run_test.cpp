// SPDX-License-Identifier: BSD-3-Clause
// run_test.cpp — a run through libs/run: the typed spec, the result, and that it is the CLI's run.
#include <nrtrack/run/simulate_run.hpp>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstdio>

using nrtrack::cli::Failure;
using nrtrack::cli::RunSpec;
using nrtrack::cli::SimulateOptions;

namespace {

const nrtrack::plugins::Registry& registry() {
  static const auto r = nrtrack::cli::open_registry(std::vector<std::string>{NRTRACK_PLUGIN_DIR});
  return *r;
}

// `nrtrack ARGS --json`'s object (tests/cli's helpers name a function `nrtrack`, which the library's
// namespace cannot sit beside).
nlohmann::json cli_json(const std::string& args) {
  const std::string cmd = std::string(NRTRACK_BINARY_DIR) + "/bin/nrtrack " + args + " --json </dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  for (size_t n; p && (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  EXPECT_EQ(p ? pclose(p) : -1, 0) << cmd;
  return nlohmann::json::parse(out, nullptr, false);
}

SimulateOptions blimp_run() {
  SimulateOptions o;
  o.duration = 6.0;
  o.noise = "0.002";
  o.seed = 3;
  return o;
}

}  // namespace

TEST(Run, TheLibrarysRunIsTheCommandsRun) {
  const auto out = nrtrack::cli::simulate_run(blimp_run(), registry(), nullptr);
  const auto lib = nlohmann::json::parse(nrtrack::cli::run_json(out));
  const auto cli = cli_json("simulate --duration 6 --noise 0.002 --seed 3");
  // Everything but the compute block, which is this machine's clock.
  for (const char* key : {"vehicle", "plant", "controller", "trajectory", "duration_s", "configs", "metrics",
                          "events", "energy"})
    EXPECT_EQ(lib[key], cli[key]) << key;
  EXPECT_GT(out.tracking.rmse_position_m, 0.0);
  EXPECT_EQ(out.log.rows(), out.tracking.rows);
  EXPECT_EQ(out.compute.samples, out.log.rows());
}

TEST(Run, TheJsonTreeIsTheTextParsed) {
  const auto out = nrtrack::cli::simulate_run(blimp_run(), registry(), nullptr);
  EXPECT_EQ(nrtrack::cli::run_json_tree(out), nlohmann::ordered_json::parse(nrtrack::cli::run_json(out)));
}

TEST(Run, TheSpecHoldsTheDisturbancesAndComputeModelAsValues) {
  SimulateOptions o = blimp_run();
  o.wind = "0.01,0,-0.02";
  o.latency = "5ms";
  o.start = "1,0,-1.5,0";
  const RunSpec spec(o, registry(), nullptr);
  const int nx = spec.plant().nx();
  EXPECT_EQ(spec.sim.noise_std, std::vector<double>(nx, 0.002));
  EXPECT_EQ(spec.sim.wind_force_n, (std::array<double, 3>{0.01, 0, -0.02}));
  EXPECT_EQ(spec.sim.latency.mode, nrtrack::sim::Latency::Mode::kFixed);
  EXPECT_DOUBLE_EQ(spec.sim.latency.fixed_s, 0.005);
  EXPECT_DOUBLE_EQ(spec.sim.duration_s, 6.0);
  ASSERT_EQ(spec.sim.x0.size(), static_cast<size_t>(nx));  // at rest on --start's pose
  const double pose[4] = {1, 0, -1.5, 0};
  std::vector<double> x(nx), u(spec.plant().nu());
  spec.plant().equilibrium(pose, x.data(), u.data());
  EXPECT_EQ(spec.sim.x0, x);
}

TEST(Run, ABadValueIsRefusedBeforeTheRunWithItsOption) {
  SimulateOptions o = blimp_run();
  o.noise = "0.1,0.2";
  try {
    RunSpec spec(o, registry(), nullptr);
    FAIL() << "a two-value --noise for a 12-state vehicle was accepted";
  } catch (const Failure& e) {
    EXPECT_EQ(e.kind, nrtrack::ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("--noise: give 1 or"), std::string::npos) << e.what();
  }
}

TEST(Run, EveryErrorCarriesTheKindItsExitCodeComesFrom) {
  // The simulator's own option check: bad input (exit 2), where any other exception of a run is
  // the run failing (exit 1).
  SimulateOptions o = blimp_run();
  o.plant_step_ms = 50;  // longer than NR's 25 ms period on the blimp
  try {
    nrtrack::cli::simulate_run(o, registry(), nullptr);
    FAIL() << "a plant step longer than the control period was accepted";
  } catch (const nrtrack::Error& e) {
    EXPECT_EQ(e.kind, nrtrack::ErrorKind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("no longer than the control period"), std::string::npos) << e.what();
  }
  // A log: reading it is input, writing it an output.
  const auto out = nrtrack::cli::simulate_run(blimp_run(), registry(), nullptr);
  try {
    nrtrack::runlog::write_csv(out.log, std::string(NRTRACK_BINARY_DIR) + "/no_such_folder/run.csv");
    FAIL() << "a log was written into a missing folder";
  } catch (const nrtrack::Error& e) {
    EXPECT_EQ(e.kind, nrtrack::ErrorKind::kOutput);
    EXPECT_EQ(nrtrack::exit_code(e.kind), 3);
  }
  try {
    nrtrack::runlog::read_csv(std::string(NRTRACK_BINARY_DIR) + "/no_such_folder/run.csv");
    FAIL() << "a missing log was read";
  } catch (const nrtrack::Error& e) {
    EXPECT_EQ(e.kind, nrtrack::ErrorKind::kBadInput);
    EXPECT_EQ(nrtrack::exit_code(e.kind), 2);
  }
}
