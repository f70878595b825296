// SPDX-License-Identifier: BSD-3-Clause
// dds_link.hpp — what `nrtrack fly` and `nrtrack plant --dds` share: the link options (--dds,
// --dds-domain, --namespace, the ROS 2 topics, --thrust-map), the topics a vehicle's link uses,
// the flight events both print and log, and the stop signals (docs/fly.md).
#pragma once

#include <nrtrack/run/json_writer.hpp>

#include <CLI/CLI.hpp>

#include <nrtrack/dds/frames.hpp>
#include <nrtrack/flightlog/throttle_map.hpp>
#include <nrtrack/plugin_loader/instances.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace nrtrack::cli {

struct DdsLinkOptions {
  bool dds = false;
  uint64_t domain = 0;
  std::string ns;                                              // "" or "/px4_1"
  std::string odom_topic = "/odom", wrench_topic = "/wrench";  // the ROS 2 link's
  std::string thrust_map = "iris_sitl";                        // the PX4 link's
  bool rt = false;                                             // --rt: request_realtime()
  CLI::Option *odom_option = nullptr, *wrench_option = nullptr, *thrust_map_option = nullptr;
};
void add_dds_link_options(CLI::App* cmd, DdsLinkOptions& o);

// The link of the vehicle and its DDS topic names. Throws Failure for a vehicle that fits no link,
// a bad topic name, or an option of the other link.
struct LinkSetup {
  dds::LinkKind kind = dds::LinkKind::kPx4;
  std::string odometry, status, offboard_mode, rates_setpoint, command;  // PX4
  std::string ros_odometry, wrench;                                      // ROS 2
  flightlog::ThrustMap thrust_map = flightlog::ThrustMap::iris_sitl;
};
LinkSetup resolve_link(const DdsLinkOptions& o, const plugins::Vehicle& vehicle, const std::string& command);

// One thing that happened in a flight, at t s since the command started.
struct FlightEvent {
  double t;
  std::string kind;  // armed, disarmed, offboard, hold, land, watchdog, fault, ...
  std::string detail;
};
// Appends, and tells the terminal (stderr, escaped) unless quiet.
void add_event(std::vector<FlightEvent>& events, double t, const std::string& kind, const std::string& detail,
               bool quiet);
// "events": [{"t", "kind", "detail"}, ...]
void write_events(JsonWriter& j, const std::vector<FlightEvent>& events);
// {"events": [...]}: what a log's `events` metadata holds.
std::string events_object(const std::vector<FlightEvent>& events);

// SIGINT and SIGTERM set a flag instead of ending the process: the command then holds the vehicle,
// writes its logs and returns. stop_signal() is 0 until one came.
void catch_stop_signals();
int stop_signal();
// "SIGINT" or "SIGTERM", the one that came; "" before.
const char* stop_signal_name();

// --rt: SCHED_FIFO and mlockall; what was granted or why not, in words.
std::string request_realtime();

// Seconds on the monotonic clock.
double monotonic_s();

}  // namespace nrtrack::cli
