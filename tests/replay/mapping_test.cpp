// SPDX-License-Identifier: BSD-3-Clause
// mapping_test.cpp — any CSV through a YAML column mapping: units, frame, errors.
#include "temp_files.hpp"

#include <nrtrack/flightlog/column_mapping.hpp>
#include <nrtrack/flightlog/readers.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace nrtrack::flightlog {
namespace {

using testing::TempDir;

constexpr const char* kCsv =
    "stamp_us,e,n,u,heading_deg,T,e_sp,n_sp,u_sp,h_sp,solve_ms,note\n"
    "0,100,200,150,90,10,110,210,160,0,1.5,first\n"
    "10000,101,201,151,45,11,111,211,161,30,2.5,0\n";

constexpr const char* kMapping = R"(
vehicle: quadrotor
controller: pid
platform: hardware
frame: enu
time: {column: stamp_us, unit: us}
states:
  - {name: x, column: e, unit: cm}
  - {name: y, column: n, unit: cm}
  - {name: z, column: u, unit: cm}
  - {name: yaw, column: heading_deg, unit: deg}
inputs:
  - {name: thrust, column: T, unit: N, lo: 0, hi: 27}
reference:
  x: {column: e_sp, unit: cm}
  y: {column: n_sp, unit: cm}
  z: {column: u_sp, unit: cm}
  yaw: {column: h_sp, unit: deg}
compute: {column: solve_ms, unit: ms}
period_s: 0.01
metadata_column: note
)";

TEST(MappedCsv, UnitsAndEnuToNed) {
  TempDir dir;
  const std::string csv = dir.write("log.csv", kCsv);
  const std::string map = dir.write("map.yaml", kMapping);
  const FlightLog f = read_flight_log(csv, testing::with_mapping(map));
  EXPECT_EQ(f.format, "mapped-csv");
  EXPECT_EQ(f.vehicle, "quadrotor");
  EXPECT_DOUBLE_EQ(f.period_s, 0.01);
  ASSERT_EQ(f.log.rows(), 2u);
  EXPECT_DOUBLE_EQ(f.log.t[1], 0.01);
  // ENU (1.00, 2.00, 1.50) m, heading 90 deg from east -> NED (2.00, 1.00, -1.50), yaw 0.
  EXPECT_DOUBLE_EQ(f.log.x[0], 2.0);
  EXPECT_DOUBLE_EQ(f.log.x[1], 1.0);
  EXPECT_DOUBLE_EQ(f.log.x[2], -1.5);
  EXPECT_NEAR(f.log.x[3], 0.0, 1e-15);
  // Second row: heading 45 deg ENU -> 45 deg NED.
  EXPECT_NEAR(f.log.x[7], std::numbers::pi / 4, 1e-15);
  // Reference: (1.10, 2.10, 1.60) -> (2.10, 1.10, -1.60); yaw 0 ENU -> pi/2 NED.
  EXPECT_DOUBLE_EQ(f.log.ref[0], 2.1);
  EXPECT_DOUBLE_EQ(f.log.ref[2], -1.6);
  EXPECT_NEAR(f.log.ref[3], std::numbers::pi / 2, 1e-15);
  EXPECT_EQ(f.log.input_hi[0], 27.0);
  EXPECT_EQ(f.log.solve_ns[0], 1500000);
  ASSERT_EQ(f.notes.size(), 1u);
  EXPECT_EQ(f.notes[0], "first");
}

std::string mapping_error(const std::string& yaml) {
  TempDir dir;
  const std::string csv = dir.write("log.csv", kCsv);
  const std::string map = dir.write("map.yaml", yaml);
  try {
    read_flight_log(csv, testing::with_mapping(map));
  } catch (const runlog::LogError& e) {
    return e.what();
  }
  return "";
}

TEST(MappedCsv, Errors) {
  std::string typo = kMapping;
  typo.replace(typo.find("period_s"), 8, "periods");
  EXPECT_NE(mapping_error(typo).find("unknown key 'periods'"), std::string::npos) << mapping_error(typo);
  std::string unit = kMapping;
  unit.replace(unit.find("unit: cm"), 8, "unit: ft");
  EXPECT_NE(mapping_error(unit).find("line 8: unknown unit 'ft'"), std::string::npos) << mapping_error(unit);
  std::string column = kMapping;
  column.replace(column.find("column: T,"), 10, "column: Q,");
  EXPECT_NE(mapping_error(column).find("missing required column 'Q'"), std::string::npos);
  std::string outputs = kMapping;
  outputs.replace(outputs.find("name: yaw"), 9, "name: hdg");
  EXPECT_NE(mapping_error(outputs).find("no state named 'yaw'"), std::string::npos);
  EXPECT_NE(mapping_error("states: [").find("column mapping"), std::string::npos);
  EXPECT_NE(mapping_error("- a\n- b\n").find("a YAML map"), std::string::npos);
}

// A value that cannot mean anything is refused with the line and key, never read as a number.
TEST(MappedCsv, ValuesThatCannotMeanAnythingAreRefused) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string m = kMapping;
    m.replace(m.find(from), from.size(), to);
    return mapping_error(m);
  };
  EXPECT_NE(with("unit: N, lo: 0", "unit: N, scale: 0, lo: 0").find("line 13: key 'scale': must be a finite "
                                                                    "factor other than 0"),
            std::string::npos) << with("unit: N, lo: 0", "unit: N, scale: 0, lo: 0");
  EXPECT_NE(with("lo: 0, hi: 27", "lo: 27, hi: 0").find("line 13: keys 'lo' and 'hi': lo 27 is above hi 0"),
            std::string::npos) << with("lo: 0, hi: 27", "lo: 27, hi: 0");
  EXPECT_NE(with("period_s: 0.01", "period_s: 0").find("line 20: key 'period_s': must be a positive"),
            std::string::npos) << with("period_s: 0.01", "period_s: 0");
  EXPECT_NE(with("period_s: 0.01", "reference_lead_s: -0.5").find("line 20: key 'reference_lead_s': must be "
                                                                  "a finite time >= 0"),
            std::string::npos) << with("period_s: 0.01", "reference_lead_s: -0.5");
  EXPECT_NE(with("lo: 0,", "lo: .nan,").find("line 13: key 'lo': must be a number, not NaN"), std::string::npos);
}

// A reference given as a plain column name is in the unit of the state it is compared with.
TEST(MappedCsv, APlainReferenceColumnTakesItsStatesUnit) {
  std::string m = kMapping;
  const std::string own = "  x: {column: e_sp, unit: cm}\n  y: {column: n_sp, unit: cm}\n  z: {column: u_sp, unit: cm}\n"
                          "  yaw: {column: h_sp, unit: deg}\n";
  m.replace(m.find(own), own.size(), "  x: e_sp\n  y: n_sp\n  z: {column: u_sp}\n  yaw: h_sp\n");
  TempDir dir;
  const FlightLog f = read_flight_log(dir.write("log.csv", kCsv), testing::with_mapping(dir.write("map.yaml", m)));
  // The same reference as with the units written out: (1.10, 2.10, 1.60) m ENU, yaw 0 -> pi/2 NED.
  EXPECT_DOUBLE_EQ(f.log.ref[0], 2.1);
  EXPECT_DOUBLE_EQ(f.log.ref[1], 1.1);
  EXPECT_DOUBLE_EQ(f.log.ref[2], -1.6);
  EXPECT_NEAR(f.log.ref[3], std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(f.log.ref[7], std::numbers::pi / 2 - 30 * std::numbers::pi / 180, 1e-15);
  // A reference entry with its own unit keeps it.
  std::string metres = kMapping;
  metres.replace(metres.find("{column: e_sp, unit: cm}"), 24, "{column: e_sp, unit: m}");
  const FlightLog g = read_flight_log(dir.write("log.csv", kCsv), testing::with_mapping(dir.write("m2.yaml", metres)));
  EXPECT_DOUBLE_EQ(g.log.ref[1], 110.0);  // ENU x (east) is NED y
}

TEST(MappedCsv, FormatWithoutMappingIsAnError) {
  TempDir dir;
  const std::string csv = dir.write("log.csv", kCsv);
  EXPECT_THROW(read_flight_log(csv, testing::forced_format("mapped-csv")), runlog::LogError);
  // Auto-detection of an unknown CSV points at --mapping.
  try {
    read_flight_log(csv);
    FAIL();
  } catch (const runlog::LogError& e) {
    EXPECT_NE(std::string(e.what()).find("--mapping"), std::string::npos);
  }
}

}  // namespace
}  // namespace nrtrack::flightlog
