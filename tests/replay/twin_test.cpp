// SPDX-License-Identifier: BSD-3-Clause
// twin_test.cpp — `replay LOG --twin` end to end: the twin of a simulated flight recovers the
// conditions it flew in and its RMSE; the twin of a paper flight stands beside it, deterministic;
// another controller flies the same conditions.
#include "../cli/run_json.hpp"
#include "four_state_log.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using Json = nlohmann::json;

std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  size_t p = 0;
  while (p < text.size()) {
    size_t used = 0;
    out.push_back(std::stod(text.substr(p), &used));
    p += used + 1;
  }
  return out;
}

// A blimp flight as the paper's flew, simulated: nominal model, the fitted plant, the hardware
// config, the laptop's compute times, a known wind and gust level.
std::string simulated_flight(const std::string& name, double gust) {
  const std::string log = scratch_path(name);
  const auto r = nrtrack("simulate -t circle_horz --plant blimp_flown --config nr-blimp-hardware "
                         "--wind 0.004,-0.002,0.02 --gust " + std::to_string(gust) +
                         " --input-delay 50 --platform paper-blimp-laptop --seed 3 --log " + log);
  EXPECT_EQ(r.code, 0) << r.err;
  return log;
}

TEST(Twin, OfASimulatedFlightRecoversItsConditionsAndItsRmse) {
  // Without gusts the steady force is the wind to 2e-4 N per axis and no gust is seen; the twin
  // then flies the flight within 3 %.
  const Json calm = json_of(nrtrack("replay " + simulated_flight("twin_calm.csv", 0) + " --twin --json"));
  const auto wind = numbers(calm["twin"]["estimated"]["wind"].get<std::string>());
  ASSERT_EQ(wind.size(), 3u);
  EXPECT_NEAR(wind[0], 0.004, 2e-4);
  EXPECT_NEAR(wind[1], -0.002, 2e-4);
  EXPECT_NEAR(wind[2], 0.02, 2e-4);
  EXPECT_LT(calm["twin"]["estimated"]["gust"].get<double>(), 5e-4);
  EXPECT_NEAR(calm["twin_ratio"]["rmse_blimp"].get<double>(), 1.0, 0.03);
  // With gusts of 0.005 N the level is recovered within 25 %, the RMSE within 10 % (another
  // gust realisation flies in the twin).
  const Json gusty = json_of(nrtrack("replay " + simulated_flight("twin_gusty.csv", 0.005) + " --twin --json"));
  EXPECT_NEAR(gusty["twin"]["estimated"]["gust"].get<double>(), 0.005, 0.00125);
  EXPECT_NEAR(gusty["twin_ratio"]["rmse_blimp"].get<double>(), 1.0, 0.1);
}

TEST(Twin, OfAPaperFlightStandsBesideItAndIsDeterministic) {
  const std::string log = std::string(NRTRACK_TEST_DATA_DIR) + "/blimp/official_NR_CH.log";
  const auto a = nrtrack("replay " + log + " --twin --json");
  const Json j = json_of(a);
  ASSERT_FALSE(j.is_discarded()) << a.out;
  const Json& twin = j["twin"];
  EXPECT_EQ(twin["controller"], "nr");
  EXPECT_EQ(twin["paper"]["rule"], "docs/replay.md#blimp-rmse-rule");
  EXPECT_NE(twin["configs"]["plant"].get<std::string>().find("blimp_flown.yaml"), std::string::npos);
  EXPECT_NE(twin["configs"]["controller"].get<std::string>().find("nr-blimp-hardware.yaml"), std::string::npos);
  EXPECT_EQ(twin["estimated"]["held_rows"], 207);  // rows repeating the previous one in this log
  const double ratio = j["twin_ratio"]["rmse_blimp"].get<double>();
  EXPECT_GT(ratio, 0.8);
  EXPECT_LT(ratio, 1.25);
  EXPECT_NEAR(ratio, twin["paper"]["rmse_blimp"].get<double>() / j["paper"]["rmse_blimp"].get<double>(), 1e-9);
  EXPECT_EQ(nrtrack("replay " + log + " --twin --json").out, a.out);  // same log, same twin
  // The table shows both and the ratio.
  const auto table = nrtrack("replay " + log + " --twin");
  EXPECT_NE(table.out.find("flight twin"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("twin/flight"), std::string::npos) << table.out;
  // An override replaces what was estimated, and says so.
  const Json still = json_of(nrtrack("replay " + log + " --twin --twin-set gust=0 --twin-set wind=0,0,0 --json"));
  EXPECT_EQ(still["twin"]["overridden"], Json::array({"gust", "wind"}));
  EXPECT_LT(still["twin"]["paper"]["rmse_blimp"].get<double>(), twin["paper"]["rmse_blimp"].get<double>());
}

TEST(Twin, ThePlotDrawsTheTwinOverTheFlight) {
  const std::string log = std::string(NRTRACK_TEST_DATA_DIR) + "/blimp/official_FBL_CH.log", svg = scratch_path("twin_plot.svg");
  const auto r = nrtrack("replay " + log + " --twin --plot " + svg);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = slurp(svg);
  EXPECT_NE(text.find(">twin (fbl)<"), std::string::npos);
  // The inputs keep to their limits: the logged spikes are counted, not drawn to scale.
  EXPECT_NE(text.find(">fx (2 beyond the axis, to 0.0705)<"), std::string::npos);
}

TEST(Twin, AnotherControllerFliesTheSameConditions) {
  const std::string log = std::string(NRTRACK_TEST_DATA_DIR) + "/blimp/official_NR_CH.log";
  const Json own = json_of(nrtrack("replay " + log + " --twin --json"));
  const Json fbl = json_of(nrtrack("replay " + log + " --twin --controller fbl --json"));
  EXPECT_EQ(fbl["twin"]["controller"], "fbl");
  EXPECT_EQ(fbl["twin"]["estimated"]["wind"], own["twin"]["estimated"]["wind"]);
  // FBL computes as the laptop's Table II says, not with NR's logged times.
  EXPECT_NE(fbl["twin"]["estimated"]["compute"].get<std::string>().find("paper-blimp-laptop"), std::string::npos);
  EXPECT_GT(fbl["twin"]["paper"]["rmse_blimp"].get<double>(), own["twin"]["paper"]["rmse_blimp"].get<double>());
}

// A quadrotor flight logged as the paper's loggers do, x, y, z and yaw alone: the twin fits the
// velocities and the attitude to its first window (docs/identify.md) and flies the flight again.
TEST(Twin, OfAFourStateQuadrotorLogFitsTheStatesItLacks) {
  const std::string full = scratch_path("twin_quad_full.csv"), four = scratch_path("twin_quad_four.csv");
  const auto sim = nrtrack("simulate --vehicle quadrotor_hw -t circle_horz --input-delay 50 --seed 5 --log " + full);
  ASSERT_EQ(sim.code, 0) << sim.err;
  write_four_state_log(full, four);
  const Json j = json_of(nrtrack("replay " + four + " --twin --json"));
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["twin"]["estimated"]["fitted_states"], Json::array({"vx", "vy", "vz", "phi", "theta"}));
  EXPECT_EQ(j["twin"]["estimated"]["start_row"], 0);
  EXPECT_NEAR(j["twin_ratio"]["rmse_position_m"].get<double>(), 1.0, 0.03);
  EXPECT_NEAR(j["twin_ratio"]["rmse_quad_clipped"].get<double>(), 1.0, 0.05);
  // The full log's own twin, for comparison: the same flight, the same plant (the log's).
  const Json own = json_of(nrtrack("replay " + full + " --twin --json"));
  EXPECT_NEAR(own["twin_ratio"]["rmse_position_m"].get<double>(), 1.0, 0.02);
}

}  // namespace
