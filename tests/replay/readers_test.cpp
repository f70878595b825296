// SPDX-License-Identifier: BSD-3-Clause
// readers_test.cpp — each reader on the real logs: detection, columns, units, sign conventions.
#include "temp_files.hpp"

#include <nrtrack/flightlog/readers.hpp>
#include <nrtrack/flightlog/throttle_map.hpp>
#include <nrtrack/runlog/run_log.hpp>

#include <gtest/gtest.h>

namespace nrtrack::flightlog {
namespace {

using testing::data_file;
using testing::TempDir;

TEST(Detect, EveryShippedLog) {
  EXPECT_EQ(detect_format(data_file("blimp/official_NR_CH.log")), "blimp-csv");
  EXPECT_EQ(detect_format(data_file("blimp/timelog1.log")), "blimp-csv");
  EXPECT_EQ(detect_format(data_file("quad/nr_comp_0_quad_CH.log")), "quad-nr-csv");
  EXPECT_EQ(detect_format(data_file("quad/sim_nr_circle_horz_2x.log")), "quad-nr-csv");
  EXPECT_EQ(detect_format(data_file("quad/mpc_CH.log")), "quad-mpc-csv");
  EXPECT_EQ(detect_format(data_file("ulog/sample_log_small.ulg")), "ulog");
}

TEST(BlimpCsv, NrHardwareLog) {
  const FlightLog f = read_flight_log(data_file("blimp/official_NR_CH.log"));
  EXPECT_EQ(f.format, "blimp-csv");
  EXPECT_EQ(f.vehicle, "blimp");
  EXPECT_EQ(f.controller, "nr");
  EXPECT_EQ(f.platform, "hardware");
  EXPECT_DOUBLE_EQ(f.period_s, 0.025);
  EXPECT_TRUE(f.warnings.empty());
  ASSERT_EQ(f.notes.size(), 1u);
  EXPECT_EQ(f.notes[0], "[[30]\n [30]\n [30]\n [20]]");  // a quoted multi-line cell
  const runlog::RunLog& log = f.log;
  EXPECT_NO_THROW(runlog::check_shape(log));
  EXPECT_EQ(log.rows(), 1888u);
  EXPECT_EQ(log.nx(), 12);
  EXPECT_EQ(log.output_state, (std::vector<int>{6, 7, 8, 11}));
  // First row, as printed in the file.
  EXPECT_EQ(log.t[0], 0.025);
  EXPECT_EQ(log.x[6], 0.8112426875233649);
  EXPECT_EQ(log.x[11], 0.3760214431220504);
  EXPECT_EQ(log.u[1], 0.026250000000000002);
  EXPECT_EQ(log.ref[0], 0.7994519465652834);
  EXPECT_EQ(log.solve_ns[0], 374307090);  // the first call: 0.37 s of CPU
  EXPECT_EQ(log.input_hi[2], 0.4);  // NR's I-CBF bound on fz
  EXPECT_EQ(f.compute_column, "solve_time");
}

TEST(BlimpCsv, ControllerFromMetadata) {
  const FlightLog nmpc = read_flight_log(data_file("blimp/official_NMPC_CH.log"));
  EXPECT_EQ(nmpc.controller, "nmpc");
  EXPECT_EQ(nmpc.notes.size(), 3u);  // Q, R, N
  EXPECT_EQ(nmpc.log.input_hi[2], 0.2);
  EXPECT_DOUBLE_EQ(nmpc.period_s, 0.04);
  const FlightLog fbl = read_flight_log(data_file("blimp/official_FBL_CH.log"));
  EXPECT_EQ(fbl.controller, "fbl");
  const FlightLog sim = read_flight_log(data_file("blimp/sim_nr_circle_horz.log"));
  EXPECT_EQ(sim.controller, "nr");
  EXPECT_EQ(sim.platform, "sim");
}

TEST(QuadCsv, HardwareNrFlipsNegativeThrottle) {
  const FlightLog f = read_flight_log(data_file("quad/nr_comp_0_quad_CH.log"));
  EXPECT_EQ(f.vehicle, "quadrotor");
  EXPECT_EQ(f.controller, "nr");
  EXPECT_EQ(f.platform, "hardware");
  EXPECT_EQ(f.throttle_sign, -1);
  EXPECT_DOUBLE_EQ(f.reference_lead_s, 0.8);
  EXPECT_EQ(f.log.rows(), 4229u);
  EXPECT_EQ(f.log.u[0], 0.5484987099736182);  // logged -0.5484987099736182
  EXPECT_EQ(f.log.solve_ns[0], 3971338);      // nr_time 0.0039713382720947266 s
  EXPECT_EQ(f.notes.front(), "Hardware");
  EXPECT_NE(f.find_extra("pred_time"), nullptr);
  EXPECT_NEAR(f.log.input_hi[0], throttle_from_thrust(ThrustMap::holybro_x500v2, 27.0), 1e-15);
}

TEST(QuadCsv, SimNrKeepsPositiveThrottle) {
  const FlightLog f = read_flight_log(data_file("quad/sim_nr_circle_horz_2x.log"));
  EXPECT_EQ(f.platform, "sim");
  EXPECT_EQ(f.throttle_sign, 1);
  EXPECT_EQ(f.log.u[0], 0.7169922735252764);
  EXPECT_NE(f.find_extra("ctrl_callback_time"), nullptr);
}

TEST(QuadCsv, MpcHorizonFromMetadata) {
  const FlightLog f = read_flight_log(data_file("quad/mpc_CH.log"));
  EXPECT_EQ(f.format, "quad-mpc-csv");
  EXPECT_EQ(f.controller, "nmpc");
  EXPECT_DOUBLE_EQ(f.reference_lead_s, 3.0);
  EXPECT_EQ(f.throttle_sign, -1);
  EXPECT_EQ(f.compute_column, "mpc_time");
}

TEST(ThrottleMap, SpecValues) {
  // docs/models.md#thrust-and-throttle-maps: iris hover 0.6935 at 1.5 kg; tau(27 N) = 0.97509; Holybro tau(27) = 0.63529.
  EXPECT_NEAR(throttle_from_thrust(ThrustMap::iris_sitl, 1.5 * 9.81), 0.6935, 5e-4);
  EXPECT_NEAR(throttle_from_thrust(ThrustMap::iris_sitl, 27.0), 0.97509, 5e-6);
  EXPECT_NEAR(throttle_from_thrust(ThrustMap::holybro_x500v2, 27.0), 0.63529, 5e-6);
  EXPECT_NEAR(throttle_from_thrust(ThrustMap::gz_x500_sitl, 27.0), 0.87860, 5e-6);
  // Gazebo curves are exact inverses; the Holybro fits are not (+0.215 N at hover).
  EXPECT_NEAR(thrust_from_throttle(ThrustMap::iris_sitl, throttle_from_thrust(ThrustMap::iris_sitl, 17.0)), 17.0, 1e-9);
  const double hover = 1.75 * 9.806;
  EXPECT_NEAR(thrust_from_throttle(ThrustMap::holybro_x500v2,
                                   throttle_from_thrust(ThrustMap::holybro_x500v2, hover)) - hover,
              0.215, 0.01);
}

TEST(NrtrackLog, RoundTripThroughReplayReader) {
  TempDir dir;
  runlog::RunLog in;
  in.metadata = {{"vehicle", "blimp"}, {"controller", "nr"}, {"period_s", "0.025"}};
  in.state_names = {"x", "y", "z", "psi"};
  in.input_names = {"fx"};
  in.output_state = {0, 1, 2, 3};
  in.input_lo = {-0.035};
  in.input_hi = {0.035};
  for (int r = 0; r < 10; ++r) {
    in.t.push_back(0.025 * (r + 1));
    in.x.insert(in.x.end(), {0.1 * r, 0.2, -1.3, 1.0 / (r + 3)});
    in.u.push_back(0.001 * r);
    in.ref.insert(in.ref.end(), {0.1 * r + 0.01, 0.2, -1.3, 0});
    in.solve_ns.push_back(r == 2 ? -1 : 1000 + r);
    in.flags.push_back(runlog::kControllerTick);
  }
  runlog::write_csv(in, dir.file("run.csv"));
  EXPECT_EQ(detect_format(dir.file("run.csv")), "nrtrack");
  const FlightLog f = read_flight_log(dir.file("run.csv"));
  EXPECT_EQ(f.format, "nrtrack");
  EXPECT_EQ(f.vehicle, "blimp");
  EXPECT_EQ(f.controller, "nr");
  EXPECT_DOUBLE_EQ(f.period_s, 0.025);
  EXPECT_EQ(f.log.x, in.x);
  EXPECT_EQ(f.log.u, in.u);
  EXPECT_EQ(f.log.ref, in.ref);
  EXPECT_EQ(f.log.t, in.t);
  EXPECT_EQ(f.log.solve_ns, in.solve_ns);
  EXPECT_EQ(f.log.metadata, in.metadata);
}

TEST(ForcedFormat, WrongReaderSaysWhatIsMissing) {
  try {
    read_flight_log(data_file("quad/nr_comp_0_quad_CH.log"), testing::forced_format("blimp-csv"));
    FAIL();
  } catch (const runlog::LogError& e) {
    EXPECT_NE(std::string(e.what()).find("missing required column 'vx' for the blimp-csv format"),
              std::string::npos) << e.what();
  }
  EXPECT_THROW(read_flight_log(data_file("quad/nr_comp_0_quad_CH.log"), testing::forced_format("quad-mpc-csv")),
               runlog::LogError);
  EXPECT_THROW(read_flight_log(data_file("quad/mpc_CH.log"), testing::forced_format("bogus")), runlog::LogError);
}

}  // namespace
}  // namespace nrtrack::flightlog
