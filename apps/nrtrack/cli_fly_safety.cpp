// SPDX-License-Identifier: BSD-3-Clause
// cli_fly_safety.cpp — geofence, pre-flight checks and --rt of `nrtrack fly` (fly_safety.hpp).
#include "fly_safety.hpp"

#include <nrtrack/run/option_numbers.hpp>
#include <nrtrack/run/resolve.hpp>
#include "subcommand.hpp"

#include <nrtrack/sim/plant.hpp>

#include <cmath>
#include <cstdio>

namespace nrtrack::cli {

namespace {

constexpr double kMinRateFraction = 0.8;  // of the controller's rate
constexpr double kFenceSampleS = 0.05;

std::array<double, 3> position(const std::vector<double>& x, const plugins::Vehicle& model) {
  const int* out = model.info().output_state;
  return {x[out[0]], x[out[1]], x[out[2]]};
}

std::optional<std::string> outside(const std::array<double, 3>& p, const std::array<double, 6>& f) {
  static const char* const kAxes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    if (!(p[i] >= f[2 * i] && p[i] <= f[2 * i + 1])) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s = %.3f m is outside the geofence's [%.3f, %.3f] m", kAxes[i], p[i],
                    f[2 * i], f[2 * i + 1]);
      return std::string(buf);
    }
  return std::nullopt;
}

}  // namespace

void add_safety_options(CLI::App* cmd, FlySafetyOptions& o) {
  cmd->add_option("--geofence", o.geofence,
                  "The box the vehicle must stay in, NED m, each min < max (default: "
                  "none); leaving it is a fault")
      ->type_name("XMIN,XMAX,YMIN,YMAX,ZMIN,ZMAX");
  cmd->add_option("--max-start-distance", o.max_start_distance_m,
                  "Refuse to start when the vehicle is farther than this from r(0), m, > 0")
      ->capture_default_str();
  as_time_option(cmd->add_option("--preflight", o.preflight_s,
                                 "How long odometry is checked before anything is "
                                 "sent, > 0")
                     ->capture_default_str(),
                 TimeUnit::kSeconds);
  as_time_option(cmd->add_option("--offboard-timeout", o.offboard_wait_s,
                                 "How long to wait for the vehicle to be armed and in offboard, > 0")
                     ->capture_default_str(),
                 TimeUnit::kSeconds);
}

void check_safety_options(FlySafetyOptions& o) {
  if (!(o.max_start_distance_m > 0 && std::isfinite(o.max_start_distance_m)))
    throw Failure("--max-start-distance must be a positive, finite distance in m");
  if (!(o.preflight_s > 0 && o.preflight_s <= 60))
    throw Failure("--preflight must be a time above 0 and at most 60 s");
  if (!(o.offboard_wait_s > 0 && std::isfinite(o.offboard_wait_s)))
    throw Failure("--offboard-timeout must be a positive, finite time in s");
  if (o.geofence.empty()) return;
  const auto v = parse_numbers(o.geofence, 6, "--geofence");
  std::array<double, 6> f{};
  for (int i = 0; i < 3; ++i) {
    if (!(v[2 * i] < v[2 * i + 1]))
      throw Failure("--geofence: each minimum must be below its maximum (" + exact_number(v[2 * i]) +
                    " >= " + exact_number(v[2 * i + 1]) + ")");
    f[2 * i] = v[2 * i], f[2 * i + 1] = v[2 * i + 1];
  }
  o.fence = f;
}

void check_trajectory_in_geofence(const trajectory::Trajectory& r, double duration_s,
                                  const FlySafetyOptions& o) {
  if (!o.fence) return;
  for (double t = 0;; t = std::min(duration_s, t + kFenceSampleS)) {
    double y[trajectory::kOutputs];
    r.sample(t, y, nullptr, nullptr);
    if (auto why = outside({y[0], y[1], y[2]}, *o.fence)) {
      char at[64];
      std::snprintf(at, sizeof at, "the reference at t = %.2f s: ", t);
      throw Failure("--geofence excludes " + std::string(t == 0 ? "the start r(0): " : at) + *why);
    }
    if (t >= duration_s) return;
  }
}

void check_preflight_state(const std::vector<double>& x, const plugins::Vehicle& model) {
  for (double v : x)
    if (!std::isfinite(v))
      throw Failure(
          "pre-flight: the received state is not finite: " + sim::state_text(model, x) + "; nothing was sent",
          kRunFailed);
}

void check_preflight_rate(const std::vector<double>& stamps_s, double period_s, double listened_s,
                          const std::string& topic, uint64_t domain) {
  char buf[320];
  if (stamps_s.empty()) {
    std::snprintf(buf, sizeof buf,
                  "pre-flight: no odometry on %s in %.3g s (DDS domain %llu): is PX4's bridge or "
                  "`nrtrack plant --dds` running? Nothing was sent",
                  topic.c_str(), listened_s, static_cast<unsigned long long>(domain));
    throw Failure(buf, kRunFailed);
  }
  const double span = stamps_s.back() - stamps_s.front();
  const double rate = stamps_s.size() > 1 && span > 0 ? static_cast<double>(stamps_s.size() - 1) / span : 0.0;
  const double needed = kMinRateFraction / period_s;
  if (rate < needed) {
    std::snprintf(buf, sizeof buf,
                  "pre-flight: odometry at %.1f Hz (%zu messages in %.3g s), below the %.0f Hz the "
                  "controller's %.0f Hz needs; nothing was sent",
                  rate, stamps_s.size(), listened_s, needed, 1.0 / period_s);
    throw Failure(buf, kRunFailed);
  }
}

void check_preflight_pose(const std::vector<double>& x, const plugins::Vehicle& model,
                          const trajectory::Trajectory& r, const FlySafetyOptions& o) {
  const auto p = position(x, model);
  if (o.fence)
    if (auto why = outside(p, *o.fence))
      throw Failure("pre-flight: the vehicle " + *why + "; nothing was sent", kRunFailed);
  double r0[trajectory::kOutputs];
  r.sample(0.0, r0, nullptr, nullptr);
  const double d = std::hypot(p[0] - r0[0], p[1] - r0[1], p[2] - r0[2]);
  if (d > o.max_start_distance_m) {
    char buf[300];
    std::snprintf(buf, sizeof buf,
                  "pre-flight: the vehicle at (%.3f, %.3f, %.3f) m is %.3f m from r(0) = (%.3f, "
                  "%.3f, %.3f) m, more than --max-start-distance %.3g m; nothing was sent",
                  p[0], p[1], p[2], d, r0[0], r0[1], r0[2], o.max_start_distance_m);
    throw Failure(buf, kRunFailed);
  }
}

std::string preflight_summary(const std::vector<double>& stamps_s, const std::vector<double>& x,
                              const plugins::Vehicle& model, const trajectory::Trajectory& r) {
  const auto p = position(x, model);
  double r0[trajectory::kOutputs];
  r.sample(0.0, r0, nullptr, nullptr);
  const double span = stamps_s.back() - stamps_s.front();
  char buf[200];
  std::snprintf(buf, sizeof buf, "odometry %.1f Hz, finite, %.3f m from r(0)",
                span > 0 ? static_cast<double>(stamps_s.size() - 1) / span : 0.0,
                std::hypot(p[0] - r0[0], p[1] - r0[1], p[2] - r0[2]));
  return buf;
}

std::optional<std::string> geofence_breach(const std::vector<double>& x, const plugins::Vehicle& model,
                                           const FlySafetyOptions& o) {
  if (!o.fence) return std::nullopt;
  return outside(position(x, model), *o.fence);
}

}  // namespace nrtrack::cli
