// SPDX-License-Identifier: BSD-3-Clause
// ulog_flight_test.cpp — a PX4 ULog as a FlightLog: a synthetic flight with a setpoint topic
// (written with the ULog tests' writer) and the pyulog samples, which have none.
#include "temp_files.hpp"

#include <nrtrack/flightlog/analysis.hpp>
#include <nrtrack/flightlog/ulog_flight.hpp>

#include "../ulog/test_log_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace nrtrack::flightlog {
namespace {

using ulog::test::Payload;
using ulog::test::TestLogWriter;

constexpr uint64_t kStart = 1'000'000;

// 20 position samples at 10 Hz, x = 1.1 (0.1 m off the setpoint x = 1), yaw 3.1 -> -3.1 (crosses
// the +-pi seam); setpoints start at the 5th position sample.
std::string synthetic_flight() {
  TestLogWriter w(kStart);
  w.flag_bits();
  w.format("vehicle_local_position:uint64_t timestamp;float x;float y;float z;float vx;float vy;float vz;");
  w.format("vehicle_attitude:uint64_t timestamp;float[4] q;");
  w.format("vehicle_local_position_setpoint:uint64_t timestamp;float x;float y;float z;float yaw;");
  w.format("vehicle_rates_setpoint:uint64_t timestamp;float roll;float pitch;float yaw;float[3] thrust_body;");
  w.add_subscription(0, 1, "vehicle_local_position");
  w.add_subscription(0, 2, "vehicle_attitude");
  w.add_subscription(0, 3, "vehicle_local_position_setpoint");
  w.add_subscription(0, 4, "vehicle_rates_setpoint");
  for (int i = 0; i < 20; ++i) {
    const uint64_t t = kStart + 100'000 * static_cast<uint64_t>(i + 1);
    const double yaw = i < 10 ? 3.1 : -3.1;
    w.data(2, Payload().add(t - 10).add(static_cast<float>(std::cos(yaw / 2))).add(0.0f).add(0.0f)
                  .add(static_cast<float>(std::sin(yaw / 2))).bytes());
    w.data(4, Payload().add(t - 5).add(0.1f).add(0.2f).add(0.3f).add(0.0f).add(0.0f).add(-0.6f).bytes());
    if (i >= 4)
      w.data(3, Payload().add(t - 1).add(1.0f).add(2.0f).add(-1.5f).add(static_cast<float>(yaw)).bytes());
    w.data(1, Payload().add(t).add(1.1f).add(2.0f).add(-1.5f).add(0.5f).add(0.0f).add(0.0f).bytes());
  }
  const auto& bytes = w.bytes();
  return std::string(bytes.begin(), bytes.end());
}

TEST(ULogFlight, SyntheticFlightTracksItsSetpoint) {
  const FlightLog f = read_ulog_flight("synthetic.ulg", synthetic_flight(), {});
  EXPECT_EQ(f.format, "ulog");
  EXPECT_TRUE(f.no_reference.empty()) << f.no_reference;
  ASSERT_EQ(f.log.rows(), 20u);
  EXPECT_EQ(f.log.metadata.at("reference_topic"), "vehicle_local_position_setpoint");
  EXPECT_NEAR(f.log.t[0], 0.1, 1e-12);
  EXPECT_NEAR(f.log.x[0], 1.1, 1e-6);
  EXPECT_NEAR(f.log.x[3], 0.5, 1e-6);  // vx
  // Yaw crosses the seam without a jump: 3.1 then 2*pi - 3.1 = 3.183.
  EXPECT_NEAR(f.log.x[9 * 9 + 8], 3.1, 1e-6);
  EXPECT_NEAR(f.log.x[10 * 9 + 8], 2 * M_PI - 3.1, 1e-5);
  // Inputs: throttle = -thrust_body[2], then the rates.
  ASSERT_EQ(f.log.nu(), 4);
  EXPECT_NEAR(f.log.u[0], 0.6, 1e-6);
  EXPECT_NEAR(f.log.u[1], 0.1, 1e-6);
  // No setpoint before the 5th row.
  EXPECT_TRUE(std::isnan(f.log.ref[3 * 4]));
  EXPECT_NEAR(f.log.ref[4 * 4], 1.0, 1e-6);

  const Report r = analyse(f);
  ASSERT_TRUE(r.has_tracking);
  EXPECT_EQ(r.tracking_rows, 16u);
  EXPECT_NEAR(r.tracking.rmse_position_m, 0.1, 1e-6);
  EXPECT_NEAR(r.tracking.rmse_yaw_rad, 0.0, 1e-5);  // reference yaw unwrapped the same way
  EXPECT_EQ(r.compute.samples, 0u);
  EXPECT_EQ(r.paper.rule, "");
}

TEST(ULogFlight, PyulogSampleHasNoSetpoints) {
  const FlightLog f = read_ulog_flight(testing::data_file("ulog/sample_appended_multiple.ulg"));
  EXPECT_EQ(f.log.rows(), 95u);
  EXPECT_EQ(f.vehicle, "quadrotor");
  EXPECT_NE(f.no_reference.find("no position setpoint samples"), std::string::npos);
  EXPECT_FALSE(analyse(f).has_tracking);
}

TEST(ULogFlight, DamageIsAnErrorWithItsOffsetUnlessAllowed) {
  std::string bytes = synthetic_flight();
  bytes.resize(bytes.size() - 3);  // cut inside the last message
  try {
    read_ulog_flight("cut.ulg", bytes, {});
    FAIL();
  } catch (const runlog::LogError& e) {
    EXPECT_NE(std::string(e.what()).find("cut.ulg: byte "), std::string::npos) << e.what();
  }
  ULogReadOptions lenient;
  lenient.allow_damaged = true;
  const FlightLog f = read_ulog_flight("cut.ulg", bytes, lenient);
  EXPECT_EQ(f.log.rows(), 19u);
  ASSERT_FALSE(f.warnings.empty());
}

TEST(ULogFlight, BadMagicNamesTheFile) {
  try {
    read_ulog_flight("bad.ulg", std::string("ULog\x02\x12\x35\x01", 8) + std::string(8, '\0'), {});
    FAIL();
  } catch (const runlog::LogError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.ulg: byte 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace nrtrack::flightlog
