// SPDX-License-Identifier: BSD-3-Clause
// quadrotor_set_test.cpp — the ten quadrotor trajectories against docs/trajectories.md#quadrotor-set.
#include "trajectory_checks.hpp"

#include <nrtrack/trajectory/trajectory.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace nrtrack::trajectory {
namespace {

using testing::at;
using testing::Point;

constexpr double kPi = std::numbers::pi;
constexpr double kOmega = 2 * kPi / 13.0;
constexpr Vec4 kHover = {0.0, 0.0, -0.6, 0.0};

const std::vector<std::string> kSmooth = {"circle_horz", "circle_vert",    "fig8_horz",  "fig8_vert_short",
                                          "fig8_vert_tall", "helix",       "helix_spin", "circle_horz_spin"};
const std::vector<std::string> kPiecewise = {"sawtooth", "triangle"};

std::vector<std::string> all_names() {
  std::vector<std::string> v = kSmooth;
  v.insert(v.end(), kPiecewise.begin(), kPiecewise.end());
  return v;
}

Options speed(double s) {
  Options o;
  o.speed = s;
  return o;
}

void expect_hover(const Trajectory& tr, double t) {
  const Point p = at(tr, t);
  for (int i = 0; i < kOutputs; ++i) {
    // After a yawing flight the hover faces heading 0 in whole turns (4 pi after two turns),
    // so the continuous yaw does not jump back.
    const double turns = i == 3 ? std::round(p.r[i] / (2 * M_PI)) : 0.0;
    EXPECT_NEAR(p.r[i] - 2 * M_PI * turns, kHover[i], 1e-12) << tr.name() << " t = " << t;
    EXPECT_EQ(p.v[i], 0.0) << tr.name() << " t = " << t;
    EXPECT_EQ(p.a[i], 0.0) << tr.name() << " t = " << t;
  }
}

// Position at flight phase τ (t = cushion + τ).
Vec4 r_at(const Trajectory& tr, double tau) { return at(tr, tr.track_begin() + tau).r; }

void expect_vec_near(const Vec4& a, const Vec4& b, double tol, const std::string& what) {
  for (int i = 0; i < kOutputs; ++i) EXPECT_NEAR(a[i], b[i], tol) << what << " output " << i;
}

TEST(QuadrotorSet, HoverCushionsBeforeAndAfterTheFlight) {
  for (const std::string& name : all_names()) {
    const auto tr = make("quadrotor", name);
    EXPECT_DOUBLE_EQ(tr->track_begin(), 8.0) << name;
    EXPECT_DOUBLE_EQ(tr->track_end(), 38.0) << name;
    EXPECT_DOUBLE_EQ(tr->duration(), 46.0) << name;
    for (double t : {-1.0, 0.0, 3.0, 7.999, 8.0}) expect_hover(*tr, t);
    for (double t : {38.0, 40.0, 46.0, 100.0}) expect_hover(*tr, t);
    // The flight starts right after the cushion, at phase 0 (a real step from the hover point).
    const Point p = at(*tr, 8.0 + 1e-9);
    EXPECT_GT(std::abs(p.r[2] - kHover[2]), 0.05) << name;
  }
}

TEST(QuadrotorSet, CushionOption) {
  Options o;
  o.cushion_s = 5.0;
  const auto tr = make("quadrotor", "circle_horz", o);
  EXPECT_DOUBLE_EQ(tr->track_begin(), 5.0);
  EXPECT_DOUBLE_EQ(tr->track_end(), 35.0);
  EXPECT_DOUBLE_EQ(tr->duration(), 40.0);
  expect_hover(*tr, 5.0);
  expect_vec_near(at(*tr, 5.0 + 13.0 / 4).r, {0.0, 0.6, -0.7, 0.0}, 1e-12, "quarter lap");
  o.cushion_s = 0.0;
  const auto none = make("quadrotor", "circle_horz", o);
  EXPECT_DOUBLE_EQ(none->duration(), 30.0);
  expect_vec_near(at(*none, 1e-12).r, {0.6, 0.0, -0.7, 0.0}, 1e-9, "no cushion");
}

TEST(QuadrotorSet, ShapesAtQuarterPeriods) {
  const double q = 13.0 / 4, e = 13.0 / 8;
  const double s45 = std::sqrt(0.5);
  const auto r = [](const char* name, double tau) { return r_at(*make("quadrotor", name), tau); };
  expect_vec_near(r("circle_horz", 1e-12), {0.6, 0.0, -0.7, 0.0}, 1e-9, "circle_horz 0");
  expect_vec_near(r("circle_horz", q), {0.0, 0.6, -0.7, 0.0}, 1e-12, "circle_horz q");
  expect_vec_near(r("circle_vert", 1e-12), {0.35, 0.0, -0.75, 0.0}, 1e-9, "circle_vert 0");
  expect_vec_near(r("circle_vert", q), {0.0, 0.0, -1.1, 0.0}, 1e-12, "circle_vert q");
  expect_vec_near(r("fig8_horz", q), {0.0, 0.35, -0.8, 0.0}, 1e-12, "fig8_horz q");
  expect_vec_near(r("fig8_horz", e), {0.35, 0.35 * s45, -0.8, 0.0}, 1e-12, "fig8_horz e");
  expect_vec_near(r("fig8_vert_short", q), {0.0, 0.35, -0.8, 0.0}, 1e-12, "fig8_vert_short q");
  expect_vec_near(r("fig8_vert_short", e), {0.0, 0.35 * s45, -1.15, 0.0}, 1e-12, "fig8_vert_short e");
  expect_vec_near(r("fig8_vert_tall", q), {0.0, 0.0, -1.15, 0.0}, 1e-12, "fig8_vert_tall q");
  expect_vec_near(r("fig8_vert_tall", e), {0.0, 0.35, -0.8 - 0.35 * s45, 0.0}, 1e-12, "fig8_vert_tall e");
  expect_vec_near(r("helix", q), {0.0, 0.6, -1.1, 0.0}, 1e-12, "helix q");
  expect_vec_near(r("helix", 3 * q), {0.0, -0.6, -0.5, 0.0}, 1e-12, "helix 3q");
}

// Spin period 15 s (the DATA logs behind the paper), 0.41888 rad/s.
TEST(QuadrotorSet, SpinIsOneTurnPerFifteenSeconds) {
  for (const char* name : {"circle_horz_spin", "helix_spin"}) {
    const auto tr = make("quadrotor", name);
    EXPECT_NEAR(at(*tr, 8.0 + 15.0).r[3], 2 * kPi, 1e-12) << name;
    EXPECT_NEAR(at(*tr, 8.0 + 29.0).v[3], 0.41888, 1e-5) << name;
    EXPECT_NEAR(at(*tr, 8.0 + 29.0).r[3], 2 * kPi * 29 / 15, 1e-12) << name;
  }
  // Their paths are the unspun ones.
  for (double tau : {0.5, 4.0, 17.0}) {
    const Vec4 a = r_at(*make("quadrotor", "helix_spin"), tau), b = r_at(*make("quadrotor", "helix"), tau);
    const Vec4 c = r_at(*make("quadrotor", "circle_horz_spin"), tau), d = r_at(*make("quadrotor", "circle_horz"), tau);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(a[i], b[i]);
      EXPECT_EQ(c[i], d[i]);
    }
  }
}

// Peak reference speed and acceleration, docs/trajectories.md#quadrotor-set table (3 digits).
TEST(QuadrotorSet, PeakSpeedsAndAccelerationsMatchTheSpecTable) {
  const auto peaks = [](const std::string& name, double s) {
    const auto tr = make("quadrotor", name, speed(s));
    double v = 0, a = 0;
    for (double t = tr->track_begin() + 1e-6; t < tr->track_end(); t += 0.002) {
      const Point p = at(*tr, t);
      v = std::max(v, testing::speed3(p.v));
      a = std::max(a, testing::speed3(p.a));
    }
    return std::pair{v, a};
  };
  const struct {
    const char* name;
    double v1, a1, v2, a2;
  } table[] = {{"circle_horz", 0.290, 0.140, 0.580, 0.561},     {"circle_vert", 0.169, 0.082, 0.338, 0.327},
               {"fig8_horz", 0.378, 0.332, 0.757, 1.329},       {"fig8_vert_short", 0.378, 0.332, 0.757, 1.329},
               {"fig8_vert_tall", 0.378, 0.332, 0.757, 1.329},  {"helix", 0.324, 0.157, 0.648, 0.627}};
  for (const auto& row : table) {
    const auto [v1, a1] = peaks(row.name, 1.0);
    const auto [v2, a2] = peaks(row.name, 2.0);
    EXPECT_NEAR(v1, row.v1, 1e-3) << row.name;
    EXPECT_NEAR(a1, row.a1, 1e-3) << row.name;
    EXPECT_NEAR(v2, row.v2, 1e-3) << row.name;
    EXPECT_NEAR(a2, row.a2, 1e-3) << row.name;
  }
}

TEST(QuadrotorSet, DerivativesAreExactDuringTheFlight) {
  for (const std::string& name : kSmooth) {
    for (double s : {1.0, 2.0}) {
      const auto tr = make("quadrotor", name, speed(s));
      EXPECT_TRUE(tr->smooth()) << name;
      testing::expect_derivatives_match(*tr, tr->track_begin(), tr->track_end());
    }
  }
}

// "2x" is the same trajectory in half the time, every period included (xy, helix z, spin, legs).
TEST(QuadrotorSet, DoubleSpeedHalvesEveryPeriod) {
  for (const std::string& name : all_names()) {
    const auto one = make("quadrotor", name), two = make("quadrotor", name, speed(2.0));
    EXPECT_DOUBLE_EQ(two->duration(), 46.0) << name;  // the flight stays 30 s
    for (double tau = 0.013; tau < 15.0; tau += 0.29) {
      const Point a = at(*two, 8.0 + tau), b = at(*one, 8.0 + 2 * tau);
      for (int i = 0; i < kOutputs; ++i) {
        EXPECT_NEAR(a.r[i], b.r[i], 1e-12) << name << " tau " << tau;
        EXPECT_NEAR(a.v[i], 2 * b.v[i], 1e-12) << name << " tau " << tau;
        EXPECT_NEAR(a.a[i], 4 * b.a[i], 1e-12) << name << " tau " << tau;
      }
    }
  }
  EXPECT_NEAR(at(*make("quadrotor", "helix", speed(2.0)), 8.0 + 6.5 / 4).r[2], -1.1, 1e-12);
  EXPECT_NEAR(at(*make("quadrotor", "helix_spin", speed(2.0)), 8.0 + 7.5).r[3], 2 * kPi, 1e-12);
}

const std::vector<std::array<double, 2>> kSawtooth = {
    {0.0, 0.0},  {0.0, 0.4},  {0.4, -0.4},  {0.4, 0.4},  {0.4, -0.4}, {0.0, 0.4},
    {0.0, -0.4}, {-0.4, 0.4}, {-0.4, -0.4}, {-0.4, 0.4}, {0.0, -0.4}, {0.0, 0.0}};

TEST(QuadrotorSet, SawtoothReachesEachCornerAtItsSegmentTime) {
  for (double s : {1.0, 2.0}) {
    const auto tr = make("quadrotor", "sawtooth", speed(s));
    EXPECT_FALSE(tr->smooth());
    const double leg = 30.0 / (11.0 * s);
    const int legs = static_cast<int>(std::lround(30.0 / leg));  // 11 at 1x, 22 at 2x
    for (int k = 0; k <= legs; ++k) {
      const double t = std::clamp(8.0 + k * leg, 8.0 + 1e-12, 38.0 - 1e-12);
      const auto& c = kSawtooth[k % 11];
      expect_vec_near(at(*tr, t).r, {c[0], c[1], -0.7, 0.0}, 1e-9, "sawtooth corner " + std::to_string(k));
    }
    for (int k = 0; k < legs; ++k) {  // mid-leg: exact leg velocity, zero acceleration
      const auto& p = kSawtooth[k % 11];
      const auto& q = kSawtooth[k % 11 + 1];
      const Point m = at(*tr, 8.0 + (k + 0.5) * leg);
      expect_vec_near(m.r, {(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, -0.7, 0.0}, 1e-12, "sawtooth mid");
      expect_vec_near(m.v, {(q[0] - p[0]) / leg, (q[1] - p[1]) / leg, 0.0, 0.0}, 1e-12, "sawtooth rdot");
      expect_vec_near(m.a, {0.0, 0.0, 0.0, 0.0}, 0.0, "sawtooth rddot");
    }
  }
  // Leg speeds of the spec: 0.147 (0.4 m), 0.293 (0.8 m), 0.328 (diagonals) m/s at 1x.
  const auto tr = make("quadrotor", "sawtooth");
  const double leg = 30.0 / 11.0;
  EXPECT_NEAR(testing::planar_speed(at(*tr, 8.0 + 0.5 * leg).v), 0.147, 1e-3);
  EXPECT_NEAR(testing::planar_speed(at(*tr, 8.0 + 1.5 * leg).v), 0.328, 1e-3);
  EXPECT_NEAR(testing::planar_speed(at(*tr, 8.0 + 2.5 * leg).v), 0.293, 1e-3);
}

TEST(QuadrotorSet, TriangleIsEquilateralWithTenSecondSides) {
  const double h = 0.6 * std::sqrt(3.0) / 2;
  const std::array<std::array<double, 2>, 3> corners = {{{0.0, h / 2}, {0.3, -h / 2}, {-0.3, -h / 2}}};
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(std::hypot(corners[i][0] - corners[(i + 1) % 3][0], corners[i][1] - corners[(i + 1) % 3][1]),
                0.6, 1e-15);
  for (double s : {1.0, 2.0}) {
    const auto tr = make("quadrotor", "triangle", speed(s));
    EXPECT_FALSE(tr->smooth());
    const double leg = 10.0 / s;
    const int legs = static_cast<int>(std::lround(30.0 / leg));
    for (int k = 0; k <= legs; ++k) {
      const double t = std::clamp(8.0 + k * leg, 8.0 + 1e-12, 38.0 - 1e-12);
      const auto& c = corners[k % 3];
      expect_vec_near(at(*tr, t).r, {c[0], c[1], -0.7, 0.0}, 1e-9, "triangle corner " + std::to_string(k));
    }
    for (double tau = 0.25; tau < 30.0; tau += 0.5) {
      const Point p = at(*tr, 8.0 + tau);
      EXPECT_NEAR(testing::planar_speed(p.v), 0.06 * s, 1e-12);
      expect_vec_near(p.a, {0, 0, 0, 0}, 0.0, "triangle rddot");
    }
  }
}

TEST(QuadrotorSet, PiecewiseLinearRateIsExactBetweenCorners) {
  for (const std::string& name : kPiecewise) {
    const auto tr = make("quadrotor", name);
    const double leg = name == "sawtooth" ? 30.0 / 11 : 10.0;
    for (double tau = 0.1; tau < 30.0; tau += 0.1) {
      const double into = std::fmod(tau, leg);
      if (into < 1e-3 || leg - into < 1e-3) continue;  // skip the corners
      const double h = 1e-4;
      const Point p = at(*tr, 8.0 + tau), lo = at(*tr, 8.0 + tau - h), hi = at(*tr, 8.0 + tau + h);
      for (int i = 0; i < kOutputs; ++i) EXPECT_NEAR(p.v[i], (hi.r[i] - lo.r[i]) / (2 * h), 1e-9) << name;
    }
  }
}

TEST(QuadrotorSet, ContinuousDuringTheFlight) {
  for (const std::string& name : all_names()) {
    const auto tr = make("quadrotor", name, speed(2.0));
    // Fastest output: the 2x spin at 0.84 rad/s, so 1 ms steps move < 1e-3.
    EXPECT_LT(testing::largest_step(*tr, 8.0 + 1e-9, 38.0 - 1e-9, 1e-3), 1e-3) << name;
  }
}

TEST(QuadrotorSet, AStartPoseIsRefused) {
  // The quadrotor paths are fixed in space: a start pose cannot move them, and is said so rather
  // than ignored.
  Options o;
  o.start = Vec4{2.0, 2.0, -3.0, 1.0};
  for (const std::string& name : all_names()) {
    try {
      make("quadrotor", name, o);
      ADD_FAILURE() << name << ": a start pose was accepted";
    } catch (const TrajectoryError& e) {
      EXPECT_NE(std::string(e.what()).find("the quadrotor trajectories are fixed in space"), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace nrtrack::trajectory
