// SPDX-License-Identifier: BSD-3-Clause
// cmd_plant.cpp — `nrtrack plant --dds`: the simulator's plant (libs/sim plant.hpp: the same RK4,
// saturation, noise, wind, gusts and input delay as `simulate`) as a vehicle on DDS, in real time.
// It publishes odometry at --rate, applies the newest command as it arrives, and behaves as PX4's
// offboard mode does (docs/fly.md): it needs the offboard heartbeat, honours arm and mode commands,
// and holds when setpoints stop for longer than the offboard-loss timeout.
#include "dds_link.hpp"
#include <nrtrack/run/option_numbers.hpp>
#include <nrtrack/run/parallel_runs.hpp>
#include <nrtrack/run/resolve.hpp>
#include <nrtrack/run/simulate_run.hpp>
#include "subcommand.hpp"

#include <nrtrack/dds/link.hpp>
#include <nrtrack/runlog/run_log.hpp>
#include <nrtrack/sim/plant.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

namespace nrtrack::cli {
namespace {

namespace px4 = dds::px4;
namespace ros2 = dds::ros2;

// PX4's COM_OF_LOSS_T default: offboard is lost when its heartbeat or setpoints stop this long.
constexpr double kDefaultOffboardLossS = 1.0;
// PX4's MPC_LAND_SPEED default, m/s, for the simulated landing.
constexpr double kLandSpeed = 0.7;
// vehicle_status is sent at this divisor of the odometry rate and at every change.
constexpr int kStatusDivisor = 10;

struct PlantOptions {
  SimulateOptions run;
  DdsLinkOptions link;
  double rate_hz = 100.0;
  double offboard_loss_s = kDefaultOffboardLossS;
  std::string log;
  bool json = false;
};

// What PX4 would be doing: armed or not, the mode, and when the offboard stream was last heard.
struct Autopilot {
  bool armed = false;
  uint8_t nav_state = px4::kNavStateAutoLoiter;
  bool failsafe = false;
  double last_heartbeat = -1e9, last_setpoint = -1e9;
  bool flying() const { return armed && nav_state == px4::kNavStateOffboard; }
};

class DdsPlant {
 public:
  DdsPlant(const PlantOptions& o, const plugins::Vehicle& v, const LinkSetup& link,
           const trajectory::Trajectory& reference, const sim::Options& sopt, bool quiet)
      : o_(o),
        v_(v),
        link_(link),
        ref_(reference),
        sopt_(sopt),
        quiet_(quiet),
        dist_(v, sopt_),
        plant_(v, sopt_, reference, dist_),
        queue_(v.nu(), static_cast<size_t>(std::ceil(sopt_.input_delay_s * 2000.0)) + 8),
        y_(v.nx()),
        participant_(static_cast<uint32_t>(o.link.domain)),
        wait_(participant_) {
    if (link.kind == dds::LinkKind::kPx4) {
      odom_w_.emplace(participant_, px4_msgs_msg_dds__VehicleOdometry__desc, link.odometry);
      status_w_.emplace(participant_, px4_msgs_msg_dds__VehicleStatus__desc, link.status);
      mode_r_.emplace(participant_, px4_msgs_msg_dds__OffboardControlMode__desc, link.offboard_mode);
      rates_r_.emplace(participant_, px4_msgs_msg_dds__VehicleRatesSetpoint__desc, link.rates_setpoint);
      cmd_r_.emplace(participant_, px4_msgs_msg_dds__VehicleCommand__desc, link.command, dds::kCommandDepth);
      for (const dds::Endpoint* r :
           {static_cast<dds::Endpoint*>(&*mode_r_), static_cast<dds::Endpoint*>(&*rates_r_),
            static_cast<dds::Endpoint*>(&*cmd_r_)})
        wait_.attach(*r);
    } else {
      ros_odom_w_.emplace(participant_, nav_msgs_msg_dds__Odometry__desc, link.ros_odometry);
      wrench_r_.emplace(participant_, geometry_msgs_msg_dds__WrenchStamped__desc, link.wrench);
      wait_.attach(*wrench_r_);
    }
    const auto& info = v.info();
    log_.state_names.assign(info.state_names, info.state_names + v.nx());
    log_.input_names.assign(info.input_names, info.input_names + v.nu());
    log_.output_state.assign(info.output_state, info.output_state + info.ny);
    log_.input_lo = plant_.lo;
    log_.input_hi = plant_.hi;
    rest_here();
  }

  // Runs until --duration has passed or a stop signal came; false when the plant diverged.
  bool run(std::optional<double> duration) {
    const double period = 1.0 / o_.rate_hz;
    t0_ = monotonic_s();
    char ready[200];
    std::snprintf(ready, sizeof ready, "odometry on %s at %.6g Hz",
                  (link_.kind == dds::LinkKind::kPx4 ? link_.odometry : link_.ros_odometry).c_str(),
                  o_.rate_hz);
    event(0.0, "ready", ready);
    double next_publish = 0.0;
    while (!stop_signal()) {
      double now = monotonic_s() - t0_;
      if (duration && now >= *duration) break;
      if (now < next_publish) {
        wait_.wait(std::chrono::nanoseconds(static_cast<int64_t>((next_publish - now) * 1e9)));
        now = monotonic_s() - t0_;
      }
      if (!advance_to(now)) return false;
      receive(now);
      check_offboard_loss(now);
      if (now >= next_publish) {
        publish(now, published_ % kStatusDivisor == 0);
        next_publish += period;
        if (next_publish < now) next_publish = now + period;  // a stall: no burst to catch up
      }
    }
    advance_to(monotonic_s() - t0_);
    return true;
  }

  const std::vector<FlightEvent>& events() const { return events_; }
  void note(const std::string& kind, const std::string& detail) { event(t_, kind, detail); }
  runlog::RunLog& log() { return log_; }
  size_t published() const { return published_; }
  size_t commands() const { return commands_; }
  double elapsed() const { return t_; }
  const std::string& divergence() const { return divergence_; }

 private:
  void event(double t, const std::string& kind, const std::string& detail) {
    add_event(events_, t, kind, detail, quiet_);
    status_changed_ = true;
  }

  // At rest where the vehicle is now (hold, land, disarmed): PX4's own position control is not
  // modelled, so the plant stops at once at its pose, in the vehicle's equilibrium there.
  void rest_here() {
    const auto& info = v_.info();
    double pose[trajectory::kOutputs] = {};
    for (int i = 0; i < info.ny && i < trajectory::kOutputs; ++i) pose[i] = plant_.x[info.output_state[i]];
    v_.equilibrium(pose, plant_.x.data(), plant_.u.data());
    plant_.settle_actuators();
  }

  bool advance_to(double now) {
    if (now <= t_) return true;
    if (autopilot_.flying()) {
      plant_.advance(t_, now, queue_);
      if (auto why = sim::divergence(v_, plant_.x, now); !why.empty()) {
        divergence_ = why;
        event(now, "diverged", why);
        return false;
      }
    } else if (autopilot_.nav_state == px4::kNavStateAutoLand && autopilot_.armed) {
      const int z = v_.info().output_state[2];  // NED: down is positive, the ground at z = 0
      plant_.x[z] = std::min(0.0, plant_.x[z] + kLandSpeed * (now - t_));
      if (plant_.x[z] >= 0.0) {
        autopilot_.armed = false;
        event(now, "disarmed", "landed");
      }
    }
    t_ = now;
    return true;
  }

  void start_flying(double now, const std::string& how) {
    t_offboard_ = now;
    event(now, "offboard", how);
  }

  void enter_hold(double now, uint8_t nav, const std::string& kind, const std::string& why) {
    const bool was_flying = autopilot_.flying();
    autopilot_.nav_state = nav;
    if (was_flying) rest_here();
    event(now, kind, why);
  }

  void receive(double now) {
    if (link_.kind == dds::LinkKind::kRos2) {
      wrench_r_->take([&](const ros2::WrenchStamped& w) {
        double u[4];
        dds::input_from_wrench(w, u);
        if (!std::all_of(u, u + 4, [](double x) { return std::isfinite(x); })) {
          event(now, "rejected", "a wrench with a non-finite value");
          return;
        }
        ++commands_;
        autopilot_.last_heartbeat = autopilot_.last_setpoint = now;
        if (!autopilot_.armed) {  // once held, it stays held (as PX4's failsafe does)
          // The ROS 2 link has no arming: the first wrench hands the vehicle to the controller.
          autopilot_.armed = true;
          autopilot_.nav_state = px4::kNavStateOffboard;
          start_flying(now, "wrench commands streaming on " + link_.wrench);
        }
        if (autopilot_.flying()) queue_.push(now + sopt_.input_delay_s, u);
      });
      return;
    }
    mode_r_->take([&](const px4::OffboardControlMode& m) {
      if (!m.body_rate) {
        if (!warned_mode_)
          event(now, "rejected", "offboard_control_mode without body_rate (this plant flies rates)");
        warned_mode_ = true;
        return;
      }
      autopilot_.last_heartbeat = now;
    });
    rates_r_->take([&](const px4::VehicleRatesSetpoint& s) {
      const double throttle = -static_cast<double>(s.thrust_body[2]);
      const double u[4] = {flightlog::thrust_from_throttle(link_.thrust_map, throttle), s.roll, s.pitch,
                           s.yaw};
      if (!std::all_of(u, u + 4, [](double x) { return std::isfinite(x); })) {
        event(now, "rejected", "a rates setpoint with a non-finite value");
        return;
      }
      ++commands_;
      autopilot_.last_setpoint = now;
      if (autopilot_.flying())
        queue_.push(now + sopt_.input_delay_s, u);
      else
        pending_ = std::vector<double>(u, u + 4);
    });
    cmd_r_->take([&](const px4::VehicleCommand& c) { command(now, c); });
  }

  void command(double now, const px4::VehicleCommand& c) {
    char detail[160];
    if (c.command == px4::kCmdComponentArmDisarm) {
      const bool arm = c.param1 > 0.5f;
      if (arm == autopilot_.armed) return;
      const bool was_flying = autopilot_.flying();
      autopilot_.armed = arm;
      if (!arm) rest_here();
      event(now, arm ? "armed" : "disarmed", "VEHICLE_CMD_COMPONENT_ARM_DISARM");
      if (!was_flying && autopilot_.flying()) begin_offboard(now);
    } else if (c.command == px4::kCmdDoSetMode && c.param2 == px4::kMainModeOffboard) {
      const double heard = now - autopilot_.last_heartbeat;
      if (heard > o_.offboard_loss_s) {
        std::snprintf(detail, sizeof detail,
                      "offboard refused: no offboard_control_mode heartbeat for %.3g s", heard);
        event(now, "rejected", detail);
        return;
      }
      if (autopilot_.nav_state == px4::kNavStateOffboard) return;
      const bool was_flying = autopilot_.flying();
      autopilot_.nav_state = px4::kNavStateOffboard;
      autopilot_.failsafe = false;
      status_changed_ = true;
      if (!was_flying && autopilot_.flying())
        begin_offboard(now);
      else
        event(now, "mode", "offboard (flies once armed)");
    } else if (c.command == px4::kCmdDoSetMode && c.param2 == px4::kMainModeAuto &&
               c.param3 == px4::kAutoSubModeLoiter) {
      if (autopilot_.nav_state != px4::kNavStateAutoLoiter)
        enter_hold(now, px4::kNavStateAutoLoiter, "hold", "commanded (auto loiter)");
    } else if (c.command == px4::kCmdNavLand) {
      if (autopilot_.nav_state != px4::kNavStateAutoLand)
        enter_hold(now, px4::kNavStateAutoLand, "land", "commanded (VEHICLE_CMD_NAV_LAND)");
    } else {
      std::snprintf(detail, sizeof detail, "vehicle command %u not simulated",
                    static_cast<unsigned>(c.command));
      event(now, "ignored", detail);
    }
  }

  void begin_offboard(double now) {
    if (pending_) queue_.push(now, pending_->data());
    start_flying(now, "armed and in offboard");
  }

  void check_offboard_loss(double now) {
    if (autopilot_.nav_state != px4::kNavStateOffboard) return;
    const double quiet = now - std::min(autopilot_.last_heartbeat, autopilot_.last_setpoint);
    if (quiet <= o_.offboard_loss_s) return;
    char why[160];
    std::snprintf(why, sizeof why, "offboard lost: no %s for %.3g s (timeout %.3g s)",
                  link_.kind == dds::LinkKind::kPx4 ? "setpoint or heartbeat" : "wrench", quiet,
                  o_.offboard_loss_s);
    autopilot_.failsafe = true;
    enter_hold(now, px4::kNavStateAutoLoiter, "hold", why);
  }

  void publish(double now, bool status_due) {
    dist_.measure(plant_.x, y_);
    const auto t_us = static_cast<uint64_t>(std::llround(now * 1e6));
    if (link_.kind == dds::LinkKind::kPx4) {
      px4::VehicleOdometry m;
      dds::odometry_from_state(y_.data(), plant_.actuated() + 1, t_us, m);  // the rates flown
      odom_w_->write(m);
      if (status_due || status_changed_) {
        px4::VehicleStatus s{};
        s.timestamp = t_us;
        s.arming_state = autopilot_.armed ? px4::kArmingStateArmed : px4::kArmingStateDisarmed;
        s.nav_state = s.nav_state_user_intention = autopilot_.nav_state;
        s.vehicle_type = px4::kVehicleTypeRotaryWing;
        s.failsafe = autopilot_.failsafe;
        s.system_id = s.component_id = 1;
        s.pre_flight_checks_pass = true;
        status_w_->write(s);
        status_changed_ = false;
      }
    } else {
      ros2::Odometry m;
      dds::odometry_from_state(y_.data(), now, m);
      ros_odom_w_->write(m);
    }
    ++published_;
    log_row(now);
  }

  // One truth row: the true state and the input acting; the reference is --trajectory from the
  // moment the vehicle went offboard (r(0) before), which is what `fly` follows with the same one.
  void log_row(double now) {
    double r[trajectory::kOutputs];
    ref_.sample(t_offboard_ ? std::max(0.0, now - *t_offboard_) : 0.0, r, nullptr, nullptr);
    sim::log_row(log_, now, plant_.x, plant_.u, r, -1, 0);
  }

  const PlantOptions& o_;
  const plugins::Vehicle& v_;
  const LinkSetup& link_;
  const trajectory::Trajectory& ref_;
  sim::Options sopt_;
  bool quiet_;
  sim::Disturbances dist_;
  sim::Plant plant_;
  sim::CommandQueue queue_;
  std::vector<double> y_;
  dds::Participant participant_;
  dds::DataWait wait_;
  std::optional<dds::Writer<px4::VehicleOdometry>> odom_w_;
  std::optional<dds::Writer<px4::VehicleStatus>> status_w_;
  std::optional<dds::Reader<px4::OffboardControlMode>> mode_r_;
  std::optional<dds::Reader<px4::VehicleRatesSetpoint>> rates_r_;
  std::optional<dds::Reader<px4::VehicleCommand>> cmd_r_;
  std::optional<dds::Writer<ros2::Odometry>> ros_odom_w_;
  std::optional<dds::Reader<ros2::WrenchStamped>> wrench_r_;
  Autopilot autopilot_;
  std::optional<std::vector<double>> pending_;  // the newest setpoint before offboard
  std::optional<double> t_offboard_;
  std::vector<FlightEvent> events_;
  runlog::RunLog log_;
  double t0_ = 0.0, t_ = 0.0;
  size_t published_ = 0, commands_ = 0;
  bool status_changed_ = true, warned_mode_ = false;
  std::string divergence_;
};

void run(PlantOptions& o, const Globals& g) {
  const std::vector<std::string> inputs{o.run.trajectory, o.run.vehicle};
  check_outputs({{"--log", o.log}}, inputs);
  if (!(o.rate_hz > 0 && o.rate_hz <= 10000))
    throw Failure("--rate must be a frequency > 0 and <= 10000 Hz (got " + exact_number(o.rate_hz) +
                  ")");
  if (!(o.offboard_loss_s > 0 && std::isfinite(o.offboard_loss_s)))
    throw Failure("--offboard-loss-timeout must be a positive, finite time in s");
  auto registry = open_registry(g);
  auto vehicle = make_vehicle(*registry, o.run.vehicle, o.run.vehicle_sets);
  const auto& v = vehicle.vehicle;
  const LinkSetup link = resolve_link(o.link, v, "plant");
  const trajectory::Options topt = trajectory_options(o.run, vehicle);
  const std::shared_ptr<const trajectory::Trajectory> traj = make_trajectory(o.run.trajectory, vehicle, topt);
  sim::Options sopt = sim_options(o.run, v.nx(), v.nu());
  start_at(topt.start, v, sopt);
  if (sopt.plant_step_s > 1.0 / o.rate_hz)
    throw Failure("--plant-step must be no longer than one odometry period (1 / --rate)");

  catch_stop_signals();
  // Before the participant: Cyclone's receive threads inherit the scheduling.
  const std::string rt = o.link.rt ? request_realtime() : "";
  std::optional<DdsPlant> plant;
  try {
    plant.emplace(o, v, link, *traj, sopt, g.quiet);  // events on stderr, --json on stdout
  } catch (const dds::DdsError& e) {
    throw Failure(e.what(), kRunFailed);
  } catch (const std::runtime_error& e) {
    throw Failure(e.what());  // the simulator's option checks
  }
  if (o.link.rt) plant->note("rt", rt);
  bool ok = false;
  try {
    ok = plant->run(o.run.duration);
  } catch (const dds::DdsError& e) {
    throw Failure(e.what(), kRunFailed);
  }
  if (stop_signal()) plant->note("stopped", stop_signal_name());

  auto& log = plant->log();
  log.metadata["vehicle"] = v.name();
  log.metadata["plant"] = v.name();
  log.metadata["trajectory"] = traj->name();
  log.metadata["source"] = "nrtrack plant --dds (truth)";
  log.metadata["link"] = dds::link_name(link.kind);
  log.metadata["period_s"] = exact_number(1.0 / o.rate_hz);
  log.metadata["nrtrack_version"] = NRTRACK_VERSION;
  log.metadata["events"] = events_object(plant->events());
  if (!o.log.empty()) runlog::write_csv(log, o.log);
  JsonWriter j;
  j.begin_object()
      .field("vehicle", v.name())
      .field("link", dds::link_name(link.kind))
      .field("trajectory", traj->name())
      .field("rate_hz", o.rate_hz)
      .field("duration_s", plant->elapsed())
      .field("offboard_loss_timeout_s", o.offboard_loss_s)
      .field("odometry_published", static_cast<unsigned long long>(plant->published()))
      .field("commands_received", static_cast<unsigned long long>(plant->commands()))
      .field("diverged", !ok);
  if (!ok) j.field("message", plant->divergence());
  write_events(j, plant->events());
  j.end_object();
  if (o.json)
    std::cout << j.str() << "\n";
  else if (!g.quiet)
    std::printf("nrtrack plant: %s on DDS (%s), %.2f s, %zu odometry messages, %zu commands, %zu events\n",
                v.name().c_str(), dds::link_name(link.kind), plant->elapsed(), plant->published(),
                plant->commands(), plant->events().size());
  if (!ok) throw Failure(plant->divergence(), kRunFailed);
}

const Registration reg{
    "plant", 15, [](CLI::App& parent, Globals& g) {
      auto o = std::make_shared<PlantOptions>();
      auto* cmd = parent.add_subcommand(
          "plant",
          "Run the simulator's plant as a vehicle on DDS (PX4 offboard for the quadrotor, ROS 2 "
          "topics for the blimp), for `fly` to fly against");
      add_run_options(cmd, o->run,
                      {"controller", "config", "set", "plant", "plant-set", "latency", "cpu-scale", "pil",
                       "mcu-hz", "pil-timeout"});
      cmd->get_option("--duration")
          ->description(
              time_help("How long the plant runs, > 0 (default: until SIGINT/SIGTERM)", TimeUnit::kSeconds));
      cmd->get_option("--trajectory")
          ->description(
              "The plant starts at rest on its r(0); its truth log's reference, from offboard entry");
      add_dds_link_options(cmd, o->link);
      cmd->add_option("--rate", o->rate_hz, "Odometry messages per second, > 0 and <= 10000")
          ->capture_default_str();
      as_time_option(
          cmd->add_option("--offboard-loss-timeout", o->offboard_loss_s,
                          "Hold when the offboard heartbeat or setpoints stop this long, > 0 (PX4's "
                          "COM_OF_LOSS_T)")
              ->capture_default_str(),
          TimeUnit::kSeconds);
      cmd->add_option("--log", o->log,
                      "Write the plant's truth (state and input acting) as CSV (docs/log-format.md)")
          ->type_name("FILE.csv");
      cmd->add_flag("--json", o->json, "Print the summary and events as JSON");
      cmd->callback([o, &g] { run(*o, g); });
    }};

}  // namespace
}  // namespace nrtrack::cli
