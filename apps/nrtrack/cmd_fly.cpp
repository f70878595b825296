// SPDX-License-Identifier: BSD-3-Clause
// cmd_fly.cpp — `nrtrack fly --dds`: a controller plugin flying a real vehicle (or `plant --dds`)
// over DDS. Pre-flight checks, setpoints streamed before the switch to offboard, the reference
// started on offboard entry, one controller step per odometry sample at the controller's rate,
// the watchdog and the faults that stop the setpoints and command hold or land (docs/fly.md).
#include "dds_link.hpp"
#include "fly_safety.hpp"
#include <nrtrack/run/metrics_json.hpp>
#include <nrtrack/run/option_numbers.hpp>
#include <nrtrack/run/parallel_runs.hpp>
#include <nrtrack/run/resolve.hpp>
#include <nrtrack/run/simulate_run.hpp>
#include "subcommand.hpp"

#include <nrtrack/dds/link.hpp>
#include <nrtrack/plot/run_plot.hpp>
#include <nrtrack/runlog/run_log.hpp>
#include <nrtrack/sim/plant.hpp>
#include <nrtrack/sim/simulator.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <iostream>
#include <memory>
#include <optional>

#include <sys/resource.h>

namespace nrtrack::cli {
namespace {

namespace px4 = dds::px4;
namespace ros2 = dds::ros2;

// PX4 wants setpoints streaming before it accepts offboard; its own examples send ten.
constexpr int kSetpointsBeforeSwitch = 10;
// With --arm, the mode and arm commands are repeated this often until the vehicle reports both.
constexpr double kCommandRetryS = 1.0;
constexpr double kWatchdogPeriods = 3.0;

struct FlyOptions {
  SimulateOptions run;
  DdsLinkOptions link;
  FlySafetyOptions safety;
  bool arm = false, dry_run = false, start_now = false, json = false;
  std::string on_fault = "hold";
  std::string log, plot;
};

// One odometry sample as the model's state.
struct Sample {
  std::vector<double> x;
  double t_vehicle = 0.0;   // the vehicle's own clock, s
  double t_received = 0.0;  // this machine's monotonic clock when taken, s
};

struct Stop {
  bool fault = false;
  std::string kind, reason;
};

class Flight {
 public:
  Flight(const FlyOptions& o, const plugins::Vehicle& model, plugins::Controller& controller,
         const trajectory::Trajectory& reference, const LinkSetup& link, double duration_s, bool quiet)
      : o_(o),
        model_(model),
        controller_(controller),
        reference_(reference),
        link_(link),
        ref_(sim::as_reference(reference)),
        period_(controller.period()),
        duration_(duration_s),
        quiet_(quiet),
        participant_(static_cast<uint32_t>(o.link.domain)),
        wait_(participant_),
        u_(model.nu()),
        u_hover_(model.nu()) {
    if (link.kind == dds::LinkKind::kPx4) {
      odom_r_.emplace(participant_, px4_msgs_msg_dds__VehicleOdometry__desc, link.odometry);
      status_r_.emplace(participant_, px4_msgs_msg_dds__VehicleStatus__desc, link.status);
      wait_.attach(*odom_r_);
      if (!o.dry_run) {
        mode_w_.emplace(participant_, px4_msgs_msg_dds__OffboardControlMode__desc, link.offboard_mode);
        rates_w_.emplace(participant_, px4_msgs_msg_dds__VehicleRatesSetpoint__desc, link.rates_setpoint);
        cmd_w_.emplace(participant_, px4_msgs_msg_dds__VehicleCommand__desc, link.command,
                       dds::kCommandDepth);
      }
    } else {
      ros_odom_r_.emplace(participant_, nav_msgs_msg_dds__Odometry__desc, link.ros_odometry);
      wait_.attach(*ros_odom_r_);
      if (!o.dry_run)
        wrench_w_.emplace(participant_, geometry_msgs_msg_dds__WrenchStamped__desc, link.wrench);
    }
    sample_.x.assign(model.nx(), 0.0);
    const auto& info = model.info();
    log_.state_names.assign(info.state_names, info.state_names + model.nx());
    log_.input_names.assign(info.input_names, info.input_names + model.nu());
    log_.output_state.assign(info.output_state, info.output_state + info.ny);
    log_.input_lo.resize(model.nu());
    log_.input_hi.resize(model.nu());
    controller.input_limits(log_.input_lo.data(), log_.input_hi.data());
    log_.reserve(static_cast<size_t>(duration_s / period_) + 16);
    t0_ = monotonic_s();
  }

  // The pre-flight checks on what the vehicle sends; throws Failure with the numbers.
  void preflight() {
    std::vector<double> stamps;
    const double until = monotonic_s() + o_.safety.preflight_s;
    for (double now; (now = monotonic_s()) < until;) {
      wait_.wait(std::chrono::nanoseconds(static_cast<int64_t>((until - now) * 1e9)));
      while (take_odometry()) {
        stamps.push_back(sample_.t_vehicle);
        check_preflight_state(sample_.x, model_);
      }
    }
    const std::string topic = link_.kind == dds::LinkKind::kPx4 ? link_.odometry : link_.ros_odometry;
    check_preflight_rate(stamps, period_, o_.safety.preflight_s, topic, o_.link.domain);
    check_preflight_pose(sample_.x, model_, reference_, o_.safety);
    add(0.0, "preflight", preflight_summary(stamps, sample_.x, model_, reference_));
  }

  // Streams setpoints until the vehicle is in offboard (arming and switching it with --arm), then
  // tracks the reference; returns why it stopped.
  Stop fly() {
    const bool engage_at_once = o_.dry_run || o_.start_now || link_.kind == dds::LinkKind::kRos2;
    hover_input();
    const double wait_until = monotonic_s() + o_.safety.offboard_wait_s;
    double next_step = -1e9, last_command = -1e300;
    int streamed = 0;
    double last_odometry = sample_.t_received;
    for (;;) {
      if (stop_signal()) return {false, "signal", stop_signal_name()};
      const double now = monotonic_s();
      const double age = now - last_odometry;
      if (age > kWatchdogPeriods * period_) {
        char why[200];
        std::snprintf(why, sizeof why, "no odometry for %.1f ms (%.0f control periods of %.1f ms)", age * 1e3,
                      kWatchdogPeriods, period_ * 1e3);
        return {true, "watchdog", why};
      }
      if (!engaged_ && now > wait_until) {
        char why[200];
        std::snprintf(why, sizeof why,
                      "the vehicle did not enter offboard within %.3g s (armed: %s, nav_state %d)",
                      o_.safety.offboard_wait_s, armed_ ? "yes" : "no", nav_state_);
        return {false, "timeout", why};
      }
      wait_.wait(std::chrono::nanoseconds(
          static_cast<int64_t>(std::max(0.0, last_odometry + kWatchdogPeriods * period_ - now) * 1e9) +
          1000));
      watch_status();
      if (engaged_ && link_.kind == dds::LinkKind::kPx4 && !o_.dry_run && !o_.start_now &&
          nav_state_ != px4::kNavStateOffboard)
        return {false, "left-offboard",
                "the vehicle left offboard (nav_state " + std::to_string(nav_state_) + ")"};
      bool fresh = false;
      while (take_odometry()) fresh = true;
      if (!fresh) continue;
      last_odometry = sample_.t_received;
      // One step per control period on a grid of the vehicle's clock (a tenth of a period early
      // is on time); samples in between only feed the watchdog. After a gap the grid starts anew.
      if (sample_.t_vehicle < next_step - 0.1 * period_) continue;
      next_step += period_;
      if (next_step < sample_.t_vehicle + 0.5 * period_) next_step = sample_.t_vehicle + period_;
      if (!engaged_) {
        if (engage_at_once || (armed_ && nav_state_ == px4::kNavStateOffboard)) {
          engage();
        } else {
          stream_hover();
          if (o_.arm && ++streamed >= kSetpointsBeforeSwitch && now - last_command > kCommandRetryS) {
            send_command(px4::kCmdDoSetMode, px4::kModeCustom, px4::kMainModeOffboard);
            send_command(px4::kCmdComponentArmDisarm, 1.0f);
            last_command = now;
          }
          continue;
        }
      }
      const double t = sample_.t_vehicle - t_vehicle0_;
      if (t > duration_ + 1e-9) return {false, "done", "the trajectory is flown"};
      if (auto stop = step(t)) return *stop;
    }
  }

  // Stops the setpoints and hands the vehicle to its autopilot: hold (or land).
  void hand_over(bool land, const std::string& why) {
    const double t = elapsed();
    if (o_.dry_run) return add(t, land ? "land" : "hold", why + "; dry run: nothing sent");
    if (link_.kind == dds::LinkKind::kRos2) {
      std::fill(u_.begin(), u_.end(), 0.0);
      ros2::WrenchStamped w;
      dds::wrench_from_input(u_.data(), sample_.t_vehicle, w);
      wrench_w_->write(w);
      return add(t, "hold", why + "; a zero wrench sent, commands stopped");
    }
    if (land)
      send_command(px4::kCmdNavLand);
    else
      send_command(px4::kCmdDoSetMode, px4::kModeCustom, px4::kMainModeAuto, px4::kAutoSubModeLoiter);
    add(t, land ? "land" : "hold",
        why + (land ? "; VEHICLE_CMD_NAV_LAND sent" : "; DO_SET_MODE auto loiter sent"));
  }

  void add(double t, const std::string& kind, const std::string& detail) {
    add_event(events_, t, kind, detail, quiet_);
  }
  double elapsed() const { return monotonic_s() - t0_; }
  runlog::RunLog& log() { return log_; }
  const std::vector<FlightEvent>& events() const { return events_; }
  const std::vector<double>& latencies_us() const { return latency_us_; }
  const std::vector<double>& jitter_us() const { return jitter_us_; }
  size_t deadline_misses() const { return misses_; }
  size_t published() const { return published_; }
  bool engaged() const { return engaged_; }
  // CPU of this process (every thread, DDS's too) over the tracked part, % of one core; NaN if none.
  double cpu_percent() const {
    if (!engaged_ || !(wall_end_ > wall_begin_)) return std::nan("");
    return 100.0 * (cpu_end_ - cpu_begin_) / (wall_end_ - wall_begin_);
  }
  void finish() {
    wall_end_ = monotonic_s();
    cpu_end_ = cpu_seconds();
  }

 private:
  static double cpu_seconds() {
    rusage r{};
    getrusage(RUSAGE_SELF, &r);
    return static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
  }

  // Takes the newest waiting odometry into sample_; false when none was waiting.
  bool take_odometry() {
    bool got = false;
    // ψ continues the previous sample's (the first, from 0, lands in (-pi, pi]).
    const double psi = sample_.x[model_.info().output_state[3]];
    if (link_.kind == dds::LinkKind::kPx4) {
      odom_r_->take([&](const px4::VehicleOdometry& m) {
        dds::state_from_odometry(m, psi, sample_.x.data());
        sample_.t_vehicle = 1e-6 * static_cast<double>(m.timestamp_sample);
        got = true;
      });
    } else {
      ros_odom_r_->take([&](const ros2::Odometry& m) {
        dds::state_from_odometry(m, psi, sample_.x.data());
        sample_.t_vehicle = m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec;
        got = true;
      });
    }
    if (got) sample_.t_received = monotonic_s();
    return got;
  }

  void watch_status() {
    if (!status_r_) return;
    status_r_->take([&](const px4::VehicleStatus& s) {
      const bool armed = s.arming_state == px4::kArmingStateArmed;
      if (armed != armed_) add(elapsed(), armed ? "armed" : "disarmed", "vehicle_status");
      if (s.nav_state != nav_state_ && s.nav_state == px4::kNavStateOffboard)
        add(elapsed(), "offboard", "vehicle_status");
      armed_ = armed;
      nav_state_ = s.nav_state;
    });
  }

  void hover_input() {
    const auto& info = model_.info();
    double pose[trajectory::kOutputs] = {};
    for (int i = 0; i < info.ny && i < trajectory::kOutputs; ++i) pose[i] = sample_.x[info.output_state[i]];
    std::vector<double> x(model_.nx());
    model_.equilibrium(pose, x.data(), u_hover_.data());
  }

  void stream_hover() {
    u_ = u_hover_;
    publish();
  }

  void engage() {
    engaged_ = true;
    t_vehicle0_ = sample_.t_vehicle;
    controller_.reset(0.0, sample_.x.data(), u_hover_.data());
    add(elapsed(), "start",
        o_.dry_run ? "reference started (dry run: nothing is published)"
        : o_.start_now || link_.kind == dds::LinkKind::kRos2 ? "reference started at once"
                                                             : "reference started on offboard entry");
    wall_begin_ = monotonic_s();
    cpu_begin_ = cpu_seconds();
  }

  std::optional<Stop> step(double t) {
    const auto& x = sample_.x;
    if (!std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); }))
      return Stop{true, "fault", "a non-finite state was received: " + sim::state_text(model_, x)};
    if (auto breach = geofence_breach(x, model_, o_.safety))
      return Stop{true, "geofence", "geofence breach: " + *breach};
    const double t0 = monotonic_s();
    std::string error;
    if (!controller_.step(t, x.data(), ref_, u_.data(), &error))
      return Stop{true, "fault", "the controller failed: " + error};
    const double t1 = monotonic_s();
    if (!std::all_of(u_.begin(), u_.end(), [](double v) { return std::isfinite(v); }))
      return Stop{true, "fault", "the controller gave a non-finite command"};
    publish();
    const double t2 = monotonic_s();
    const double latency = t2 - sample_.t_received;
    latency_us_.push_back(latency * 1e6);
    if (last_publish_ > 0) jitter_us_.push_back(std::fabs(t2 - last_publish_ - period_) * 1e6);
    last_publish_ = t2;
    uint32_t flags = runlog::kControllerTick;
    if (latency > period_) {
      flags |= runlog::kDeadlineMiss;
      ++misses_;
    }
    double r[trajectory::kOutputs];
    reference_.sample(t, r, nullptr, nullptr);
    sim::log_row(log_, t, x, u_, r, static_cast<int64_t>(std::llround((t1 - t0) * 1e9)), flags);
    return std::nullopt;
  }

  uint64_t now_us() const { return static_cast<uint64_t>(std::llround(elapsed() * 1e6)); }

  // The command u_ on the wire (nothing in a dry run).
  void publish() {
    if (o_.dry_run) return;
    if (link_.kind == dds::LinkKind::kRos2) {
      ros2::WrenchStamped w;
      dds::wrench_from_input(u_.data(), sample_.t_vehicle, w);
      wrench_w_->write(w);
    } else {
      px4::OffboardControlMode m{};
      m.timestamp = now_us();
      m.body_rate = true;
      mode_w_->write(m);
      px4::VehicleRatesSetpoint s{};
      s.timestamp = m.timestamp;
      s.roll = static_cast<float>(u_[1]);
      s.pitch = static_cast<float>(u_[2]);
      s.yaw = static_cast<float>(u_[3]);
      // PX4's normalised thrust is [0, 1] up, -z in the FRD body.
      const double throttle = std::clamp(flightlog::throttle_from_thrust(link_.thrust_map, u_[0]), 0.0, 1.0);
      s.thrust_body[2] = static_cast<float>(-throttle);
      rates_w_->write(s);
    }
    ++published_;
  }

  void send_command(uint32_t command, float p1 = 0, float p2 = 0, float p3 = 0) {
    if (o_.dry_run || !cmd_w_) return;
    px4::VehicleCommand c{};
    c.timestamp = now_us();
    c.command = command;
    c.param1 = p1, c.param2 = p2, c.param3 = p3;
    c.target_system = c.target_component = c.source_system = 1;
    c.source_component = 1;
    c.from_external = true;
    cmd_w_->write(c);
  }

  const FlyOptions& o_;
  const plugins::Vehicle& model_;
  plugins::Controller& controller_;
  const trajectory::Trajectory& reference_;
  const LinkSetup& link_;
  nrtrack_reference ref_;
  double period_, duration_;
  bool quiet_;
  dds::Participant participant_;
  dds::DataWait wait_;
  std::optional<dds::Reader<px4::VehicleOdometry>> odom_r_;
  std::optional<dds::Reader<px4::VehicleStatus>> status_r_;
  std::optional<dds::Writer<px4::OffboardControlMode>> mode_w_;
  std::optional<dds::Writer<px4::VehicleRatesSetpoint>> rates_w_;
  std::optional<dds::Writer<px4::VehicleCommand>> cmd_w_;
  std::optional<dds::Reader<ros2::Odometry>> ros_odom_r_;
  std::optional<dds::Writer<ros2::WrenchStamped>> wrench_w_;
  Sample sample_;
  std::vector<double> u_, u_hover_;
  bool engaged_ = false, armed_ = false;
  int nav_state_ = -1;
  double t0_ = 0, t_vehicle0_ = 0, last_publish_ = -1;
  double wall_begin_ = 0, wall_end_ = 0, cpu_begin_ = 0, cpu_end_ = 0;
  std::vector<double> latency_us_, jitter_us_;
  size_t misses_ = 0, published_ = 0;
  std::vector<FlightEvent> events_;
  runlog::RunLog log_;
};

void write_stats(JsonWriter& j, const char* key, const std::vector<double>& us, const char* why_none) {
  j.key(key).begin_object();
  if (us.empty()) {
    j.key("median_us").null().key("p99_us").null().key("max_us").null().field("reason", why_none);
  } else {
    const auto s = metrics::compute(us, 0.0);
    j.field("median_us", s.median_us)
        .field("p99_us", s.p99_us)
        .field("max_us", s.max_us)
        .field("samples", s.samples);
  }
  j.end_object();
}

void run(FlyOptions& o, const Globals& g) {
  const std::vector<std::string> inputs{o.run.trajectory, o.run.config, o.run.vehicle};
  check_outputs({{"--log", o.log}, {"--plot", o.plot}}, inputs);
  if (o.arm && o.dry_run) throw Failure("--arm and --dry-run: a dry run publishes nothing, so it never arms");
  if (o.on_fault != "hold" && o.on_fault != "land")
    throw Failure("--on-fault must be hold or land (got '" + o.on_fault + "')");
  check_safety_options(o.safety);
  auto registry = open_registry(g);
  auto model = make_vehicle(*registry, o.run.vehicle, o.run.vehicle_sets);
  const LinkSetup link = resolve_link(o.link, model.vehicle, "fly");
  auto setup = make_controller(*registry, o.run.controller, o.run.config, o.run.sets, model);
  const trajectory::Options topt = trajectory_options(o.run, model);
  const std::shared_ptr<const trajectory::Trajectory> traj = make_trajectory(o.run.trajectory, model, topt);
  if (o.run.duration && !(*o.run.duration > 0 && std::isfinite(*o.run.duration)))
    throw Failure("--duration must be a positive, finite time in s");
  const double duration = o.run.duration.value_or(traj->duration());
  const double period = setup.controller.period();
  if (duration < period)
    throw Failure("the flight is shorter than one control period (" + exact_number(period) + " s)");
  check_trajectory_in_geofence(*traj, duration, o.safety);

  const bool quiet = g.quiet;  // events go to stderr, --json to stdout
  std::optional<Flight> flight;
  catch_stop_signals();
  // Before the participant: Cyclone's receive threads inherit the scheduling.
  const std::string rt = o.link.rt ? request_realtime() : "";
  try {
    flight.emplace(o, model.vehicle, setup.controller, *traj, link, duration, quiet);
    if (o.link.rt) flight->add(0.0, "rt", rt);
    flight->preflight();
  } catch (const dds::DdsError& e) {
    throw Failure(e.what(), kRunFailed);
  }
  Stop stop;
  try {
    stop = flight->fly();
    flight->finish();
    if (stop.fault) flight->add(flight->elapsed(), stop.kind, stop.reason);
    if (flight->engaged() && stop.kind != "left-offboard") {
      const bool land = stop.fault && o.on_fault == "land";
      flight->hand_over(land, stop.fault              ? "fault"
                              : stop.kind == "signal" ? stop.reason + " received"
                                                      : stop.reason);
    } else if (stop.kind == "signal" || stop.kind == "timeout") {
      flight->add(flight->elapsed(), stop.kind, stop.reason);
    }
  } catch (const dds::DdsError& e) {
    throw Failure(e.what(), kRunFailed);
  }

  auto& log = flight->log();
  log.metadata["vehicle"] = model.vehicle.name();
  log.metadata["vehicle_config"] = model.config_path.empty() ? "defaults" : model.config_path;
  log.metadata["controller"] = setup.controller.name();
  log.metadata["controller_config"] = setup.config_path.empty() ? "defaults" : setup.config_path;
  log.metadata["trajectory"] = traj->name();
  log.metadata["speed"] = exact_number(o.run.speed);
  log.metadata["period_s"] = exact_number(period);
  log.metadata["compute_model"] = "measured live (fly)";
  log.metadata["source"] = o.dry_run ? "nrtrack fly --dds --dry-run" : "nrtrack fly --dds";
  log.metadata["link"] = dds::link_name(link.kind);
  log.metadata["nrtrack_version"] = NRTRACK_VERSION;
  for (const auto& key : simulate_option_keys())
    if (const auto values = simulate_option_values(o.run, key); !values.empty())
      log.metadata["option." + key] =
          nlohmann::json(values).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  log.metadata["events"] = events_object(flight->events());
  auto tracking = metrics::tracking(log, traj->track_begin(), traj->track_end());
  if (log.rows() == 0) metrics::mark_undefined(tracking, "no controller step ran: " + stop.reason);
  auto compute = metrics::compute(metrics::solve_times_us(log), 0.0);
  compute.deadline_misses = flight->deadline_misses();
  if (!o.log.empty()) runlog::write_csv(log, o.log);
  if (!o.plot.empty()) {
    plot::RunPlotOptions popt;
    popt.notes.push_back("nrtrack fly: " + stop.kind + " (" + stop.reason + ")");
    plot::write_run_plot(log, o.plot, popt);
  }

  JsonWriter j;
  j.begin_object()
      .field("vehicle", model.vehicle.name())
      .field("controller", setup.controller.name())
      .field("trajectory", traj->name())
      .field("speed", o.run.speed)
      .field("period_s", period)
      .field("duration_s", log.rows() ? log.t.back() : 0.0)
      .field("link", dds::link_name(link.kind))
      .field("dry_run", o.dry_run)
      .field("completed", stop.kind == "done")
      .field("stop", stop.kind)
      .field("message", stop.reason);
  j.key("configs")
      .begin_object()
      .field("vehicle", model.config_path.empty() ? std::string("defaults") : model.config_path)
      .field("controller", setup.config_path.empty() ? std::string("defaults") : setup.config_path)
      .end_object();
  j.key("metrics").begin_object();
  write_tracking_fields(j, tracking);
  j.end_object();
  j.key("compute").begin_object();
  write_compute_fields(j, compute);
  j.field("source", "measured").field("model", "measured live (fly)").end_object();
  write_stats(j, "latency", flight->latencies_us(), "no controller step ran");
  write_stats(j, "jitter", flight->jitter_us(), "fewer than two setpoints were published");
  j.key("cpu").begin_object();
  if (const double cpu = flight->cpu_percent(); std::isfinite(cpu))
    j.field("percent_of_one_core", cpu);
  else
    j.key("percent_of_one_core").null().field("reason", "the reference never started");
  j.end_object();
  j.field("setpoints_published", static_cast<unsigned long long>(flight->published()));
  write_events(j, flight->events());
  j.end_object();
  if (o.json)
    std::cout << j.str() << "\n";
  else if (!g.quiet) {
    std::printf("nrtrack fly: %s on %s, trajectory %s: %s\n", setup.controller.name().c_str(),
                model.vehicle.name().c_str(), traj->name().c_str(), stop.reason.c_str());
    print_tracking_figures(tracking, "cushions/holds clipped", "x, y, z, yaw together", "ticks");
  }
  if (stop.fault || stop.kind == "timeout" || stop.kind == "left-offboard")
    throw Failure(stop.reason, kRunFailed);
}

const Registration reg{
    "fly", 16, [](CLI::App& parent, Globals& g) {
      auto o = std::make_shared<FlyOptions>();
      auto* cmd = parent.add_subcommand(
          "fly",
          "Fly a controller on a vehicle over DDS: PX4 offboard (quadrotor) or ROS 2 topics (blimp); "
          "docs/fly.md");
      add_run_options(cmd, o->run,
                      {"plant", "plant-set", "plant-step", "seed", "noise", "wind", "gust", "gust-tau",
                       "input-delay", "latency", "cpu-scale", "x0", "u0", "pil", "mcu-hz", "pil-timeout"});
      cmd->get_option("--duration")
          ->description(time_help("How long the reference is flown, > 0 (default: the trajectory's length)",
                                  TimeUnit::kSeconds));
      add_dds_link_options(cmd, o->link);
      add_safety_options(cmd, o->safety);
      cmd->add_flag("--arm", o->arm,
                    "Arm the vehicle and switch it to offboard (without: stream setpoints and wait "
                    "for the pilot to switch)");
      cmd->add_flag("--dry-run", o->dry_run, "Compute and log, publish nothing (no setpoint, no command)");
      cmd->add_flag("--start-now", o->start_now, "Start the reference at once instead of on offboard entry");
      cmd->add_option("--on-fault", o->on_fault, "What a fault commands: hold or land")
          ->capture_default_str();
      cmd->add_option("--log", o->log, "Write the flight as an nrtrack run log (replay and --plot read it)")
          ->type_name("FILE.csv");
      cmd->add_option("--plot", o->plot, "Draw the flight")->type_name("FILE.svg|FILE.html");
      cmd->add_flag("--json", o->json, "Print the summary, latency and events as JSON");
      cmd->callback([o, &g] { run(*o, g); });
    }};

}  // namespace
}  // namespace nrtrack::cli
