// SPDX-License-Identifier: BSD-3-Clause
// catalogue_test.cpp — list(), make() by name, the error messages and the Options checks.
#include <nrtrack/trajectory/trajectory.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>

namespace nrtrack::trajectory {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const TrajectoryError& e) {
    return e.what();
  }
  return "(no TrajectoryError)";
}

TEST(Catalogue, ListsBothSetsWithThePapersNames) {
  const std::map<std::string, std::string> paper = {
      {"circle_horz", "Circle A"},       {"circle_vert", "Circle B"},     {"fig8_horz", "Lemniscate A"},
      {"fig8_vert_short", "Lemniscate B"}, {"fig8_vert_tall", "Lemniscate C"}, {"helix", "Helix A"},
      {"helix_spin", "Helix B"},         {"circle_horz_spin", "Circle C"}, {"sawtooth", "Sawtooth"},
      {"triangle", "Triangle"}};
  EXPECT_EQ(list("blimp").size(), 8u);
  EXPECT_EQ(list("quadrotor").size(), 10u);
  const auto all = list();
  ASSERT_EQ(all.size(), 18u);
  for (const Info& info : all) {
    ASSERT_TRUE(paper.count(info.name)) << info.name;
    EXPECT_NE(info.description.find(paper.at(info.name)), std::string::npos) << info.description;
    const auto tr = make(info.set, info.name);
    EXPECT_EQ(tr->name(), info.name);
    EXPECT_GT(tr->duration(), 0.0);
    EXPECT_LE(tr->track_begin(), tr->track_end());
    EXPECT_LE(tr->track_end(), tr->duration());
  }
  EXPECT_EQ(all.front().set, "blimp");
  EXPECT_EQ(all.back().set, "quadrotor");
}

TEST(Catalogue, UnknownNameListsTheKnownOnes) {
  EXPECT_EQ(error_of([] { make("blimp", "foo"); }),
            "unknown trajectory 'foo' for blimp; known: circle_horz, circle_vert, fig8_horz, fig8_vert_short, "
            "fig8_vert_tall, helix, helix_spin, circle_horz_spin");
  EXPECT_EQ(error_of([] { make("quadrotor", "sawtooth_2x"); }),
            "unknown trajectory 'sawtooth_2x' for quadrotor; known: circle_horz, circle_vert, fig8_horz, "
            "fig8_vert_short, fig8_vert_tall, helix, helix_spin, circle_horz_spin, sawtooth, triangle");
  // The blimp set has no sawtooth.
  EXPECT_NE(error_of([] { make("blimp", "sawtooth"); }).find("unknown trajectory 'sawtooth' for blimp"),
            std::string::npos);
}

TEST(Catalogue, UnknownSetListsTheKnownOnes) {
  EXPECT_EQ(error_of([] { make("boat", "circle_horz"); }), "unknown trajectory set 'boat'; known: blimp, quadrotor");
  EXPECT_EQ(error_of([] { list("boat"); }), "unknown trajectory set 'boat'; known: blimp, quadrotor");
  EXPECT_EQ(error_of([] { make("", "circle_horz"); }), "unknown trajectory set ''; known: blimp, quadrotor");
}

TEST(Catalogue, RejectsBadOptions) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double s : {0.0, -1.0, nan, std::numeric_limits<double>::infinity()}) {
    Options o;
    o.speed = s;
    EXPECT_NE(error_of([&] { make("quadrotor", "helix", o); }).find("speed must be a positive number"),
              std::string::npos)
        << s;
  }
  Options c;
  c.cushion_s = -1.0;
  EXPECT_NE(error_of([&] { make("quadrotor", "helix", c); }).find("cushion must be >= 0 s"), std::string::npos);
  Options p;
  p.start = Vec4{0.0, nan, 0.0, 0.0};
  EXPECT_NE(error_of([&] { make("blimp", "helix", p); }).find("start pose must be finite"), std::string::npos);
}

}  // namespace
}  // namespace nrtrack::trajectory
