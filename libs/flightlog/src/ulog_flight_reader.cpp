// SPDX-License-Identifier: BSD-3-Clause
// ulog_flight_reader.cpp — PX4 ULog → FlightLog (see ulog_flight.hpp for the mapping).
#include <nrtrack/flightlog/ulog_flight.hpp>
#include <nrtrack/runlog/file_text.hpp>
#include <nrtrack/runlog/run_log.hpp>
#include <nrtrack/ulog/container.hpp>
#include <nrtrack/ulog/error.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace nrtrack::flightlog {

namespace {

using runlog::LogError;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A topic's samples of some fields, held (zero-order) between samples: value_at(t) is the
// latest sample at or before t, NaN before the first.
class HeldSeries {
 public:
  HeldSeries(const ulog::Topic& topic, const std::vector<std::string>& paths) {
    time_ = topic.timestamps();
    for (const auto& p : paths) values_.push_back(topic.column(p));
  }
  size_t size() const { return time_.size(); }
  // Advances a cursor; rows come in non-decreasing time, so the whole pass is linear.
  double at(uint64_t t, size_t field, size_t& cursor) const {
    while (cursor < time_.size() && time_[cursor] <= t) ++cursor;
    return cursor == 0 ? kNaN : values_[field][cursor - 1];
  }

 private:
  std::vector<uint64_t> time_;
  std::vector<std::vector<double>> values_;
};

const ulog::Topic* with_samples(const ulog::LogContainer& log, const char* name) {
  const ulog::Topic* t = log.topic(name);
  return t && !t->empty() ? t : nullptr;
}

bool has_fields(const ulog::Topic& t, std::initializer_list<const char*> paths) {
  return std::all_of(paths.begin(), paths.end(), [&](const char* p) { return t.find_field(p) != nullptr; });
}

std::string first_error_text(const ulog::LogContainer& log, const std::string& path) {
  const ulog::ParseError& e = log.errors().front();
  return path + ": byte " + std::to_string(e.offset) + ": " + std::string(ulog::to_string(e.kind)) + ": " +
         e.detail;
}

// The reference source: topic, its x/y/z/yaw paths, and a validity field to honour (may be "").
struct SetpointSource {
  const ulog::Topic* topic = nullptr;
  std::vector<std::string> paths;  // x, y, z, yaw
  std::string valid;
};

SetpointSource find_setpoint(const ulog::LogContainer& log) {
  SetpointSource s;
  if (const auto* t = with_samples(log, "vehicle_local_position_setpoint"); t && has_fields(*t, {"x", "y", "z", "yaw"})) {
    s.topic = t;
    s.paths = {"x", "y", "z", "yaw"};
  } else if (const auto* t2 = with_samples(log, "trajectory_setpoint")) {
    if (has_fields(*t2, {"position[0]", "position[1]", "position[2]", "yaw"})) {
      s.topic = t2;
      s.paths = {"position[0]", "position[1]", "position[2]", "yaw"};
    } else if (has_fields(*t2, {"x", "y", "z", "yaw"})) {
      s.topic = t2;
      s.paths = {"x", "y", "z", "yaw"};
    }
  }
  if (!s.topic) {
    if (const auto* t3 = with_samples(log, "position_setpoint_triplet");
        t3 && has_fields(*t3, {"current.x", "current.y", "current.z", "current.yaw", "current.position_valid"})) {
      s.topic = t3;
      s.paths = {"current.x", "current.y", "current.z", "current.yaw", "current.position_valid"};
      s.valid = "current.position_valid";
    }
  }
  return s;
}

void quaternion_to_euler(double w, double x, double y, double z, double& roll, double& pitch, double& yaw) {
  roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
  yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
}

}  // namespace

FlightLog read_ulog_flight(const std::string& path, const ULogReadOptions& options) {
  return read_ulog_flight(path, runlog::read_file_text(path), options);
}

FlightLog read_ulog_flight(const std::string& path, std::string_view bytes, const ULogReadOptions& options) {
  ulog::LogContainer log;
  try {
    log = ulog::load_log(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), path);
  } catch (const ulog::UlogError& e) {
    throw LogError(e.what());
  }
  FlightLog out;
  out.path = path;
  out.format = "ulog";
  out.platform = "hardware";
  if (log.error_count() > 0) {
    if (!options.allow_damaged)
      throw LogError(first_error_text(log, path) + " (" + std::to_string(log.error_count()) +
                     " problem(s) in all; --allow-damaged replays the readable part)");
    for (const auto& e : log.errors())
      out.warnings.push_back("byte " + std::to_string(e.offset) + ": " + std::string(ulog::to_string(e.kind)) +
                             ": " + e.detail);
  }
  const auto info = log.info_strings();
  for (const auto& [key, value] : info)
    if (key.rfind("perf_", 0) != 0 && key.size() < 40 && value.size() < 200) out.log.metadata["ulog." + key] = value;
  // PX4's simulation builds name their board "PX4_SITL" (ver_hw).
  if (const auto hw = info.find("ver_hw"); hw != info.end() && hw->second.find("SITL") != std::string::npos)
    out.platform = "sim";

  const ulog::Topic* position = with_samples(log, "vehicle_local_position");
  if (!position || !has_fields(*position, {"x", "y", "z"}))
    throw LogError(path + ": the log has no vehicle_local_position samples: nothing to replay "
                   "(nrtrack replay " + path + " --topics lists what it holds)");
  // The rows are its samples' times: a format without them leaves nothing to put rows at.
  if (!position->timestamp_field())
    throw LogError(path + ": vehicle_local_position has no integer 'timestamp' field: its samples "
                   "cannot be placed in time");

  if (const auto* status = with_samples(log, "vehicle_status")) {
    if (status->find_field("vehicle_type") ? status->value(0, "vehicle_type") == 1
                                           : status->find_field("is_rotary_wing") && status->value(0, "is_rotary_wing") != 0)
      out.vehicle = "quadrotor";
  }
  out.controller = "px4";

  runlog::RunLog& run = out.log;
  run.state_names = {"x", "y", "z", "vx", "vy", "vz", "roll", "pitch", "yaw"};
  run.output_state = {0, 1, 2, 8};

  const std::vector<uint64_t> stamps = position->timestamps();
  std::vector<std::string> position_paths = {"x", "y", "z"};
  for (const char* v : {"vx", "vy", "vz"})
    position_paths.push_back(position->find_field(v) ? v : "x");
  const bool has_velocity = position->find_field("vx") != nullptr;
  const char* heading = position->find_field("heading") ? "heading" : position->find_field("yaw") ? "yaw" : nullptr;
  if (heading) position_paths.push_back(heading);
  const HeldSeries pos(*position, position_paths);

  std::optional<HeldSeries> attitude;
  if (const auto* a = with_samples(log, "vehicle_attitude"); a && has_fields(*a, {"q[0]", "q[1]", "q[2]", "q[3]"}))
    attitude.emplace(*a, std::vector<std::string>{"q[0]", "q[1]", "q[2]", "q[3]"});
  else
    out.warnings.push_back("no vehicle_attitude samples: roll and pitch unknown, yaw from the position estimate");

  std::optional<HeldSeries> rates;
  double thrust_sign = 1;
  if (const auto* r = with_samples(log, "vehicle_rates_setpoint"); r && has_fields(*r, {"roll", "pitch", "yaw"})) {
    std::vector<std::string> paths = {"roll", "pitch", "yaw"};
    if (r->find_field("thrust_body[2]")) {
      paths.push_back("thrust_body[2]");
      thrust_sign = -1;  // thrust_body is FRD: negative z pushes up
    } else if (r->find_field("thrust")) {
      paths.push_back("thrust");
    }
    if (paths.size() == 4) {
      rates.emplace(*r, paths);
      run.input_names = {"throttle", "roll_rate", "pitch_rate", "yaw_rate"};
      run.input_lo = {0.0, -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                      -std::numeric_limits<double>::infinity()};
      run.input_hi = {1.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity()};
    }
  }
  if (!rates) out.warnings.push_back("no vehicle_rates_setpoint samples: no inputs to show");

  const SetpointSource setpoint = find_setpoint(log);
  std::optional<HeldSeries> reference;
  if (setpoint.topic) {
    reference.emplace(*setpoint.topic, setpoint.paths);
    run.metadata["reference_topic"] = setpoint.topic->name();
  } else {
    out.no_reference =
        "the log has no position setpoint samples (vehicle_local_position_setpoint, trajectory_setpoint "
        "or position_setpoint_triplet): there is no reference to track against";
  }

  const size_t rows = stamps.size();
  run.reserve(rows);
  size_t cp = 0, ca = 0, cr = 0, cs = 0;
  double yaw_prev = kNaN, yaw_unwrapped = kNaN;
  double ref_yaw_prev = kNaN, ref_yaw_unwrapped = kNaN;
  const uint64_t t0 = log.start_timestamp() <= stamps.front() ? log.start_timestamp() : stamps.front();
  for (size_t r = 0; r < rows; ++r) {
    const uint64_t ts = stamps[r];
    run.t.push_back(static_cast<double>(ts - t0) * 1e-6);
    double s[9];
    for (size_t k = 0; k < 3; ++k) s[k] = pos.at(ts, k, cp);
    for (size_t k = 3; k < 6; ++k) s[k] = has_velocity ? pos.at(ts, k, cp) : kNaN;
    double roll = kNaN, pitch = kNaN, yaw = heading ? pos.at(ts, 6, cp) : kNaN;
    if (attitude) {
      const double w = attitude->at(ts, 0, ca), x = attitude->at(ts, 1, ca), y = attitude->at(ts, 2, ca),
                   z = attitude->at(ts, 3, ca);
      if (std::isfinite(w)) quaternion_to_euler(w, x, y, z, roll, pitch, yaw);
    }
    // Unwrap yaw so it is continuous like the nrtrack and paper logs.
    if (std::isfinite(yaw)) {
      if (std::isfinite(yaw_prev)) {
        double d = std::remainder(yaw - yaw_prev, 2 * std::numbers::pi);
        yaw_unwrapped += d;
      } else {
        yaw_unwrapped = yaw;
      }
      yaw_prev = yaw;
    }
    s[6] = roll;
    s[7] = pitch;
    s[8] = std::isfinite(yaw) ? yaw_unwrapped : kNaN;
    run.x.insert(run.x.end(), s, s + 9);
    if (rates) {
      run.u.push_back(thrust_sign * rates->at(ts, 3, cr));
      for (size_t k = 0; k < 3; ++k) run.u.push_back(rates->at(ts, k, cr));
    }
    double ref[4] = {kNaN, kNaN, kNaN, kNaN};
    if (reference) {
      const bool valid = setpoint.valid.empty() || reference->at(ts, 4, cs) != 0.0;
      if (valid)
        for (size_t k = 0; k < 4; ++k) ref[k] = reference->at(ts, k, cs);
      if (std::isfinite(ref[3])) {
        if (std::isfinite(ref_yaw_prev))
          ref_yaw_unwrapped += std::remainder(ref[3] - ref_yaw_prev, 2 * std::numbers::pi);
        else
          ref_yaw_unwrapped = ref[3];
        ref_yaw_prev = ref[3];
        ref[3] = ref_yaw_unwrapped;
      }
    }
    run.ref.insert(run.ref.end(), ref, ref + 4);
    run.solve_ns.push_back(-1);  // PX4 logs hold no controller compute time
    run.flags.push_back(0);
  }
  if (reference) {
    bool any = false;
    for (size_t r = 0; r < rows && !any; ++r) any = std::isfinite(run.ref[r * 4]);
    if (!any)
      out.no_reference = "the log's " + setpoint.topic->name() + " (" + std::to_string(setpoint.topic->size()) +
                         (setpoint.topic->size() == 1 ? " sample" : " samples") +
                         ") gives no local position setpoint during the logged flight: there is no "
                         "reference to track against";
  }
  out.period_s = 0;
  if (!out.vehicle.empty()) run.metadata["vehicle"] = out.vehicle;
  run.metadata["controller"] = out.controller;
  run.metadata["source_format"] = out.format;
  return out;
}

}  // namespace nrtrack::flightlog
