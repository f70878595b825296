// SPDX-License-Identifier: BSD-3-Clause
// suite_claims_test.cpp — the paper's findings, asserted on the shipped suites with the paper's
// platforms (docs/suites.md lists the measured figures).
#include "run_command.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <map>

namespace {

using Json = nlohmann::ordered_json;

Json suite(const std::string& args) {
  const auto r = nrtrack("simulate " + args + " --json");
  EXPECT_EQ(r.code, 0) << r.err;
  return Json::parse(r.out);
}

// runs by "trajectory speed" then controller
std::map<std::string, std::map<std::string, Json>> by_row(const Json& result) {
  std::map<std::string, std::map<std::string, Json>> rows;
  for (const auto& r : result["runs"])
    rows[r["trajectory"].get<std::string>() + " " + std::to_string(r["speed"].get<double>())]
        [r["controller"].get<std::string>()] = r;
  return rows;
}

double figure(const Json& run, const char* key) { return run["metrics"][key].get<double>(); }
double mean_us(const Json& run) { return run["compute"]["mean_us"].get<double>(); }

// Table I / II: NR lowest combined RMSE on every trajectory and the smallest compute; NMPC's
// 51-73 ms solves overrun the 40 ms period.
TEST(PaperClaims, BlimpNrTracksBestAtTheLeastComputeAndNmpcMissesDeadlines) {
  const Json result = suite("--suite paper-blimp --platform paper-blimp-laptop");
  const auto rows = by_row(result);
  ASSERT_EQ(rows.size(), 8u);
  for (const auto& [name, c] : rows) {
    ASSERT_EQ(c.size(), 3u) << name;
    for (const auto& [ctrl, run] : c) EXPECT_FALSE(run["diverged"].get<bool>()) << name << ctrl;
    EXPECT_LT(figure(c.at("nr"), "rmse_combined"), figure(c.at("nmpc"), "rmse_combined")) << name;
    EXPECT_LT(figure(c.at("nr"), "rmse_combined"), figure(c.at("fbl"), "rmse_combined")) << name;
    EXPECT_GT(c.at("nmpc")["compute"]["deadline_misses"].get<int>(), 0) << name;
    EXPECT_EQ(c.at("nr")["compute"]["deadline_misses"].get<int>(), 0) << name;
    EXPECT_LT(mean_us(c.at("nr")), mean_us(c.at("fbl"))) << name;
    EXPECT_LT(mean_us(c.at("fbl")), mean_us(c.at("nmpc"))) << name;
  }
  // The flights behind Table I rank the same way.
  std::map<std::string, std::map<std::string, double>> flown;
  for (const auto& f : result["flights"])
    flown[f["trajectory"]][f["controller"]] = f["replay"]["paper"]["rmse_blimp"].get<double>();
  ASSERT_EQ(flown.size(), 8u);
  for (const auto& [t, c] : flown) {
    EXPECT_LT(c.at("nr"), c.at("nmpc")) << t;
    EXPECT_LT(c.at("nr"), c.at("fbl")) << t;
  }
}

// Tables III / IV: NR's compute is 5.3-5.6x smaller; with delay compensation NMPC's clipped RMSE
// is at most NR's on most trajectories (measured: see docs/suites.md).
TEST(PaperClaims, QuadrotorNrComputesLeastAndNmpcClippedRmseIsLowerOnMost) {
  const Json result = suite("--suite paper-quadrotor --platform paper-quadrotor-rpi4");
  const auto rows = by_row(result);
  ASSERT_EQ(rows.size(), 20u);
  int nmpc_better = 0;
  for (const auto& [name, c] : rows) {
    ASSERT_EQ(c.size(), 2u) << name;
    EXPECT_FALSE(c.at("nr")["diverged"].get<bool>()) << name;
    EXPECT_FALSE(c.at("nmpc")["diverged"].get<bool>()) << name;
    EXPECT_LT(mean_us(c.at("nr")), mean_us(c.at("nmpc"))) << name;
    nmpc_better += figure(c.at("nmpc"), "rmse_position_clipped_m") <=
                   figure(c.at("nr"), "rmse_position_clipped_m");
  }
  std::printf("NMPC clipped RMSE <= NR's on %d of 20 quadrotor runs\n", nmpc_better);
  EXPECT_GE(nmpc_better, 11);
}

// Paper Sec. III-D: with the real-time limits removed and a 3 s lookahead NMPC tracks the blimp best.
TEST(PaperClaims, NmpcWithUnlimitedComputeAndALongHorizonBeatsNrOnTheBlimp) {
  const Json result = suite("--suite " + std::string(NRTRACK_SOURCE_DIR) + "/tests/suite/nmpc-unlimited.yaml");
  const auto rows = by_row(result);
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& [name, c] : rows)
    EXPECT_LT(figure(c.at("nmpc"), "rmse_combined"), figure(c.at("nr"), "rmse_combined")) << name;
}

}  // namespace
