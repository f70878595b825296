// SPDX-License-Identifier: BSD-3-Clause
// blimp_set_test.cpp — the eight blimp trajectories against docs/trajectories.md#blimp-set and
// docs/original-code.md#first-blimp-tick.
#include "trajectory_checks.hpp"

#include <nrtrack/trajectory/trajectory.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace nrtrack::trajectory {
namespace {

using testing::at;
using testing::Point;

constexpr double kPi = std::numbers::pi;

const std::vector<std::string>& blimp_names() {
  static const std::vector<std::string> names = {"circle_horz",    "circle_vert", "fig8_horz",
                                                 "fig8_vert_short", "fig8_vert_tall", "helix",
                                                 "helix_spin",     "circle_horz_spin"};
  return names;
}

Options from(double x, double y, double z, double yaw = 0.0) {
  Options o;
  o.start = Vec4{x, y, z, yaw};
  return o;
}

// docs/original-code.md#first-blimp-tick: NR lookahead sample m = 36 at dT = 0.033 from (0.8, 0, −1.3). The
// original's arrays were float32, hence 1e-6.
TEST(BlimpSet, CircleHorzMatchesTheSpecTestVector) {
  const auto tr = make("blimp", "circle_horz");
  const Point p = at(*tr, 36 * 0.033);
  const Vec4 r = {0.79110172, 0.11898765, -1.3, 0.0};
  const Vec4 v = {-0.01495243, 0.09941277, 0.0, 0.0};
  for (int i = 0; i < kOutputs; ++i) {
    EXPECT_NEAR(p.r[i], r[i], 1e-6) << i;
    EXPECT_NEAR(p.v[i], v[i], 1e-6) << i;
  }
}

TEST(BlimpSet, DefaultStartIsTheSimulatorStart) {
  const Point p = at(*make("blimp", "circle_horz"), 0.0);
  EXPECT_DOUBLE_EQ(p.r[0], 0.8);
  EXPECT_NEAR(p.r[1], 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(p.r[2], -1.3);
  EXPECT_DOUBLE_EQ(p.r[3], 0.0);
  const Point f = at(*make("blimp", "fig8_vert_short"), 0.0);
  EXPECT_DOUBLE_EQ(f.r[0], 0.8);
  EXPECT_DOUBLE_EQ(f.r[2], -1.3);
}

TEST(BlimpSet, DurationsIncludeTheThreeSecondHold) {
  const struct {
    const char* name;
    double tracking_s;
  } cases[] = {{"circle_horz", 50},     {"circle_vert", 45}, {"fig8_horz", 60},  {"fig8_vert_short", 60},
               {"fig8_vert_tall", 60},  {"helix", 60},       {"helix_spin", 60}, {"circle_horz_spin", 45}};
  for (const auto& c : cases) {
    const auto tr = make("blimp", c.name);
    EXPECT_DOUBLE_EQ(tr->duration(), c.tracking_s + 3.0) << c.name;
    EXPECT_DOUBLE_EQ(tr->track_begin(), 0.0) << c.name;
    EXPECT_DOUBLE_EQ(tr->track_end(), c.tracking_s) << c.name;
    EXPECT_TRUE(tr->smooth()) << c.name;
    EXPECT_EQ(tr->name(), c.name);
  }
  EXPECT_DOUBLE_EQ(make("blimp", "circle_horz")->duration(), 53.0);
  EXPECT_DOUBLE_EQ(make("blimp", "circle_horz_spin")->duration(), 48.0);
}

// Peak speeds of docs/trajectories.md#blimp-set (printed to 4 digits).
TEST(BlimpSet, PeakSpeedsMatchTheSpecTable) {
  struct Peaks {
    double speed = 0, xy = 0, x = 0, y = 0, z = 0, yaw = 0;
  };
  const auto peaks = [](const std::string& name) {
    const auto tr = make("blimp", name);
    Peaks pk;
    for (double t = 0; t < tr->track_end(); t += 0.01) {
      const Point p = at(*tr, t);
      pk.speed = std::max(pk.speed, testing::speed3(p.v));
      pk.xy = std::max(pk.xy, testing::planar_speed(p.v));
      pk.x = std::max(pk.x, std::abs(p.v[0]));
      pk.y = std::max(pk.y, std::abs(p.v[1]));
      pk.z = std::max(pk.z, std::abs(p.v[2]));
      pk.yaw = std::max(pk.yaw, std::abs(p.v[3]));
    }
    return pk;
  };
  EXPECT_NEAR(peaks("circle_horz").speed, 0.1005, 1e-4);
  EXPECT_NEAR(peaks("circle_vert").speed, 0.1077, 1e-4);
  EXPECT_NEAR(peaks("fig8_horz").x, 0.1257, 1e-4);
  EXPECT_NEAR(peaks("fig8_horz").y, 0.0628, 1e-4);
  EXPECT_NEAR(peaks("fig8_vert_short").x, 0.0628, 1e-4);
  EXPECT_NEAR(peaks("fig8_vert_short").z, 0.1257, 1e-4);
  EXPECT_NEAR(peaks("fig8_vert_tall").x, 0.0838, 1e-4);
  EXPECT_NEAR(peaks("fig8_vert_tall").z, 0.0419, 1e-4);
  EXPECT_NEAR(peaks("circle_horz_spin").speed, 0.1117, 1e-4);
  EXPECT_NEAR(peaks("circle_horz_spin").yaw, 0.418879, 1e-6);
  EXPECT_NEAR(peaks("helix").xy, 0.0524, 1e-4);
  EXPECT_NEAR(peaks("helix").z, 0.0419, 1e-4);
  EXPECT_EQ(peaks("helix").yaw, 0.0);
  EXPECT_NEAR(peaks("helix_spin").xy, 0.0524, 1e-4);
  EXPECT_NEAR(peaks("helix_spin").yaw, 0.314159, 1e-6);
}

TEST(BlimpSet, DerivativesAreExact) {
  for (const std::string& name : blimp_names()) {
    const auto tr = make("blimp", name);
    testing::expect_derivatives_match(*tr, 0.0, tr->track_end());
    testing::expect_derivatives_match(*make("blimp", name, from(-0.3, 0.5, -1.0)), 0.0, tr->track_end(), 50);
  }
}

TEST(BlimpSet, ReferenceIsContinuousIncludingTheHold) {
  for (const std::string& name : blimp_names()) {
    const auto tr = make("blimp", name);
    // Fastest output is the Circle C yaw at 0.42 rad/s: 1 ms steps move < 5e-4.
    EXPECT_LT(testing::largest_step(*tr, -1.0, tr->duration() + 1.0, 1e-3), 5e-4) << name;
    const Point before = at(*tr, tr->track_end() - 1e-9), after = at(*tr, tr->track_end());
    for (int i = 0; i < kOutputs; ++i) EXPECT_NEAR(before.r[i], after.r[i], 1e-8) << name;
  }
}

// Bug fix: the original held ṙ, r̈ at their last values for five of the eight.
TEST(BlimpSet, HoldHasZeroDerivativesForEveryTrajectory) {
  for (const std::string& name : blimp_names()) {
    const auto tr = make("blimp", name);
    const Point end = at(*tr, tr->track_end());
    for (double t : {tr->track_end(), tr->track_end() + 1.5, tr->duration(), tr->duration() + 10.0}) {
      const Point p = at(*tr, t);
      for (int i = 0; i < kOutputs; ++i) {
        EXPECT_EQ(p.r[i], end.r[i]) << name << " t = " << t;
        EXPECT_EQ(p.v[i], 0.0) << name << " t = " << t;
        EXPECT_EQ(p.a[i], 0.0) << name << " t = " << t;
      }
    }
    const Point start = at(*tr, 0.0), early = at(*tr, -2.0);
    for (int i = 0; i < kOutputs; ++i) {
      EXPECT_EQ(early.r[i], start.r[i]) << name;
      EXPECT_EQ(early.v[i], 0.0) << name;
    }
  }
}

TEST(BlimpSet, EndOfTrackValues) {
  // One full lap each: Circle A and Circle C end where they started; 3 yaw turns = 6π.
  const Point a = at(*make("blimp", "circle_horz"), 50.0);
  EXPECT_NEAR(a.r[0], 0.8, 1e-12);
  EXPECT_NEAR(a.r[1], 0.0, 1e-12);
  EXPECT_NEAR(at(*make("blimp", "circle_horz_spin"), 45.0).r[3], 6 * kPi, 1e-12);
  EXPECT_NEAR(at(*make("blimp", "helix_spin"), 60.0).r[3], 6 * kPi, 1e-12);
  // Circle B's 35 s period over 45 s: 9/7 laps.
  const Point b = at(*make("blimp", "circle_vert"), 45.0);
  const double a0 = std::atan2(-0.3, 0.8) + 2 * kPi * 45.0 / 35.0;
  EXPECT_NEAR(b.r[0], 0.6 * std::cos(a0), 1e-12);
  EXPECT_NEAR(b.r[2], -1.0 + 0.6 * std::sin(a0), 1e-12);
}

TEST(BlimpSet, CirclesAndHelicesTakeThePhaseOfTheStartAboutTheOrigin) {
  const Point q = at(*make("blimp", "circle_horz", from(0.0, 2.0, -1.0)), 0.0);
  EXPECT_NEAR(q.r[0], 0.0, 1e-12);
  EXPECT_NEAR(q.r[1], 0.8, 1e-12);  // the radius is imposed, the height is fixed
  EXPECT_DOUBLE_EQ(q.r[2], -1.3);
  EXPECT_NEAR(q.v[0], -0.8 * 2 * kPi / 50, 1e-12);  // counter-clockwise in x-y

  // Bug fix: y0 == 0, x0 < 0 is phase π (the original gave 0, a jump across the circle).
  for (const char* name : {"circle_horz", "circle_horz_spin", "helix", "helix_spin"}) {
    const Point p = at(*make("blimp", name, from(-0.8, 0.0, -1.3)), 0.0);
    const double radius = std::string(name).starts_with("helix") ? 0.5 : 0.8;
    EXPECT_NEAR(p.r[0], -radius, 1e-12) << name;
    EXPECT_NEAR(p.r[1], 0.0, 1e-12) << name;
  }

  // Circle B: phase atan2(z0 + 1, x0) about (x 0, z −1.0), y held at y0.
  const Point v = at(*make("blimp", "circle_vert", from(0.8, 0.25, -1.3)), 0.0);
  EXPECT_NEAR(v.r[0], 0.6 * 0.8 / std::hypot(0.8, 0.3), 1e-12);
  EXPECT_DOUBLE_EQ(v.r[1], 0.25);
  EXPECT_NEAR(v.r[2], -1.0 - 0.6 * 0.3 / std::hypot(0.8, 0.3), 1e-12);
  const Point w = at(*make("blimp", "circle_vert", from(-0.5, 0.0, -1.0)), 0.0);
  EXPECT_NEAR(w.r[0], -0.6, 1e-12);
  EXPECT_NEAR(w.r[2], -1.0, 1e-12);

  // Helix: z oscillates about z0, starting there and first moving down (NED +z).
  const Point h = at(*make("blimp", "helix", from(0.3, 0.4, -1.2)), 0.0);
  EXPECT_NEAR(h.r[0], 0.3, 1e-12);
  EXPECT_NEAR(h.r[1], 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(h.r[2], -1.2);
  EXPECT_GT(h.v[2], 0.0);
  EXPECT_NEAR(at(*make("blimp", "helix", from(0.3, 0.4, -1.2)), 15.0).r[2], -0.8, 1e-12);
}

TEST(BlimpSet, LemniscatesAreCentredOnTheStart) {
  const Options o = from(0.3, -0.2, -1.5, 0.7);
  const Point h = at(*make("blimp", "fig8_horz", o), 0.0);
  EXPECT_DOUBLE_EQ(h.r[0], 0.3);
  EXPECT_DOUBLE_EQ(h.r[1], -0.2);
  EXPECT_DOUBLE_EQ(h.r[2], -1.1);  // Lemniscate A flies at a fixed −1.1 m
  for (const char* name : {"fig8_vert_short", "fig8_vert_tall"}) {
    const Point p = at(*make("blimp", name, o), 0.0);
    EXPECT_DOUBLE_EQ(p.r[0], 0.3) << name;
    EXPECT_DOUBLE_EQ(p.r[1], -0.2) << name;
    EXPECT_DOUBLE_EQ(p.r[2], -1.5) << name;
  }
  // A quarter period in: Lemniscate B is at x0 + 0.6 (sin ωt = 1, sin 2ωt = 0).
  const Point q = at(*make("blimp", "fig8_vert_short", o), 15.0);
  EXPECT_NEAR(q.r[0], 0.9, 1e-12);
  EXPECT_NEAR(q.r[2], -1.5, 1e-12);
  const Point t = at(*make("blimp", "fig8_vert_tall", o), 15.0);
  EXPECT_NEAR(t.r[0], 0.3, 1e-12);
  EXPECT_NEAR(t.r[2], -1.1, 1e-12);
}

// As in the paper's code: the yaw reference starts at 0 whatever the start yaw.
TEST(BlimpSet, StartYawIsNotUsed) {
  for (const std::string& name : blimp_names()) {
    const Point p = at(*make("blimp", name, from(0.8, 0.0, -1.3, 1.2)), 0.0);
    EXPECT_EQ(p.r[3], 0.0) << name;
  }
}

TEST(BlimpSet, SpeedScalesTimeButNotTheHold) {
  for (const std::string& name : blimp_names()) {
    const auto one = make("blimp", name);
    Options o;
    o.speed = 2.0;
    const auto two = make("blimp", name, o);
    EXPECT_DOUBLE_EQ(two->track_end(), one->track_end() / 2) << name;
    EXPECT_DOUBLE_EQ(two->duration(), one->track_end() / 2 + 3.0) << name;
    for (double t = 0.0; t < two->track_end(); t += 0.37) {
      const Point a = at(*two, t), b = at(*one, 2 * t);
      for (int i = 0; i < kOutputs; ++i) {
        EXPECT_NEAR(a.r[i], b.r[i], 1e-12) << name;
        EXPECT_NEAR(a.v[i], 2 * b.v[i], 1e-12) << name;
        EXPECT_NEAR(a.a[i], 4 * b.a[i], 1e-12) << name;
      }
    }
  }
}

TEST(BlimpSet, NullOutputsAreAllowed) {
  const auto tr = make("blimp", "helix_spin");
  double r[4];
  tr->sample(12.0, r, nullptr, nullptr);
  EXPECT_NEAR(r[3], 2 * kPi * 3 * 12.0 / 60, 1e-12);
  double a[4];
  tr->sample(12.0, nullptr, nullptr, a);
  EXPECT_EQ(a[3], 0.0);
  tr->sample(12.0, nullptr, nullptr, nullptr);
}

}  // namespace
}  // namespace nrtrack::trajectory
