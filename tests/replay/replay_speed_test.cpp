// SPDX-License-Identifier: BSD-3-Clause
// replay_speed_test.cpp — a 60 s, 40 Hz log written like the paper's logger (39 columns,
// 17-digit numbers, a quoted multi-line metadata cell) is read and analysed completely. The time
// it takes (goal < 50 ms) is printed and recorded, not asserted: timings are for benchmarks.
#include "temp_files.hpp"

#include <nrtrack/flightlog/analysis.hpp>
#include <nrtrack/flightlog/readers.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <ctime>

namespace nrtrack::flightlog {
namespace {

std::string sixty_seconds_at_40_hz() {
  std::string text =
      "time,vx,vy,vz,wx,wy,wz,x,y,z,phi,theta,psi,vxdot,vydot,vzdot,wxdot,wydot,wzdot,xdot,ydot,zdot,"
      "phidot,thetadot,psidot,fx,fy,fz,tauz,x_ref,y_ref,z_ref,psi_ref,x_error,y_error,z_error,psi_error,"
      "solve_time,metadata\n";
  char cell[64];
  for (int r = 0; r < 2400; ++r) {
    const double t = 0.025 * (r + 1);
    std::snprintf(cell, sizeof cell, "%.17g", t);
    text += cell;
    for (int c = 1; c < 37; ++c) {
      std::snprintf(cell, sizeof cell, ",%.17g", 0.8 * std::sin(0.1 * t + c) + 1e-3 * c);
      text += cell;
    }
    std::snprintf(cell, sizeof cell, ",%d", 68000000 + r);
    text += cell;
    text += r == 0 ? ",2400.0\n" : r == 1 ? ",0.025\n" : r == 2 ? ",\"[[30]\n [30]\n [30]\n [20]]\"\n" : ",0\n";
  }
  return text;
}

TEST(ReplaySpeed, SixtySecondsAt40HzReadAndAnalysed) {
  testing::TempDir dir;
  const std::string path = dir.write("long.log", sixty_seconds_at_40_hz());
  double best_ms = 1e9;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const std::clock_t begin = std::clock();
    const FlightLog log = read_flight_log(path);
    const Report report = analyse(log);
    const std::clock_t end = std::clock();
    ASSERT_EQ(log.log.rows(), 2400u);
    ASSERT_TRUE(report.paper.rmse_blimp);
    best_ms = std::min(best_ms, 1e3 * static_cast<double>(end - begin) / CLOCKS_PER_SEC);
  }
  RecordProperty("cpu_ms", std::to_string(best_ms));
  std::printf("read + analyse of 2400 rows: %.2f ms CPU\n", best_ms);
}

}  // namespace
}  // namespace nrtrack::flightlog
