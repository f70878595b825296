// SPDX-License-Identifier: BSD-3-Clause
// cli_dds_link.cpp — the link options, topics, events and stop signals of fly and plant
// (dds_link.hpp).
#include "dds_link.hpp"

#include <nrtrack/run/option_numbers.hpp>
#include "subcommand.hpp"
#include <nrtrack/run/terminal_text.hpp>

#include <nrtrack/dds/link.hpp>

#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>

namespace nrtrack::cli {

namespace {
constexpr int kRtPriority = 80;
volatile std::sig_atomic_t g_stop_signal = 0;
void on_stop_signal(int sig) { g_stop_signal = sig; }
}  // namespace

void add_dds_link_options(CLI::App* cmd, DdsLinkOptions& o) {
  cmd->add_flag("--dds", o.dds, "The vehicle is on DDS (Cyclone DDS; CYCLONEDDS_URI configures the network)");
  as_count_option(cmd->add_option("--dds-domain", o.domain, "DDS domain id, 0 to 232 (ROS_DOMAIN_ID)"), 0,
                  232)
      ->capture_default_str();
  cmd->add_option("--namespace", o.ns, "ROS 2 namespace of the topics, e.g. /px4_1 (default: none)")
      ->type_name("/NS");
  o.odom_option =
      cmd->add_option("--odom-topic", o.odom_topic, "ROS 2 link (blimp): the nav_msgs/msg/Odometry topic")
          ->capture_default_str();
  o.wrench_option =
      cmd->add_option("--wrench-topic", o.wrench_topic,
                      "ROS 2 link (blimp): the geometry_msgs/msg/WrenchStamped topic (body frame)")
          ->capture_default_str();
  o.thrust_map_option = cmd->add_option("--thrust-map", o.thrust_map,
                                        "PX4 link (quadrotor): thrust (N) <-> PX4's normalised thrust: "
                                        "iris_sitl, gz_x500_sitl or holybro_x500v2 (docs/models.md)")
                            ->capture_default_str();
  cmd->add_flag("--rt", o.rt, "Ask for SCHED_FIFO and locked memory (says so when not permitted)");
}

LinkSetup resolve_link(const DdsLinkOptions& o, const plugins::Vehicle& vehicle, const std::string& command) {
  if (!o.dds) throw Failure(command + " talks to the vehicle over DDS: give --dds");
  const auto& info = vehicle.info();
  const std::vector<std::string> states(info.state_names, info.state_names + vehicle.nx());
  const std::vector<std::string> inputs(info.input_names, info.input_names + vehicle.nu());
  const auto kind = dds::link_for(states, inputs);
  if (!kind)
    throw Failure(
        "vehicle '" + terminal_safe(vehicle.name()) +
        "' fits no DDS link: PX4 needs the states "
        "px py pz vx vy vz phi theta psi and inputs thrust p q r, ROS 2 the states vx vy vz wx wy wz "
        "x y z phi theta psi and inputs fx fy fz tau_z");
  LinkSetup s;
  s.kind = *kind;
  try {
    if (*kind == dds::LinkKind::kPx4) {
      if (o.odom_option->count() || o.wrench_option->count())
        throw Failure("--odom-topic and --wrench-topic are the ROS 2 link's; vehicle '" + vehicle.name() +
                      "' flies through PX4's topics");
      const auto map = flightlog::thrust_map_named(o.thrust_map);
      if (!map)
        throw Failure("--thrust-map: '" + terminal_safe(o.thrust_map) +
                      "' is none of iris_sitl, gz_x500_sitl, holybro_x500v2");
      s.thrust_map = *map;
      namespace px4 = dds::px4;
      s.odometry = dds::ros_topic(o.ns, px4::kOdometryTopic);
      s.status = dds::ros_topic(o.ns, px4::kStatusTopic);
      s.offboard_mode = dds::ros_topic(o.ns, px4::kOffboardModeTopic);
      s.rates_setpoint = dds::ros_topic(o.ns, px4::kRatesSetpointTopic);
      s.command = dds::ros_topic(o.ns, px4::kCommandTopic);
    } else {
      if (o.thrust_map_option->count())
        throw Failure("--thrust-map is the PX4 link's; vehicle '" + vehicle.name() +
                      "' takes forces over ROS 2");
      s.ros_odometry = dds::ros_topic(o.ns, o.odom_topic);
      s.wrench = dds::ros_topic(o.ns, o.wrench_topic);
    }
  } catch (const dds::DdsError& e) {
    throw Failure("topic name: " + terminal_safe(e.what()));
  }
  return s;
}

void add_event(std::vector<FlightEvent>& events, double t, const std::string& kind, const std::string& detail,
               bool quiet) {
  events.push_back({t, kind, detail});
  if (!quiet) std::fprintf(stderr, "  %8.3f s  %-9s %s\n", t, kind.c_str(), terminal_safe(detail).c_str());
}

void write_events(JsonWriter& j, const std::vector<FlightEvent>& events) {
  j.key("events").begin_array();
  for (const auto& e : events)
    j.begin_object().field("t", e.t).field("kind", e.kind).field("detail", e.detail).end_object();
  j.end_array();
}

std::string events_object(const std::vector<FlightEvent>& events) {
  JsonWriter j;
  j.begin_object();
  write_events(j, events);
  j.end_object();
  return j.str();
}

void catch_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM}) ::sigaction(sig, &sa, nullptr);
}

int stop_signal() { return g_stop_signal; }

const char* stop_signal_name() {
  return g_stop_signal == SIGINT ? "SIGINT" : g_stop_signal == SIGTERM ? "SIGTERM" : "";
}

double monotonic_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string request_realtime() {
  std::string said;
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer's shadow is terabytes of reserved address space: locking it would not end.
  said = "memory not locked (an AddressSanitizer build)";
#else
  if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0)
    said = "memory locked";
  else
    said = std::string("memory not locked (mlockall: ") + std::strerror(errno) + ")";
#endif
  sched_param p{};
  p.sched_priority = kRtPriority;
  if (::sched_setscheduler(0, SCHED_FIFO, &p) == 0)
    said += ", SCHED_FIFO priority " + std::to_string(kRtPriority);
  else
    said += std::string(", SCHED_FIFO not permitted (") + std::strerror(errno) +
            "): running with normal scheduling; it needs root, CAP_SYS_NICE or an rtprio limit";
  return said;
}

}  // namespace nrtrack::cli
