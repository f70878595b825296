// `nrtrack simulate` end to end: the summary schema, determinism, logs, and failures.
#include "run_command.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>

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

}  // namespace
