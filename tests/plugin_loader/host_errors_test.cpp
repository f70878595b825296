// SPDX-License-Identifier: BSD-3-Clause
// The host end to end with the test doubles: a plugin call that fails is one `error:` line naming
// the plugin and the function, exit 1 (a failed run); `bench` takes its vehicles from the
// plugins found and skips, with a message, the pairs a controller does not support.
#include "run_command.hpp"

#include <gtest/gtest.h>

namespace {

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << "in: " << (haystack)

const std::string kDoubles = std::string("--plugin-dir ") + NRTRACK_DOUBLE_PLUGIN_DIR + " ";

TEST(HostErrors, AFailingJacobianIsOneErrorLineNamingThePlugin) {
  const auto r = nrtrack(kDoubles + "model eval --vehicle failing_vehicle --vehicle-set fail=jvp");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "error: vehicle 'failing_vehicle': jacobian failed (returned 1)\n");
  EXPECT_EQ(r.out, "");
}

TEST(HostErrors, APlantCallThatFailsStopsTheSimulation) {
  const std::string run = kDoubles + "-q simulate --vehicle failing_vehicle --controller "
                                     "throwing_controller --duration 1 --vehicle-set fail=";
  const auto f = nrtrack(run + "f");
  EXPECT_EQ(f.code, 1);
  EXPECT_EQ(f.err, "error: vehicle 'failing_vehicle': f failed (returned 1)\n");
  const auto limits = nrtrack(run + "input_limits");
  EXPECT_EQ(limits.code, 1);
  EXPECT_EQ(limits.err, "error: vehicle 'failing_vehicle': input_limits failed (returned 1)\n");
  const auto fine = nrtrack(run + "none");
  EXPECT_EQ(fine.code, 0) << fine.err;
}

TEST(HostErrors, AControllerWhosePeriodThrowsIsNamed) {
  const auto r = nrtrack(kDoubles + "-q simulate --vehicle failing_vehicle --controller "
                                    "throwing_controller --set throw_in=period --duration 1");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err, "error: controller 'throwing_controller': period gave nan s\n");
}

// #21.9: a plugin with a NULL version or an absurd size is skipped with a warning naming its
// file, as an ABI mismatch is; listing and evaluating the others still work.
TEST(HostErrors, ABadDescriptorIsSkippedWithAWarningNamingTheFile) {
  const std::string broken = std::string("--plugin-dir ") + NRTRACK_BROKEN_PLUGIN_DIR + " ";
  const auto list = nrtrack(broken + "plugins --json");
  EXPECT_EQ(list.code, 0) << list.err;
  EXPECT_CONTAINS(list.err, "libbroken_null_version.so: the descriptor has no version string");
  EXPECT_CONTAINS(list.err, "libbroken_huge_vehicle.so: vehicle claims nx = 1000000 states");
  EXPECT_EQ(list.out.find("versionless"), std::string::npos) << list.out;
  EXPECT_EQ(list.out.find("(null)"), std::string::npos) << list.out;
  const auto eval = nrtrack(broken + "model eval --vehicle huge");
  EXPECT_EQ(eval.code, 2) << eval.err;
  EXPECT_CONTAINS(eval.err, "error: unknown vehicle 'huge'");
  EXPECT_EQ(eval.err.find("bad_alloc"), std::string::npos) << eval.err;
}

TEST(Bench, BenchesEveryVehicleFoundAndSkipsUnsupportedPairs) {
  const auto r = nrtrack(kDoubles + "bench --controller throwing_controller --controller fbl "
                                    "--steps 5 --warmup 0 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* v : {"blimp", "quadrotor", "failing_vehicle"})  // the double too
    EXPECT_CONTAINS(r.out, "{\"vehicle\":\"" + std::string(v) +
                               "\",\"controller\":\"throwing_controller\"");
  EXPECT_CONTAINS(r.err, "bench: skipping fbl on failing_vehicle: it supports ");
  EXPECT_EQ(r.out.find("\"vehicle\":\"failing_vehicle\",\"controller\":\"fbl\""), std::string::npos);
}

TEST(Bench, AControllerTriedByDefaultThatRefusesTheVehicleIsSkipped) {
  // nr has no config for the double and its defaults lack the gains: skipped, not fatal...
  const auto r = nrtrack(kDoubles + "bench --vehicle failing_vehicle --steps 5 --warmup 0 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_CONTAINS(r.err, "bench: skipping nr on failing_vehicle: ");
  EXPECT_CONTAINS(r.out, "\"vehicle\":\"failing_vehicle\",\"controller\":\"throwing_controller\"");
  // ...unless the user named it.
  const auto named = nrtrack(kDoubles + "bench --vehicle failing_vehicle --controller nr --steps 5");
  EXPECT_EQ(named.code, 2);
  EXPECT_CONTAINS(named.err, "controller 'nr' refused its parameters");
}

}  // namespace
