// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/flightlog/ulog_flight.hpp — a PX4 ULog as a FlightLog (needs libs/ulog).
//
// Rows are the vehicle_local_position samples. State (the quadrotor ordering of docs/models.md#quadrotor-model):
// x y z vx vy vz (NED, m, m/s) and roll pitch yaw (rad, ZYX, from vehicle_attitude's quaternion,
// latest sample at or before the row; yaw unwrapped). Inputs, when vehicle_rates_setpoint is
// logged: throttle (positive, from thrust_body[2] or thrust) and the roll/pitch/yaw rate
// setpoints. Reference: the first of vehicle_local_position_setpoint, trajectory_setpoint and
// position_setpoint_triplet.current that has samples, held from one sample to the next; rows
// before its first sample have no reference (NaN). A log without any of them gets no reference
// at all, and FlightLog::no_reference says so.
#pragma once

#include <nrtrack/flightlog/flight_log.hpp>

#include <string>
#include <string_view>

namespace nrtrack::flightlog {

struct ULogReadOptions {
  // Recoverable damage (a corrupt message, a cut section) fails the read unless this is set;
  // then the damage is listed in FlightLog::warnings and the readable part is used.
  bool allow_damaged = false;
};

// Throws runlog::LogError naming the file and the byte offset of the (first) problem.
FlightLog read_ulog_flight(const std::string& path, const ULogReadOptions& options = {});
// The same on the file's bytes already in memory.
FlightLog read_ulog_flight(const std::string& path, std::string_view bytes, const ULogReadOptions& options);

}  // namespace nrtrack::flightlog
