// SPDX-License-Identifier: BSD-3-Clause
// tune_test.cpp — `nrtrack tune`: sweep points are the single runs they name, the stable
// interval of a plant with an analytic stability limit is found within one grid step, results do
// not depend on --jobs or sharding, nothing computed from a failed point is printed as a number,
// and the optimiser improves a mismatched quadrotor with a config that reproduces its figure.
#include "run_command.hpp"

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace {

using Json = nlohmann::ordered_json;

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << "in: " << (haystack)

Json json_of(const std::string& args, int expected_code = 0) {
  const auto r = nrtrack(args);
  EXPECT_EQ(r.code, expected_code) << args << "\n" << r.err;
  return r.out.empty() ? Json() : Json::parse(r.out);
}

const std::string kQuadSweep = "tune alpha --vehicle quadrotor -t circle_horz --from 0.01 --to 100 --points 17";

TEST(Tune, SweepPointsAreTheSingleRunsTheyName) {
  const Json sweep = json_of("tune alpha --vehicle quadrotor -t circle_horz -t helix --from 0.5 "
                             "--to 2 --points 3 --json");
  ASSERT_EQ(sweep["points"].size(), 3u);
  for (const auto& p : sweep["points"]) {
    ASSERT_EQ(p["runs"].size(), 2u);
    double mean = 0;
    for (const auto& run : p["runs"]) {
      std::string alpha;
      for (const auto& a : p["alpha"]) alpha += (alpha.empty() ? "" : ",") + std::to_string(a.get<double>());
      // %f text differs from the exact text tune passes in the last digits: compare loosely
      // here and exactly through the written config below.
      const Json single = json_of("simulate --vehicle quadrotor -t " + run["trajectory"].get<std::string>() +
                                  " --set alpha=" + alpha + " --json");
      EXPECT_NEAR(run["rmse_position_clipped_m"].get<double>(),
                  single["metrics"]["rmse_position_clipped_m"].get<double>(), 1e-9);
      mean += run["rmse_position_clipped_m"].get<double>() / 2;
    }
    EXPECT_EQ(p["status"], "stable");
    EXPECT_DOUBLE_EQ(p["rmse_position_clipped_m"].get<double>(), mean);
    EXPECT_DOUBLE_EQ(p["objective"].get<double>(), mean);
  }
}

TEST(Tune, FailedPointsCarryNoFiguresAndTheSummaryBracketsTheBest) {
  const Json s = json_of(kQuadSweep + " --json");
  ASSERT_EQ(s["points"].size(), 17u);
  // The 0.01 point (the 188 m RMSE of old) is no result: null figures and a reason.
  const Json& first = s["points"][0];
  EXPECT_NE(first["status"], "stable");
  EXPECT_TRUE(first["rmse_position_m"].is_null());
  EXPECT_TRUE(first["objective"].is_null());
  EXPECT_TRUE(first["reason"].is_string());
  ASSERT_TRUE(s["stable_interval"].is_array()) << s.dump();
  const double lo = s["stable_interval"][0], hi = s["stable_interval"][1];
  const double best = s["best_scale"];
  EXPECT_LE(lo, 1.0);
  EXPECT_GE(hi, 1.0);  // the paper's config is stable
  EXPECT_LE(lo, best);
  EXPECT_GE(hi, best);
  EXPECT_LE(s["plateau"][0].get<double>(), best);
  EXPECT_GE(s["plateau"][1].get<double>(), best);
  for (const auto& p : s["points"]) {
    const double x = p["scale"];
    if (x >= lo && x <= hi) {
      EXPECT_EQ(p["status"], "stable") << x;
      EXPECT_LE(s["best_objective"].get<double>(), p["objective"].get<double>());
    }
  }
  // Instability on both sides, as the paper's Fig. 2 says.
  EXPECT_GT(lo, 0.01);
  EXPECT_LT(hi, 100.0);
}

TEST(Tune, NoStablePointIsSaidAndExitsOne) {
  const auto r = nrtrack("tune alpha --vehicle quadrotor -t circle_horz --from 0.001 --to 0.002 --points 2 --json");
  EXPECT_EQ(r.code, 1);
  EXPECT_CONTAINS(r.err, "error: no stable point in the grid");
  const Json s = Json::parse(r.out);
  EXPECT_TRUE(s["stable_interval"].is_null());
  EXPECT_TRUE(s["plateau"].is_null());
  EXPECT_TRUE(s["best_scale"].is_null());
  for (const auto& p : s["points"]) EXPECT_TRUE(p["rmse_position_clipped_m"].is_null());
}

TEST(Tune, APointThatCannotBeConfiguredIsReportedAndTheRestGoOn) {
  // The quadrotor's predictor steps 0.1 s: a 0.04 s lookahead (0 steps) is refused by nr.
  const Json s = json_of("tune lookahead --vehicle quadrotor -t circle_horz --from 0.04 --to 0.8 --points 3 --json");
  ASSERT_EQ(s["points"].size(), 3u);
  EXPECT_EQ(s["points"][0]["status"], "invalid");
  EXPECT_CONTAINS(s["points"][0]["reason"].get<std::string>(), "predictor_step_s");
  EXPECT_EQ(s["points"][2]["status"], "stable");
  EXPECT_TRUE(s["best_lookahead_s"].is_number());
}

// One tick of NR (alpha on the inputs, one Euler step over T) on x' = -a x + b u sampled every
// dt with the command held: u+ = u + dt alpha (r - (1 - aT) x - bT u) / (bT), x+ = p x + g u+.
double spectral_radius(double alpha, double a, double b, double T, double dt) {
  const double p = std::exp(-a * dt), g = b / a * (1 - p);
  const double c = alpha * dt / (b * T), c1 = -c * (1 - a * T), c2 = 1 - c * b * T;
  Eigen::Matrix2d m;
  m << p + g * c1, g * c2, c1, c2;
  return m.eigenvalues().cwiseAbs().maxCoeff();
}

TEST(Tune, StableIntervalOfAFirstOrderPlantMatchesItsEigenvalues) {
  const double a = 1, b = 1, T = 0.5, dt = 0.01;
  double lo = 1, hi = 1000;  // rho(lo) < 1 < rho(hi)
  ASSERT_LT(spectral_radius(lo, a, b, T, dt), 1);
  ASSERT_GT(spectral_radius(hi, a, b, T, dt), 1);
  for (int i = 0; i < 60; ++i) {
    const double mid = std::sqrt(lo * hi);
    (spectral_radius(mid, a, b, T, dt) < 1 ? lo : hi) = mid;
  }
  const double limit = lo;  // alpha at which the loop loses stability (about 2/dt here)
  const std::string config = std::string(NRTRACK_SOURCE_DIR) + "/tests/tune/nr-first-order.yaml";
  // Config alpha 10; scales 1 to 40 on 31 geometric points (steps of 13 %).
  const Json s = json_of("--plugin-dir " + std::string(NRTRACK_TUNE_PLUGIN_DIR) +
                         " tune alpha --vehicle first_order --config " + config +
                         " -t circle_horz --from 1 --to 40 --points 31 --json");
  ASSERT_TRUE(s["stable_interval"].is_array()) << s.dump();
  const double found = 10 * s["stable_interval"][1].get<double>();
  const double step = std::pow(40.0, 1.0 / 30);
  EXPECT_LE(found, limit * step) << "analytic limit " << limit;
  EXPECT_GE(found, limit / step) << "analytic limit " << limit;
  // Above it every point diverges.
  for (const auto& p : s["points"]) {
    if (10 * p["scale"].get<double>() > limit * step) {
      EXPECT_EQ(p["status"], "diverged");
    }
  }
}

TEST(Tune, JobsAndShardsGiveIdenticalResults) {
  const std::string sweep = "tune map --vehicle quadrotor -t circle_horz --from 0.1 --to 10 --points 5 "
                            "--t-from 0.3 --t-to 1.5 --t-points 3";
  const auto one = nrtrack(sweep + " --json --jobs 1");
  const auto two = nrtrack(sweep + " --json --jobs 2");
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  std::string parts;
  for (int i = 1; i <= 3; ++i) {
    const std::string p = scratch_path("tune_part" + std::to_string(i) + ".json");
    ASSERT_EQ(nrtrack(sweep + " --shard " + std::to_string(i) + "/3 --out " + p).code, 0);
    parts += " " + p;
  }
  const auto merged = nrtrack("tune merge" + parts + " --json");
  ASSERT_EQ(merged.code, 0) << merged.err;
  EXPECT_EQ(merged.out, one.out);
  const Json m = Json::parse(merged.out);
  EXPECT_EQ(m["points"].size(), 15u);
  EXPECT_EQ(m["rows"].size(), 3u);
  // A part of another sweep is refused.
  const std::string other = scratch_path("tune_other.json");
  ASSERT_EQ(nrtrack("tune alpha --vehicle quadrotor -t helix --points 2 --shard 1/1 --out " + other).code, 0);
  const auto mixed = nrtrack("tune merge " + scratch_path("tune_part1.json") + " " + other);
  EXPECT_EQ(mixed.code, 2);
  EXPECT_CONTAINS(mixed.err, "from another job");
}

TEST(Tune, OptimizerImprovesAMismatchedQuadrotorAndItsConfigReproducesIt) {
  const std::string written = scratch_path("tune_optimized.yaml");
  std::filesystem::remove(written);
  const Json r = json_of("tune alpha --vehicle quadrotor --plant quadrotor_hw -t circle_horz "
                         "-t fig8_horz -t helix --optimize --with-lookahead --max-evals 60 "
                         "--write " + written + " --json");
  const Json& o = r["optimized"];
  ASSERT_TRUE(o["objective"].is_number()) << r.dump();
  EXPECT_LT(o["objective"].get<double>(), 0.8 * o["baseline_objective"].get<double>());
  EXPECT_LE(o["evaluations"].get<int>(), 60);
  EXPECT_EQ(o["path"].size(), o["evaluations"].get<size_t>());
  double mean = 0;
  for (const char* t : {"circle_horz", "fig8_horz", "helix"}) {
    const Json run = json_of("simulate --vehicle quadrotor --plant quadrotor_hw -t " + std::string(t) +
                             " --config " + written + " --json");
    mean += run["metrics"]["rmse_position_clipped_m"].get<double>() / 3;
  }
  EXPECT_DOUBLE_EQ(mean, o["objective"].get<double>());
}

TEST(Tune, AlphaMatrixWithTheConfigOnItsDiagonalFliesTheSameRun) {
  const Json vec = json_of("simulate --vehicle quadrotor -t helix --json");
  const Json mat = json_of("simulate --vehicle quadrotor -t helix --set "
                           "alpha_matrix=20,0,0,0,0,30,0,0,0,0,30,0,0,0,0,30 --json");
  EXPECT_EQ(vec["metrics"], mat["metrics"]);
  const Json cross = json_of("simulate --vehicle quadrotor -t helix --set "
                             "alpha_matrix=20,0,0,0,0,30,3,0,0,3,30,0,0,0,0,30 --json");
  EXPECT_NE(vec["metrics"], cross["metrics"]);
  const auto bad = nrtrack("simulate --vehicle quadrotor --set alpha_matrix=1,2,3");
  EXPECT_EQ(bad.code, 2);
  EXPECT_CONTAINS(bad.err, "key 'alpha_matrix'");
  EXPECT_CONTAINS(bad.err, "expected 16 values (4 x 4, row-major), got 3");
}

TEST(Tune, PlotsAndCsvAreWritten) {
  const std::string svg = scratch_path("tune_alpha.svg"), csv = scratch_path("tune_alpha.csv");
  const auto r = nrtrack(kQuadSweep + " --plot " + svg + " --csv " + csv);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string picture = slurp(svg);
  EXPECT_CONTAINS(picture, "<svg");
  EXPECT_CONTAINS(picture, "plateau");
  EXPECT_CONTAINS(picture, "diverged");
  const std::string table = slurp(csv);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 18);  // header + 17 points
  const std::string map = scratch_path("tune_map.html");
  ASSERT_EQ(nrtrack("tune map --vehicle quadrotor -t circle_horz --points 3 --t-points 2 --plot " + map).code, 0);
  EXPECT_CONTAINS(slurp(map), "RMSE");
}

// Bad tune options are rows of the CLI contract table (tests/cli/contract_test.cpp).

}  // namespace
