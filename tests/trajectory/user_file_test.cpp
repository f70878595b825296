// SPDX-License-Identifier: BSD-3-Clause
// user_file_test.cpp — load_file(): YAML waypoints and CSV samples, round trips and every error.
#include "trajectory_checks.hpp"

#include <nrtrack/trajectory/trajectory.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace nrtrack::trajectory {
namespace {

namespace fs = std::filesystem;
using testing::at;
using testing::Point;

class UserFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("nrtrack_trajectory_" + std::to_string(::getpid()) + "_" + info->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // The TrajectoryError message load_file gives for this file content.
  std::string error_for(const std::string& name, const std::string& text) const {
    const std::string path = write(name, text);
    try {
      load_file(path);
    } catch (const TrajectoryError& e) {
      return e.what();
    }
    return "(no TrajectoryError)";
  }
  std::string path_of(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

constexpr const char* kSquare =
    "# a 1 m square at 1 m height\n"
    "waypoints:\n"
    "  - {t: 0,  x: 0, y: 0, z: -1, yaw: 0}\n"
    "  - {t: 4,  x: 1, y: 0, z: -1, yaw: 0}\n"
    "  - {t: 6,  x: 1, y: 1, z: -1, yaw: 1.5}\n"
    "  - {t: 10, x: 0, y: 1, z: -2, yaw: 3.5}\n";

TEST_F(UserFile, YamlLinearRoundTrip) {
  const auto tr = load_file(write("square.yaml", kSquare));
  EXPECT_EQ(tr->name(), "square");
  EXPECT_FALSE(tr->smooth());
  EXPECT_DOUBLE_EQ(tr->duration(), 10.0);
  EXPECT_DOUBLE_EQ(tr->track_begin(), 0.0);
  EXPECT_DOUBLE_EQ(tr->track_end(), 10.0);
  const struct {
    double t;
    Vec4 r;
  } expected[] = {{0, {0, 0, -1, 0}},   {4, {1, 0, -1, 0}},       {6, {1, 1, -1, 1.5}},
                  {10, {0, 1, -2, 3.5}}, {2, {0.5, 0, -1, 0}},      {5, {1, 0.5, -1, 0.75}},
                  {8, {0.5, 1, -1.5, 2.5}}, {-1, {0, 0, -1, 0}},    {20, {0, 1, -2, 3.5}}};
  for (const auto& e : expected) {
    const Point p = at(*tr, e.t);
    for (int i = 0; i < kOutputs; ++i) EXPECT_NEAR(p.r[i], e.r[i], 1e-15) << "t = " << e.t << " output " << i;
  }
  const Point mid = at(*tr, 7.0);  // leg 3: exact slope, no acceleration
  const Vec4 slope = {-0.25, 0.0, -0.25, 0.5};
  for (int i = 0; i < kOutputs; ++i) {
    EXPECT_NEAR(mid.v[i], slope[i], 1e-15);
    EXPECT_EQ(mid.a[i], 0.0);
  }
  const Point after = at(*tr, 10.0);
  for (int i = 0; i < kOutputs; ++i) EXPECT_EQ(after.v[i], 0.0);
}

TEST_F(UserFile, YamlCubicIsAC2SplineThatStartsAndEndsAtRest) {
  const std::string text = std::string("name: smooth square\ninterpolation: cubic\n") + kSquare;
  const auto tr = load_file(write("cubic.yml", text));
  EXPECT_EQ(tr->name(), "smooth square");
  EXPECT_TRUE(tr->smooth());
  const double knots[] = {0, 4, 6, 10};
  const Vec4 values[] = {{0, 0, -1, 0}, {1, 0, -1, 0}, {1, 1, -1, 1.5}, {0, 1, -2, 3.5}};
  for (int k = 0; k < 4; ++k) {
    const Point p = at(*tr, knots[k]);
    for (int i = 0; i < kOutputs; ++i) EXPECT_NEAR(p.r[i], values[k][i], 1e-12) << "knot " << k;
  }
  for (int i = 0; i < kOutputs; ++i) {
    EXPECT_NEAR(at(*tr, 0.0).v[i], 0.0, 1e-15);
    EXPECT_NEAR(at(*tr, 10.0 - 1e-12).v[i], 0.0, 1e-9);
  }
  for (double knot : {4.0, 6.0}) {  // ṙ and r̈ continuous across interior waypoints
    const Point lo = at(*tr, knot - 1e-9), hi = at(*tr, knot + 1e-9);
    for (int i = 0; i < kOutputs; ++i) {
      EXPECT_NEAR(lo.v[i], hi.v[i], 1e-7) << knot;
      EXPECT_NEAR(lo.a[i], hi.a[i], 1e-7) << knot;
    }
  }
  testing::expect_derivatives_match(*tr, 0.0, 3.99);
  testing::expect_derivatives_match(*tr, 4.01, 5.99);
  testing::expect_derivatives_match(*tr, 6.01, 10.0);
}

TEST_F(UserFile, YamlCubicWithTwoPointsIsASmoothStep) {
  const auto tr = load_file(write("step.YAML",
                                  "interpolation: cubic\nwaypoints:\n"
                                  "  - {t: 1, x: 0, y: 0, z: 0, yaw: 0}\n"
                                  "  - {t: 3, x: 2, y: 0, z: 0, yaw: 0}\n"));
  EXPECT_DOUBLE_EQ(tr->track_begin(), 1.0);
  EXPECT_DOUBLE_EQ(tr->duration(), 3.0);
  EXPECT_NEAR(at(*tr, 2.0).r[0], 1.0, 1e-15);
  EXPECT_NEAR(at(*tr, 2.0).v[0], 1.5, 1e-15);  // 3·Δ/(2h) at the middle of a smoothstep
  EXPECT_NEAR(at(*tr, 0.5).r[0], 0.0, 0.0);    // before the first waypoint: hold it
}

TEST_F(UserFile, YamlBlockStyle) {
  const auto tr = load_file(write("block.yaml",
                                  "waypoints:\n"
                                  "  - t: 0\n    x: 0.5\n    y: -0.5\n    z: -1.0\n    yaw: 0\n"
                                  "  - t: 2.5\n    x: +1.5\n    y: -0.5\n    z: -1.0\n    yaw: -6.5\n"));
  EXPECT_NEAR(at(*tr, 1.25).r[0], 1.0, 1e-15);
  EXPECT_NEAR(at(*tr, 2.5).r[3], -6.5, 0.0);  // yaw is taken as written, not wrapped
}

TEST_F(UserFile, CsvRoundTripByColumnName) {
  const auto tr = load_file(write("log.csv",
                                  "\xEF\xBB\xBF# exported samples\n"
                                  "\n"
                                  "yaw, t ,x,speed,y,z\r\n"
                                  "0,0,0,9,0,-1\r\n"
                                  "# a comment between rows\n"
                                  "0.5,1,1,9,2,-1.5\r\n"
                                  "1.0 , 3 , 1 , abc , 0 , -1.5\r\n"));
  EXPECT_EQ(tr->name(), "log");
  EXPECT_FALSE(tr->smooth());
  EXPECT_DOUBLE_EQ(tr->duration(), 3.0);
  const Point p = at(*tr, 0.5);
  const Vec4 r = {0.5, 1.0, -1.25, 0.25};
  for (int i = 0; i < kOutputs; ++i) EXPECT_NEAR(p.r[i], r[i], 1e-15);
  const Point q = at(*tr, 2.0);
  const Vec4 v = {0.0, -1.0, 0.0, 0.25};
  for (int i = 0; i < kOutputs; ++i) EXPECT_NEAR(q.v[i], v[i], 1e-15);
  EXPECT_NEAR(at(*tr, 3.0).r[3], 1.0, 0.0);
}

// ---- errors: every message names the file and the line --------------------------------------

TEST_F(UserFile, YamlMissingKey) {
  const std::string text =
      "# line 1\n"
      "interpolation: linear\n"
      "waypoints:\n"
      "  - {t: 0, x: 0, y: 0, z: -1, yaw: 0}\n"
      "  - {t: 1, x: 0, y: 0, z: -1, yaw: 0}\n"
      "  # line 6\n"
      "  - {t: 2, x: 0, y: 0, yaw: 0}\n";
  EXPECT_EQ(error_for("traj.yaml", text), path_of("traj.yaml") + ":7: waypoint 3: missing key 'z'");
  EXPECT_EQ(error_for("block.yaml", "waypoints:\n  - t: 0\n    x: 0\n    y: 0\n    z: 0\n"),
            path_of("block.yaml") + ":2: waypoint 1: missing key 'yaw'");
}

TEST_F(UserFile, YamlErrors) {
  const std::string a = "  - {t: 0, x: 0, y: 0, z: -1, yaw: 0}\n";
  const std::string b = "  - {t: 1, x: 0, y: 0, z: -1, yaw: 0}\n";
  const struct {
    std::string text, message;
  } cases[] = {
      {"waypoints:\n" + a + "  - {t: 0, x: 1, y: 0, z: -1, yaw: 0}\n",
       ":3: waypoint 2: time 0 s is not after the previous point's 0 s (line 2)"},
      {"waypoints:\n" + b + a, ":3: waypoint 2: time 0 s is not after the previous point's 1 s (line 2)"},
      {"waypoints:\n" + a + "  - {t: 1, x: 0, y: abc, z: -1, yaw: 0}\n",
       ":3: waypoint 2: 'y' is not a finite number: 'abc'"},
      {"waypoints:\n" + a + "  - {t: 1, x: .nan, y: 0, z: -1, yaw: 0}\n",
       ":3: waypoint 2: 'x' is not a finite number: '.nan'"},
      {"waypoints:\n" + a + "  - t: 1\n    x:\n    y: 0\n    z: 0\n    yaw: 0\n", ":4: waypoint 2: 'x' has no number"},
      {"waypoints:\n" + a + "  - {t: 1, x: [1], y: 0, z: -1, yaw: 0}\n", ":3: waypoint 2: 'x' has no number"},
      {"waypoints:\n" + a, ":2: need at least 2 points, got 1"},
      {"waypoints: []\n", ":1: need at least 2 points, got 0"},
      {"waypoints:\n  - {t: -1, x: 0, y: 0, z: -1, yaw: 0}\n" + b, ":2: waypoint 1: time -1 s is negative"},
      {"interpolation: spline\nwaypoints:\n" + a + b, ":1: interpolation must be 'linear' or 'cubic', got 'spline'"},
      {"waypoints:\n" + a + b + "speed: 2\n", ":4: unknown key 'speed' (expected waypoints, interpolation, name)"},
      {"waypoints:\n" + a + "  - {t: 1, x: 0, y: 0, z: -1, yaw: 0, yw: 1}\n",
       ":3: waypoint 2: unknown key 'yw' (expected t, x, y, z, yaw)"},
      {"waypoints:\n" + a + "  - {t: 1, x: 0, x: 1, y: 0, z: -1, yaw: 0}\n", ":3: waypoint 2: duplicate key 'x'"},
      {"waypoints:\n" + a + "  - [1, 0, 0, -1, 0]\n", ":3: waypoint 2: expected a mapping {t, x, y, z, yaw}"},
      {"# nothing but\nwaypoints: 3\n", ":2: 'waypoints' must be a list of {t, x, y, z, yaw}"},
      {"interpolation: cubic\n", ":1: missing key 'waypoints'"},
      {"- 1\n- 2\n", ":1: expected a mapping with a 'waypoints' list"},
      {"", ":1: expected a mapping with a 'waypoints' list"},
      {"waypoints:\n" + a + "  - {t: 1, x: 0\n", ":4: end of map flow not found"},
  };
  for (const auto& c : cases) {
    const std::string got = error_for("bad.yaml", c.text);
    EXPECT_EQ(got, path_of("bad.yaml") + c.message) << c.text;
  }
}

TEST_F(UserFile, CsvErrors) {
  const std::string h = "t,x,y,z,yaw\n";
  const struct {
    std::string text, message;
  } cases[] = {
      {h + "0,0,0,0,0\n1,0,zero,0,0\n", ":3: column 'y' is not a finite number: 'zero'"},
      {h + "0,0,0,0,0\n1,0,,0,0\n", ":3: column 'y' is not a finite number: ''"},
      {h + "0,0,0,0,0\n1,0,0,0,inf\n", ":3: column 'yaw' is not a finite number: 'inf'"},
      {h + "0,0,0,0,0\n1,0,0,0\n", ":3: expected 5 cells, got 4"},
      {h + "0,0,0,0,0\n# skip\n2,0,0,0,0\n2,1,0,0,0\n", ":5: time 2 s is not after the previous point's 2 s (line 4)"},
      {h + "0,0,0,0,0\n", ":2: need at least 2 points, got 1"},
      {"# only a header\n" + h, ":2: need at least 2 points, got 0"},
      {"# t,x,y,z,yaw\n\n", ":2: no header line (need t, x, y, z, yaw)"},
      {"", ":1: no header line (need t, x, y, z, yaw)"},
      {"# comment\nt,x,y,z,psi\n0,0,0,0,0\n", ":2: missing column 'yaw' in the header (need t, x, y, z, yaw)"},
      {"t,x,y,z,yaw,x\n", ":1: duplicate column 'x' in the header"},
      {h + "-0.5,0,0,0,0\n1,0,0,0,0\n", ":2: time -0.5 s is negative"},
  };
  for (const auto& c : cases) {
    const std::string got = error_for("bad.csv", c.text);
    EXPECT_EQ(got, path_of("bad.csv") + c.message) << c.text;
  }
}

TEST_F(UserFile, FileErrors) {
  const auto message = [](const std::string& path) {
    try {
      load_file(path);
    } catch (const TrajectoryError& e) {
      return std::string(e.what());
    }
    return std::string("(no TrajectoryError)");
  };
  EXPECT_EQ(message(path_of("missing.yaml")), path_of("missing.yaml") + ": cannot open trajectory file");
  EXPECT_EQ(message(write("traj.txt", "t,x,y,z,yaw\n")),
            path_of("traj.txt") + ": unknown trajectory file type '.txt' (expected .yaml, .yml or .csv)");
  EXPECT_EQ(message(path_of("noext")), path_of("noext") + ": unknown trajectory file type '' (expected .yaml, .yml or .csv)");
  fs::create_directories(dir_ / "dir.csv");
  EXPECT_EQ(message(path_of("dir.csv")), path_of("dir.csv") + ": is a directory, not a trajectory file");
}

}  // namespace
}  // namespace nrtrack::trajectory
