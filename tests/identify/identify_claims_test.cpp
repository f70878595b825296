// SPDX-License-Identifier: BSD-3-Clause
// identify_claims_test.cpp — `nrtrack identify` on the 24 blimp flights behind Table I and the 19
// quadrotor flights: the shipped configs/vehicles/blimp_flown.yaml and quadrotor_flown.yaml are
// the command's output, byte for byte, the fit holds up on the trajectories it did not see, and
// the quadrotor twins on those refits land where docs/identify.md says (label paper_claims: about
// four minutes).
#include "../cli/run_command.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <string>

namespace {

using Json = nlohmann::json;

// `identify ARGS --out` into a scratch file, which must be the shipped configs/vehicles/SHIPPED
// byte for byte; the command's stdout.
std::string expect_shipped_output(const std::string& args, const std::string& shipped) {
  const std::string out = scratch_path("identify_" + shipped);
  const auto r = nrtrack("identify " + args + " --out " + out);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(out), slurp(std::string(NRTRACK_SOURCE_DIR) + "/configs/vehicles/" + shipped))
      << "regenerate it: nrtrack identify " << args << " --out configs/vehicles/" << shipped;
  return r.out;
}

TEST(IdentifyClaims, TheShippedFittedBlimpIsTheCommandsOutput) {
  expect_shipped_output("--suite paper-blimp --vehicle blimp", "blimp_flown.yaml");
}

TEST(IdentifyClaims, TheFitHoldsOnTheTrajectoriesItDidNotSee) {
  const auto r = nrtrack("identify --suite paper-blimp --vehicle blimp --holdout trajectory --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const Json fit = Json::parse(r.out);
  ASSERT_EQ(fit["flights"].size(), 24u);
  // The yaw channel: the hull answers about three times the nominal torque, with a seventh of the
  // nominal damping, about 75 ms late (docs/identify.md); every refit agrees to 10 %.
  for (const auto& q : fit["quantities"]) {
    const double v = q["fitted"].get<double>(), lo = q["held_out"]["min"].get<double>(),
                 hi = q["held_out"]["max"].get<double>();
    EXPECT_EQ(q["held_out"]["refits"].get<int>(), 8);
    EXPECT_LE(lo, v * 1.0001 + 1e-12) << q["name"];
    EXPECT_GE(hi, v * 0.9999 - 1e-12) << q["name"];
    if (q["name"] == "yaw_torque_gain") {
      EXPECT_NEAR(v, 2.9, 0.15);
      EXPECT_GT(lo, 0.9 * v);
      EXPECT_LT(hi, 1.1 * v);
    } else if (q["name"] == "damping[5]") {
      EXPECT_GT(v, 0.8e-4);
      EXPECT_LT(v, 1.6e-4);
    } else if (q["name"] == "delay") {
      EXPECT_GE(v, 0.05);
      EXPECT_LE(v, 0.1);
    }
  }
  // Held out, the fit still explains the yaw: the windows' RMS falls to under half the nominal
  // model's, and it is lower on at least 21 of the 24 flights (the three NR flights with almost
  // no yaw excitation are the exceptions).
  const double nominal = fit["residuals"]["nominal"]["yaw"].get<double>();
  EXPECT_LT(fit["residuals"]["held_out"]["yaw"].get<double>(), 0.5 * nominal);
  int better = 0;
  for (const auto& f : fit["flights"])
    better += f["rms_held_out"]["yaw"].get<double>() < f["rms_nominal"]["yaw"].get<double>() ? 1 : 0;
  EXPECT_GE(better, 21);
  // Every flight's net force points down (the flown blimp was heavy), more on the NR days.
  for (const auto& f : fit["flights"]) EXPECT_GT(f["force_n"][2].get<double>(), -0.01) << f["log"];
}

TEST(IdentifyClaims, TheQuadrotorFromItsFourStateLogs) {
  // The paper's quadrotor logs hold x, y, z, yaw: velocities and attitude start free in every
  // window. The mass against the Holybro thrust curve is the one the hover throttle implies
  // (2.05 - 2.33 kg, docs/identify.md), on every trajectory held out; the thrust's lag behind the
  // command is short (under 0.1 s, the delay held at the twins' 50 ms); the shipped
  // quadrotor_flown.yaml is the fit.
  const std::string refits = scratch_path("identify_quadrotor_refits");
  const Json fit = Json::parse(expect_shipped_output("--suite paper-quadrotor --holdout trajectory --json "
                                                    "--holdout-out " + refits, "quadrotor_flown.yaml"),
                               nullptr, false);
  ASSERT_TRUE(fit.is_object());
  ASSERT_EQ(fit["flights"].size(), 19u);
  for (const auto& q : fit["quantities"]) {
    EXPECT_EQ(q["held_out"]["refits"].get<int>(), 10) << q["name"];
    if (q["name"] == "mass") {
      EXPECT_GT(q["held_out"]["min"].get<double>(), 2.05);
      EXPECT_LT(q["held_out"]["max"].get<double>(), 2.33);
    } else if (q["name"] == "input_lag[0]") {
      // Weakly seen: the windows' cost is nearly flat along the lag (docs/identify.md), so the
      // refits spread over tens of ms; all of them short against the vehicle's motion.
      EXPECT_GE(q["held_out"]["min"].get<double>(), 0.01 - 1e-12);
      EXPECT_LT(q["held_out"]["max"].get<double>(), 0.1);
    } else if (q["name"] == "delay") {
      EXPECT_EQ(q["fitted"].get<double>(), 0.05);  // held: the twins' stated delay
    }
  }
  // The nominal 1.75 kg leaves the altitude to drift in every window; the fit without the
  // flight's trajectory cuts it on all 19 flights.
  EXPECT_LT(fit["residuals"]["held_out"]["z"].get<double>(), 0.3 * fit["residuals"]["nominal"]["z"].get<double>());
  for (const auto& f : fit["flights"])
    EXPECT_LT(f["rms_held_out"]["z"].get<double>(), f["rms_nominal"]["z"].get<double>()) << f["log"];

  // Each flight's twin on the vehicle identified without its trajectory (controller and plant):
  // the ratio of the clipped position RMSE, twin / flight (docs/identify.md, "Quadrotor twins").
  // The band [0.7, 1.4] holds 8 of the 19; every NR flight off the spin, sawtooth and
  // triangle trajectories is in it.
  int inside = 0, nr_inside = 0;
  for (const auto& f : fit["flights"]) {
    const std::string refit = refits + "/quadrotor-without-" + f["trajectory"].get<std::string>() + ".yaml";
    const Json twin = Json::parse(nrtrack("replay " + f["log"].get<std::string>() + " --twin --json --twin-set plant=" +
                                          refit + " --twin-set vehicle=" + refit).out, nullptr, false);
    ASSERT_TRUE(twin.is_object()) << f["log"];
    const double ratio = twin["twin_ratio"]["rmse_quad_clipped"].get<double>();
    const bool in_band = ratio >= 0.7 && ratio <= 1.4;
    inside += in_band ? 1 : 0;
    const std::string t = f["trajectory"].get<std::string>();
    if (f["controller"] == "nr" && t.find("spin") == std::string::npos && t != "sawtooth" && t != "triangle")
      nr_inside += in_band ? 1 : 0;
  }
  EXPECT_GE(inside, 8);
  EXPECT_EQ(nr_inside, 6);
}

}  // namespace
