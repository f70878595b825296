// SPDX-License-Identifier: BSD-3-Clause
// `nrtrack simulate` end to end: the summary schema, determinism, logs, and failures.
#include "run_command.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>
#include <vector>

namespace {

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << "in: " << (haystack)

double json_number(const std::string& json, const std::string& key) {
  std::smatch m;
  const std::regex re("\"" + key + "\":(-?[0-9.eE+-]+)");
  if (!std::regex_search(json, m, re)) return NAN;
  return std::stod(m[1]);
}

// Everything but the compute block, which measures this machine.
std::string without_compute(const std::string& json) {
  return std::regex_replace(json, std::regex("\"compute\":\\{[^}]*\\}"), "");
}

TEST(Simulate, BlimpNrJsonSummary) {
  const auto r = nrtrack("simulate --vehicle blimp --controller nr --trajectory circle_horz --json");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* key : {"\"vehicle\":\"blimp\"", "\"controller\":\"nr\"",
                          "\"trajectory\":\"circle_horz\"", "\"duration_s\":", "\"diverged\":false",
                          "\"metrics\":{\"rmse_position_m\":", "\"rmse_yaw_rad\":",
                          "\"rmse_combined\":", "\"rmse_position_clipped_m\":",
                          "\"max_position_error_m\":", "\"saturation_fraction\":",
                          "\"compute\":{\"samples\":", "\"mean_us\":", "\"std_us\":",
                          "\"median_us\":", "\"p99_us\":", "\"max_us\":", "\"deadline_misses\":"})
    EXPECT_CONTAINS(r.out, key);
  EXPECT_NEAR(json_number(r.out, "duration_s"), 53.0, 0.05);
  EXPECT_LT(json_number(r.out, "rmse_position_m"), 0.05);
}

TEST(Simulate, ReadableTableByDefault) {
  const auto r = nrtrack("simulate --vehicle quadrotor --trajectory circle_horz");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_CONTAINS(r.out, "position RMSE");
  EXPECT_CONTAINS(r.out, "median");
}

TEST(Simulate, SameSeedSameRun) {
  const std::string cmd =
      "simulate --vehicle quadrotor --trajectory helix --noise 0.002 --gust 0.3 --seed 7 --json";
  const auto a = nrtrack(cmd), b = nrtrack(cmd);
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_EQ(without_compute(a.out), without_compute(b.out));
  const auto c = nrtrack("simulate --vehicle quadrotor --trajectory helix --noise 0.002 --gust 0.3 --seed 8 --json");
  EXPECT_NE(without_compute(a.out), without_compute(c.out));
}

TEST(Simulate, ListsEveryTrajectory) {
  const auto r = nrtrack("simulate --list");
  ASSERT_EQ(r.code, 0);
  for (const char* n : {"circle_horz", "circle_vert", "fig8_horz", "fig8_vert_short",
                        "fig8_vert_tall", "helix", "helix_spin", "circle_horz_spin", "sawtooth",
                        "triangle"})
    EXPECT_CONTAINS(r.out, n);
}

TEST(Simulate, UnknownNamesListTheKnownOnes) {
  auto r = nrtrack("simulate --trajectory zigzag");
  EXPECT_EQ(r.code, 2);
  EXPECT_CONTAINS(r.err, "unknown trajectory 'zigzag'");
  EXPECT_CONTAINS(r.err, "circle_horz");
  r = nrtrack("simulate --controller pid");
  EXPECT_EQ(r.code, 2);
  EXPECT_CONTAINS(r.err, "unknown controller 'pid'; available: ");
  EXPECT_CONTAINS(r.err, "nr");
}

TEST(Simulate, BadParameterValuesAreRefusedWithTheirOrigin) {
  auto r = nrtrack("simulate --set rate_hz=-5");
  EXPECT_EQ(r.code, 2);
  EXPECT_CONTAINS(r.err, "--set: key 'rate_hz': value -5 is outside");
  r = nrtrack("simulate --set rate_hz=0");
  EXPECT_EQ(r.code, 2);
  EXPECT_CONTAINS(r.err, "key 'rate_hz'");
  r = nrtrack("simulate --set alpha=1,2");
  EXPECT_EQ(r.code, 2);
  EXPECT_CONTAINS(r.err, "key 'alpha'");
  r = nrtrack("simulate --plant-step 0");
  EXPECT_EQ(r.code, 2);
  r = nrtrack("simulate --speed -1");
  EXPECT_EQ(r.code, 2);
  r = nrtrack("simulate --noise 0.1,0.2");
  EXPECT_EQ(r.code, 2);
  EXPECT_CONTAINS(r.err, "--noise: give 1 or 12");
}

TEST(Simulate, MalformedControllerConfigNamesFileLineKey) {
  const auto path = scratch_path("bad_nr.yaml");
  write_text(path, "plugin: nr\nrate_hz: 40\nalpha: [30, 30, thirty, 20]\n");
  const auto r = nrtrack("simulate --config " + path);
  EXPECT_EQ(r.code, 2);
  EXPECT_CONTAINS(r.err, path + ":3: key 'alpha': element 3 expected a number, got 'thirty'");
  write_text(path, "plugin: nr\nrate_hz: [40\n");
  const auto s = nrtrack("simulate --config " + path);
  EXPECT_EQ(s.code, 2);
  EXPECT_CONTAINS(s.err, path + ":");
}

TEST(Simulate, WritesALogAndRefusesAnUnwritablePath) {
  const auto log = scratch_path("sim_log.csv");
  std::filesystem::remove(log);
  auto r = nrtrack("simulate --vehicle quadrotor --trajectory circle_horz --duration 5 --log " + log);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto text = slurp(log);
  EXPECT_CONTAINS(text, "t,px,py,pz,vx,vy,vz,phi,theta,psi,thrust,p,q,r,x_ref,y_ref,z_ref,yaw_ref,solve_ns,flags");
  r = nrtrack("simulate --vehicle quadrotor --duration 1 --log /nonexistent/dir/run.csv");
  EXPECT_EQ(r.code, 3);
  EXPECT_CONTAINS(r.err, "/nonexistent/dir/run.csv");
  EXPECT_FALSE(std::filesystem::exists("/nonexistent/dir"));
}

TEST(Simulate, DivergenceStopsWithTimeAndState) {
  // A 1 kN wind blows the 0.1 kg blimp past any sane speed within a second.
  const auto r = nrtrack("simulate --vehicle blimp --wind 1000,0,0 --json");
  EXPECT_EQ(r.code, 1);
  EXPECT_CONTAINS(r.out, "\"diverged\":true");
  EXPECT_CONTAINS(r.err, "diverged at t = ");
  EXPECT_CONTAINS(r.err, "vx=");
}

TEST(Simulate, ControllerMustSupportTheVehicle) {
  const auto r = nrtrack("simulate --vehicle quadrotor --controller fbl");
  EXPECT_EQ(r.code, 2);
  EXPECT_CONTAINS(r.err, "controller 'fbl' does not support vehicle 'quadrotor'");
}

// The first data row of a log: t, the states, the inputs, the reference, ... as numbers.
std::vector<double> first_row(const std::string& log) {
  std::istringstream in(slurp(log));
  std::string line;
  while (std::getline(in, line) && (line.empty() || line[0] == '#' || line[0] == 't')) {}
  std::vector<double> cells;
  std::istringstream cs(line);
  for (std::string c; std::getline(cs, c, ',');) cells.push_back(std::stod(c));
  return cells;
}

TEST(Simulate, StartMovesTheBlimpTrajectoriesAsThePapersCodeDoes) {
  // #18.4: the blimp starts at --start at rest; lemniscates are centred on it (Lemniscate A at
  // z = -1.1), circles and helices start at its angle about (0, 0). Row: t, 12 states (v, w,
  // x, y, z, phi, theta, psi), 4 inputs, then x_ref, y_ref, z_ref, yaw_ref.
  const std::string log = scratch_path("simulate_start.csv");
  struct Case {
    const char* trajectory;
    double x_ref, y_ref, z_ref;
  };
  const double r = 0.8 / std::sqrt(2.0);  // Circle A's radius at 45 degrees
  for (const Case& c : {Case{"fig8_horz", 1.0, 0.5, -1.1}, Case{"fig8_vert_tall", 1.0, 0.5, -1.2},
                        Case{"circle_horz", r, r, -1.3}, Case{"helix", 0.5 / std::sqrt(2.0), 0.5 / std::sqrt(2.0), -1.2}}) {
    const std::string start = std::string(c.trajectory) == "circle_horz" || std::string(c.trajectory) == "helix"
                                  ? "0.7,0.7,-1.2,0.3" : "1,0.5,-1.2,0.3";
    ASSERT_EQ(nrtrack(std::string("simulate -t ") + c.trajectory + " --start " + start +
                      " --duration 0.1 --latency 0 --log " + log).code, 0) << c.trajectory;
    const auto row = first_row(log);
    ASSERT_GE(row.size(), 21u);
    const double sx = std::string(start)[0] == '1' ? 1.0 : 0.7, sy = sx == 1.0 ? 0.5 : 0.7;
    EXPECT_DOUBLE_EQ(row[7], sx) << c.trajectory;  // x
    EXPECT_DOUBLE_EQ(row[8], sy) << c.trajectory;  // y
    EXPECT_DOUBLE_EQ(row[9], -1.2) << c.trajectory;
    EXPECT_DOUBLE_EQ(row[12], 0.3) << c.trajectory;  // psi: the paper's yaw references start at 0 anyway
    EXPECT_NEAR(row[17], c.x_ref, 1e-12) << c.trajectory;
    EXPECT_NEAR(row[18], c.y_ref, 1e-12) << c.trajectory;
    EXPECT_NEAR(row[19], c.z_ref, 1e-12) << c.trajectory;
    EXPECT_NEAR(row[20], 0.0, 1e-12) << c.trajectory;
  }
  // Recorded, so a rerun starts there too; and a suite file takes it as `start:`.
  EXPECT_NE(slurp(log).find("# option.start: [\"0.7,0.7,-1.2,0.3\"]"), std::string::npos);
  const std::string suite = scratch_path("simulate_start_suite.yaml");
  write_text(suite, "name: start\ndefaults: {start: [1, 0.5, -1.2, 0.3], duration: 1}\n"
                    "runs:\n  - {controllers: [nr], trajectories: [fig8_horz]}\n");
  const auto a = nrtrack("simulate --suite " + suite + " --json");
  const auto b = nrtrack("simulate -t fig8_horz --start 1,0.5,-1.2,0.3 --duration 1 --json");
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_NEAR(json_number(a.out, "rmse_position_m"), json_number(b.out, "rmse_position_m"), 1e-12);
  EXPECT_GT(json_number(b.out, "rmse_position_m"), 0.05);  // z starts 0.1 m off Lemniscate A's -1.1
}

TEST(Simulate, APlatformPoolsTheControllersEntriesForATrajectoryItDoesNotList) {
  // #18.6: a trajectory file flies on a paper platform: NR's eight Table II entries pooled into
  // one lognormal, the mixture's mean 0.8825 ms and std sqrt(mean(std^2 + mean^2) - mean^2).
  const std::string traj = scratch_path("simulate_platform_traj.csv");
  write_text(traj, "t,x,y,z,yaw\n0,0.8,0,-1.3,0\n10,0.5,0,-1.3,0\n");
  const auto r = nrtrack("simulate -t " + traj + " --platform paper-blimp-laptop --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_CONTAINS(r.out, "\"model\":\"lognormal 0.8825 +- 0.1026 ms, blocking\"");
  EXPECT_CONTAINS(r.out, "paper-blimp-laptop.yaml: the 8 entries of 'nr' on 'blimp', pooled");
  // Entries that disagree cannot stand in for a trajectory they do not name.
  const std::string platform = scratch_path("simulate_platform_mixed.yaml");
  write_text(platform, "name: mixed\ncompute:\n  - {controller: nr, trajectory: circle_horz, model: fixed, fixed_ms: 1}\n"
                       "  - {controller: nr, trajectory: helix, model: lognormal, mean_ms: 1, std_ms: 0.1}\n");
  const auto bad = nrtrack("simulate -t " + traj + " --platform " + platform);
  EXPECT_EQ(bad.code, 2);
  EXPECT_CONTAINS(bad.err, "no compute entry for trajectory 'simulate_platform_traj', and the entries of controller 'nr'");
  // And the JSON names the configs that flew, not only the plugins.
  const auto p = nrtrack("simulate --plant blimp_flown --duration 1 --json");
  ASSERT_EQ(p.code, 0) << p.err;
  EXPECT_CONTAINS(p.out, "\"plant\":\"blimp\"");
  EXPECT_CONTAINS(p.out, "vehicles/blimp_flown.yaml\"");
}

}  // namespace
