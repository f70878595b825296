// SPDX-License-Identifier: BSD-3-Clause
// fixes_test.cpp — what each input a fuzzer crashed on (regressions/<target>/) does now that its
// bug is fixed: the error users see, or the warning, instead of undefined behaviour or an
// exception nobody catches. regression_test.cpp replays the same files through the fuzz targets.
#include "fuzz_files.hpp"
#include "shard_inputs.hpp"

#include <nrtrack/config/param_set.hpp>
#include <nrtrack/flightlog/readers.hpp>
#include <nrtrack/flightlog/ulog_flight.hpp>
#include <nrtrack/trajectory/trajectory.hpp>

#include <gtest/gtest.h>

#include <string>

namespace nrtrack::fuzz {
namespace {

using testing::regression;

std::string config_error(const std::string& name) {
  try {
    config::ConfigFile::parse(regression("config", name), name);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

// The error line of a shard regression, or "(accepted)".
std::string shard_error(const std::string& target, const std::string& name, cli::ShardKind kind) {
  const std::string bytes = regression(target, name);
  try {
    cli::merge_shard_texts(shard_parts({reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()}), kind);
  } catch (const cli::Failure& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string trajectory_error(const std::string& name) {
  try {
    trajectory::parse_file(name, regression("trajectory", name));
  } catch (const trajectory::TrajectoryError& e) {
    return e.what();
  }
  return "(accepted)";
}

// A key that is not a plain name threw YAML::TypedBadConversion out of ConfigFile::parse, past
// every `catch (ConfigError)`: `nrtrack simulate --config` exited 1 with yaml-cpp's message.
TEST(FuzzFixes, ConfigKeyThatIsNoNameIsAConfigError) {
  EXPECT_EQ(config_error("null_key.yaml"), "null_key.yaml:1: expected a parameter name before ':', found a map");
  EXPECT_EQ(config_error("list_key.yaml"), "list_key.yaml:2: expected a parameter name before ':', found a list");
}

// The blimp logger's row count (metadata row 0) was cast to size_t: 1e30 is undefined behaviour.
TEST(FuzzFixes, BlimpRowCountBeyondIntegersIsAWarning) {
  const flightlog::FlightLog log =
      flightlog::parse_flight_log("log.csv", regression("flightlog", "blimp_row_count_1e30.csv"));
  EXPECT_EQ(log.format, "blimp-csv");
  ASSERT_EQ(log.warnings.size(), 1u);
  EXPECT_EQ(log.warnings[0], "the log's metadata says 1e+30 rows, the file holds 1 (cut short or appended to?)");
}

// A vehicle_local_position format without "timestamp" gave rows no times: stamps.front() on an
// empty vector.
TEST(FuzzFixes, ULogPositionWithoutTimestampIsRefused) {
  try {
    flightlog::read_ulog_flight("log.ulg", regression("ulog", "position_timestamp_misspelt.ulg"), {});
    FAIL() << "accepted";
  } catch (const runlog::LogError& e) {
    EXPECT_STREQ(e.what(), "log.ulg: vehicle_local_position has no integer 'timestamp' field: its samples "
                           "cannot be placed in time");
  }
}

// Waypoints a denormal apart, or values whose differences overflow, built pieces with infinite
// slopes: r(t) was NaN from the first instant, silently.
TEST(FuzzFixes, TrajectoryPiecesBeyondDoublesAreRefused) {
  EXPECT_EQ(trajectory_error("denormal_time_step.csv"),
            "denormal_time_step.csv:3: the path from the previous point (line 2) is not finite in double "
            "precision: times 1e-320 s apart, or values too large");
  EXPECT_EQ(trajectory_error("overflowing_values.csv"),
            "overflowing_values.csv:3: the path from the previous point (line 2) is not finite in double "
            "precision: times 1 s apart, or values too large");
  EXPECT_EQ(trajectory_error("cubic_underflow.yaml"),
            "cubic_underflow.yaml:3: waypoint 2: the path from the previous point (line 2) is not finite in "
            "double precision: times 1e-160 s apart, or values too large");
}

// A flight whose replay block lacks "paper" passed the reader and the tables read it with a
// const operator[]: a heap overflow (nlohmann asserts only in debug builds).
TEST(FuzzFixes, SuiteFlightWithoutItsPaperBlockIsRefused) {
  EXPECT_EQ(shard_error("suite_shard", "flight_replay_without_paper.json", cli::ShardKind::kSuite),
            "part1.json: results[2].result.flight.replay: missing 'paper'");
}

}  // namespace
}  // namespace nrtrack::fuzz
