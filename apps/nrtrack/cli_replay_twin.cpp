// SPDX-License-Identifier: BSD-3-Clause
// cli_replay_twin.cpp — `replay LOG --twin`: the flight's twin. What the flight flew (its own
// reference, start, controller and compute times) and the conditions it flew in (the world force
// the model leaves unexplained, as a steady wind and a gust level; the measurement noise),
// estimated from the log and flown through the same run as `simulate`
// (docs/replay.md#flight-twin---twin).
#include "replay.hpp"

#include "identify.hpp"

#include <nrtrack/run/platform.hpp>
#include <nrtrack/run/resolve.hpp>
#include <nrtrack/run/yaml_file.hpp>

#include <nrtrack/config/param_set.hpp>
#include <nrtrack/metrics/metrics.hpp>
#include <nrtrack/metrics/paper.hpp>
#include <nrtrack/runlog/number_text.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace nrtrack::cli::replay {

std::string metadata_or_empty(const flightlog::FlightLog& log, const std::string& key) {
  const auto it = log.log.metadata.find(key);
  return it == log.log.metadata.end() ? std::string() : it->second;
}

bool held_sample(const runlog::RunLog& log, size_t r) {
  if (r == 0) return false;
  const size_t nx = log.nx();
  return std::equal(log.x.begin() + static_cast<long>(r * nx), log.x.begin() + static_cast<long>((r + 1) * nx),
                    log.x.begin() + static_cast<long>((r - 1) * nx));
}

namespace {

// gust_level's calibration, on simulated blimp flights (NR, nr-blimp-hardware, plant blimp_flown;
// circle_horz, fig8_horz, helix_spin; gusts 0 to 0.02 N): its band keeps half of an
// Ornstein-Uhlenbeck force's standard deviation (tau 2 s), on top of 0.001 N that the commands
// shows without any gust (tracking and noise), which is removed in quadrature.
constexpr double kGustBandShare = 0.5;
constexpr double kGustFreeBandN = 0.001;

std::string numbers_text(const std::vector<double>& v) {
  std::string out;
  for (double x : v) {
    if (!out.empty()) out += ',';
    runlog::append_number(out, x);
  }
  return out;
}

// Median absolute deviation scaled to a standard deviation: outliers (mocap glitches) do not
// inflate it.
double robust_std(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  const double median = *mid;
  for (double& x : v) x = std::fabs(x - median);
  std::nth_element(v.begin(), mid, v.end());
  return 1.4826 * *mid;
}

// The measurement noise of each state: white noise n on a smooth signal leaves
// d_r = x_r - (x_{r-1} + x_{r+1}) / 2 with variance 1.5 sigma^2 (the signal's part is O(h^2)).
// Rows next to a held sample are left out (they difference to nothing).
std::vector<double> noise_per_state(const runlog::RunLog& log, size_t begin) {
  const size_t nx = log.nx(), rows = log.rows();
  std::vector<double> sigma(nx, 0.0);
  for (size_t i = 0; i < nx; ++i) {
    std::vector<double> d;
    for (size_t r = begin + 1; r + 1 < rows; ++r) {
      if (held_sample(log, r) || held_sample(log, r + 1)) continue;
      const double v = log.x[r * nx + i] - 0.5 * (log.x[(r - 1) * nx + i] + log.x[(r + 1) * nx + i]);
      if (std::isfinite(v)) d.push_back(v);
    }
    sigma[i] = robust_std(std::move(d)) / std::sqrt(1.5);
  }
  return sigma;
}

// The world force the model leaves unexplained, row by row, and its mean.
struct Disturbance {
  std::array<double, 3> mean{};
  std::vector<double> t;                 // the rows with a whole window
  std::vector<std::array<double, 3>> f;  // N, world frame
};

// The force the model leaves unexplained: on each row, the world acceleration the vehicle showed
// (positions differenced over +-W, a triangular average over 2W) less the one the model gives
// for the logged state and command (J f(x, u), averaged alike), as a world force through
// (J B)^-1. Its mean is the steady force (net weight, an air current); its fluctuation the gusts.
Disturbance unexplained_force(const flightlog::FlightLog& log, const plugins::Vehicle& v, const ModelIo& io,
                              size_t begin) {
  constexpr double W = 1.0;
  const size_t nx = v.nx(), nu = v.nu();
  constexpr int kDirections = 4;
  std::vector<double> x(nx), u(nu), lo(nu), hi(nu), f_u(nx), f_c(nx);
  std::vector<double> dx(nx * kDirections), du(nu * kDirections, 0.0), xdot(nx), dxdot(nx * kDirections);
  v.input_limits(lo.data(), hi.data());
  int pos[3];
  for (int k = 0; k < 3; ++k) pos[k] = v.output_state(k);
  const auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  struct Row {
    double t;
    std::array<double, 3> p, a_model;
    double a[3][3];
  };
  std::vector<Row> rows;
  for (size_t r = begin; r < log.log.rows(); ++r) {
    if (held_sample(log.log, r) || !io.state(log, r, x.data()) || !io.input(log, r, u.data())) continue;
    for (size_t k = 0; k < nu; ++k) u[k] = std::clamp(u[k], lo[k], hi[k]);
    v.f(x.data(), u.data(), f_u.data());
    for (size_t i = 0; i < nx; ++i) dx[i] = f_u[i];
    for (int c = 0; c < 3; ++c) {
      double e[3] = {0, 0, 0};
      e[c] = 1.0;
      v.f_ext(x.data(), u.data(), e, f_c.data());
      for (size_t i = 0; i < nx; ++i) dx[(c + 1) * nx + i] = f_c[i] - f_u[i];
    }
    v.jvp(x.data(), u.data(), kDirections, dx.data(), du.data(), xdot.data(), dxdot.data());
    Row row{log.log.t[r], {x[pos[0]], x[pos[1]], x[pos[2]]}, {}, {}};
    for (int p = 0; p < 3; ++p) {
      row.a_model[p] = dxdot[pos[p]];
      for (int c = 0; c < 3; ++c) row.a[p][c] = dxdot[(c + 1) * nx + pos[p]];
    }
    rows.push_back(row);
  }
  Disturbance out;
  if (rows.size() < 3) return out;
  const auto position_at = [&](double t, int axis) {
    const auto it = std::lower_bound(rows.begin(), rows.end(), t, [](const Row& r, double v) { return r.t < v; });
    if (it == rows.begin()) return it->p[axis];
    if (it == rows.end()) return rows.back().p[axis];
    const Row& b = *it;
    const Row& a = *(it - 1);
    return b.t > a.t ? a.p[axis] + (b.p[axis] - a.p[axis]) * (t - a.t) / (b.t - a.t) : b.p[axis];
  };
  size_t lo_i = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    const double t = rows[i].t;
    if (t - W < rows.front().t || t + W > rows.back().t) continue;
    while (rows[lo_i].t < t - W) ++lo_i;
    std::array<double, 3> model{};
    double wsum = 0;
    for (size_t k = lo_i; k < rows.size() && rows[k].t <= t + W; ++k) {
      const double w = 1.0 - std::fabs(rows[k].t - t) / W;
      for (int p = 0; p < 3; ++p) model[p] += w * rows[k].a_model[p];
      wsum += w;
    }
    double res[3];
    for (int p = 0; p < 3; ++p)
      res[p] = (position_at(t + W, p) - 2.0 * rows[i].p[p] + position_at(t - W, p)) / (W * W) - model[p] / wsum;
    const double det = det3(rows[i].a);
    if (!(std::fabs(det) > 0) || !std::isfinite(det)) continue;
    std::array<double, 3> F{};
    for (int c = 0; c < 3; ++c) {  // Cramer's rule
      double m[3][3];
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) m[p][q] = q == c ? res[p] : rows[i].a[p][q];
      F[c] = det3(m) / det;
    }
    if (!std::isfinite(F[0]) || !std::isfinite(F[1]) || !std::isfinite(F[2])) continue;
    for (int c = 0; c < 3; ++c) out.mean[c] += F[c];
    out.t.push_back(t);
    out.f.push_back(F);
  }
  for (double& m : out.mean) m = out.f.empty() ? 0.0 : m / static_cast<double>(out.f.size());
  return out;
}

// Moving average of one axis of `f` over a window of `w` s centred on each row (times `t`).
std::vector<double> moving_average(const std::vector<double>& t, const std::vector<std::array<double, 3>>& f,
                                   int axis, double w) {
  std::vector<double> out(t.size());
  size_t lo = 0, hi = 0;
  double sum = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    while (hi < t.size() && t[hi] <= t[i] + 0.5 * w) sum += f[hi++][axis];
    while (t[lo] < t[i] - 0.5 * w) sum -= f[lo++][axis];
    out[i] = sum / static_cast<double>(hi - lo);
  }
  return out;
}

// The gust level: the unexplained force's fluctuation at the gusts' time scale (the band between
// a 2 s and a 10 s average, which leaves out the noise and the trajectory's own slow motion), per
// axis, less what it shows without gusts, scaled by the band's share of an Ornstein-Uhlenbeck
// force of correlation time tau = 2 s (the calibration at the top of this file; tests/replay).
double gust_level(const Disturbance& h) {
  if (h.t.size() < 3 || h.t.back() - h.t.front() < 20.0) return kTwinGustN;  // too short to tell
  double var = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const auto fast = moving_average(h.t, h.f, axis, 2.0), slow = moving_average(h.t, h.f, axis, 10.0);
    double s = 0, s2 = 0;
    for (size_t i = 0; i < fast.size(); ++i) {
      const double d = fast[i] - slow[i];
      s += d;
      s2 += d * d;
    }
    const double n = static_cast<double>(fast.size());
    var += s2 / n - (s / n) * (s / n);
  }
  return std::sqrt(std::max(0.0, var / 3.0 - kGustFreeBandN * kGustFreeBandN)) / kGustBandShare;
}

// The computer the flight ran on, as an installed platform: the log's own (an nrtrack log names
// it), else the paper's for the vehicle (docs/platforms.md). Empty when none is installed.
std::string flight_platform(const flightlog::FlightLog& log) {
  if (const std::string own = metadata_or_empty(log, "platform"); !own.empty() && !find_installed("platforms", own).empty())
    return own;
  const std::string paper = log.vehicle == "quadrotor" ? "paper-quadrotor-rpi4" : "paper-blimp-laptop";
  return find_installed("platforms", paper).empty() ? std::string() : paper;
}

// The controller's model: the log's vehicle, but for the paper's hardware quadrotor the one
// identified from its flights when installed (quadrotor_flown): the flown controllers held the
// vehicle up at its hover throttle, which is the identified mass through the platform's curve, so
// the nominal 1.75 kg would make every twin sag (docs/replay.md#flight-twin---twin).
std::string twin_vehicle(const flightlog::FlightLog& log) {
  const std::string nominal = default_vehicle(log);
  const bool paper_hardware = nominal == "quadrotor_hw" && logged_option(log, "vehicle").empty();
  const char* flown = "quadrotor_flown";
  return paper_hardware && config::find_config(NRTRACK_KIND_VEHICLE, flown) ? flown : nominal;
}

// --twin-set KEY=VALUE into `s`; `overridden` collects the keys.
void apply_twin_sets(const Options& o, SimulateOptions& s, std::vector<std::string>* overridden) {
  for (const auto& kv : o.twin_sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw Failure("--twin-set '" + kv + "': expected KEY=VALUE with a simulate option as KEY (wind, noise, "
                    "gust, input-delay, plant, x0, ...)");
    const std::string key = kv.substr(0, eq);
    if (key == "trajectory" || key == "latency" || key == "pil" || key == "mcu-hz")
      throw Failure("--twin-set " + key + ": the twin flies the log's own " +
                    (key == "trajectory" ? "reference" : "compute times") + "; it cannot be set");
    set_simulate_option(s, key, YAML::Node(kv.substr(eq + 1)), "--twin-set " + kv);
    if (overridden) overridden->push_back(key);
  }
}

}  // namespace

Twin fly_twin(const flightlog::FlightLog& log, const flightlog::Report& report, const Options& o,
              const plugins::Registry& registry) {
  if (!log.no_reference.empty()) throw Failure(log.path + ": --twin flies the log's reference: " + log.no_reference);
  const std::string vehicle_spec = o.vehicle.empty() ? twin_vehicle(log) : o.vehicle;
  if (vehicle_spec.empty())
    throw Failure(log.path + ": the log does not say which vehicle flew; give --vehicle NAME|FILE.yaml");
  const VehicleSetup model = make_vehicle(registry, vehicle_spec, o.vehicle_sets);
  const ModelIo io = model_io(log, model.vehicle, o.thrust_map);
  // A log with part of the state (the quadrotor's x, y, z, yaw) starts the twin from a state whose
  // missing part is fitted to its first window, as `identify` fits it.
  const identify::Recipe* recipe = identify::recipe_for(model.plugin->desc->name);
  const bool partial = !io.usable && io.inputs_usable && recipe;
  if (!io.usable && !partial) throw Failure(log.path + ": --twin cannot start the model from this log: " + io.why_not);
  if (!model.vehicle.has_f_ext())
    throw Failure("--twin: vehicle '" + model.vehicle.name() + "' takes no world-frame force (f_ext), so the "
                  "flight's conditions cannot be flown");
  const runlog::RunLog& run = log.log;
  const size_t nx = model.vehicle.nx(), nu = model.vehicle.nu(), rows = run.rows();

  Twin tw;
  tw.options.vehicle = vehicle_spec;
  tw.options.vehicle_sets = o.vehicle_sets;
  // The plant: a simulated flight's own (its log names it); a real one's, the vehicle identified
  // from the flights (`<vehicle>_flown`, docs/identify.md) when one is installed.
  if (log.format == "nrtrack" && log.platform == "sim") {
    tw.options.plant = logged_option(log, "plant");
  } else if (const std::string flown = model.vehicle.name() + "_flown"; config::find_config(NRTRACK_KIND_VEHICLE, flown)) {
    tw.options.plant = flown;
  }
  tw.options.input_delay_ms = kTwinInputDelayMs;
  // The first row with a finite state and command that is not a held sample.
  size_t start = 0;
  std::vector<double> x0(nx), u0(nu);
  std::optional<identify::Flight> flight;  // a partial-state log in the model's units
  std::optional<std::array<double, 3>> window_force;  // a partial-state log's steady force
  if (partial) {
    // Fitted on the plant the twin will fly (its lag, its mass) with the twin's delay, as resolved
    // with the --twin-set overrides.
    SimulateOptions flown = tw.options;
    apply_twin_sets(o, flown, nullptr);
    const bool own_plant = !flown.plant.empty() || !flown.plant_sets.empty();
    std::optional<VehicleSetup> plant;
    if (own_plant)
      plant.emplace(make_vehicle(registry, flown.plant.empty() ? flown.vehicle : flown.plant, flown.plant_sets,
                                 "--plant-set"));
    const plugins::Vehicle& fit_on = plant ? plant->vehicle : model.vehicle;
    flight = identify::prepare_flight(log, fit_on, recipe->plan);
    identify::Conditions c;
    c.delay_s = flown.input_delay_ms * 1e-3;
    // The first window with measured rows to fit (a vehicle at rest repeats its rows: held).
    x0.clear();
    for (size_t w = 0; w < flight->windows.size() && x0.size() != nx; ++w) {
      start = flight->windows[w];
      x0 = identify::fitted_state(fit_on, *flight, start, c, recipe->scoring);
    }
    if (x0.size() != nx)
      throw Failure(log.path + ": --twin: no window has the measured rows to estimate the states the log lacks");
    for (size_t i = 0; i < nx; ++i)
      if (flight->column[i] < 0) tw.fitted_states.push_back(model.vehicle.info().state_names[i]);
    // The flight's steady force, as `identify` solves it per flight from its windows: the vertical
    // part is the flight's thrust scale (battery, propellers) against the identified mass. The
    // horizontal part is left out: it is the attitude the windows cannot see (docs/identify.md).
    const identify::WindowScore score =
        identify::score_windows(fit_on, {&*flight}, {c}, recipe->force_scoring, 1);
    window_force = std::array<double, 3>{0.0, 0.0, score.forces[0][2]};
    tw.force_rows = score.flight_samples[0];
  } else {
    while (start < rows && (held_sample(run, start) || !io.state(log, start, x0.data()) || !io.input(log, start, u0.data())))
      ++start;
  }
  if (start + 2 >= rows) throw Failure(log.path + ": --twin needs at least 3 rows with a finite state and command");
  for (size_t r = 1; r < rows; ++r) tw.held_rows += held_sample(run, r) ? 1 : 0;
  tw.rows = rows;
  tw.start_row = start;
  const double t0 = run.t[start];

  // The reference as flown, on the flight's time base from its start row.
  std::vector<double> times;
  std::vector<trajectory::Vec4> points;
  for (size_t r = start; r < rows; ++r) {
    const double t = run.t[r] + log.reference_lead_s - t0;
    const double* ref = &run.ref[r * 4];
    if (!(std::isfinite(ref[0]) && std::isfinite(ref[1]) && std::isfinite(ref[2]) && std::isfinite(ref[3])) ||
        (!times.empty() && !(t > times.back())))
      continue;
    // Yaw continuous (nrtrack's references are unwrapped): a logger that wraps it, or a reference
    // that jumps home by whole turns (the spin flights' last rows), is the same heading, which the
    // flown controllers took as such; a spline through the jump would spin the twin back.
    double yaw = ref[3];
    if (!points.empty()) yaw = points.back()[3] + metrics::wrap_angle(yaw - points.back()[3]);
    times.push_back(t);
    points.push_back({ref[0], ref[1], ref[2], yaw});
  }
  GivenInputs given;
  const std::string name = std::filesystem::path(log.path).stem().string();
  try {
    given.reference = trajectory::through_samples(name + " (flown reference)", times, points);
  } catch (const trajectory::TrajectoryError& e) {
    throw Failure(log.path + ": the logged reference cannot be flown: " + e.what());
  }

  // The flight's compute times, drawn per step (the paper's rule skips the first rows); another
  // controller computes as the platform says it does on that computer.
  tw.controller = o.controller.empty() ? log.controller : o.controller;
  if (tw.controller.empty()) throw Failure(log.path + ": the log does not say which controller flew; give --controller NAME");
  const std::string platform_name = flight_platform(log);
  std::optional<Platform> platform;
  if (!platform_name.empty()) platform = load_platform(platform_name);
  const bool as_flown = tw.controller == log.controller;
  if (as_flown) {
    if (const auto* col = log.find_extra(log.compute_column); col && log.compute_column_to_ms > 0)
      for (size_t r = std::max(start, flightlog::PaperBlock::kSkippedRows); r < col->values.size(); ++r)
        if (const double ms = col->values[r] * log.compute_column_to_ms; std::isfinite(ms) && ms >= 0)
          given.compute_samples_s.push_back(ms * 1e-3);
    if (given.compute_samples_s.empty())
      throw Failure(log.path + ": --twin needs the log's compute times (no " +
                    (log.compute_column.empty() ? std::string("compute column") : log.compute_column) + " values)");
    const auto entry = platform ? platform->find(tw.controller, model.vehicle.name(), "") : std::nullopt;
    given.architecture = entry ? entry->latency.architecture : sim::Latency::Architecture::kBlocking;
    char desc[200];
    std::snprintf(desc, sizeof desc, "the log's %s, %zu steps drawn per step, %s", log.compute_column.c_str(),
                  given.compute_samples_s.size(),
                  given.architecture == sim::Latency::Architecture::kBlocking ? "blocking" : "decoupled");
    given.compute_description = desc;
  } else if (!platform) {
    throw Failure("--twin --controller " + tw.controller + ": no installed platform says how it computes on the "
                  "flight's computer");
  }

  // The conditions: the force the model leaves unexplained (its mean the twin's wind, its
  // fluctuation the gust level), the noise, and the stated delay.
  // A partial-state log cannot give the force row by row (it needs the model's acceleration at
  // each row): its steady force comes from the windows above, and it flies no gusts (stated,
  // docs/replay.md#flight-twin---twin).
  const Disturbance disturbance = partial ? Disturbance{} : unexplained_force(log, model.vehicle, io, start);
  const auto force = tw.force_n = window_force ? *window_force : disturbance.mean;
  if (!partial) tw.force_rows = disturbance.f.size();
  std::vector<double> noise = noise_per_state(run, start);
  if (partial) {  // the logged states' noise on their model states, none on the fitted ones
    std::vector<double> mapped(nx, 0.0);
    for (size_t i = 0; i < nx; ++i)
      if (flight->column[i] >= 0) mapped[i] = noise[static_cast<size_t>(flight->column[i])];
    noise = mapped;
  }
  tw.noise = noise;
  tw.gust_n = partial ? 0.0 : gust_level(disturbance);

  SimulateOptions& s = tw.options;
  s.controller = tw.controller;
  s.config = o.config;
  if (s.config.empty())
    if (const std::string hw = tw.controller + "-" + model.vehicle.name() + "-hardware";
        config::find_config(NRTRACK_KIND_CONTROLLER, hw, ""))
      s.config = hw;
  s.sets = o.sets;
  s.x0 = numbers_text(x0);
  // The controller starts from the command in effect before the start row's step: the previous
  // row's (row r logs the command computed at r); at row 0 the controller's own initial input.
  if (std::vector<double> before(nu); start > 0 && io.input(log, start - 1, before.data())) s.u0 = numbers_text(before);
  s.wind = numbers_text({force[0], force[1], force[2]});
  s.noise = numbers_text(noise);
  s.gust = tw.gust_n;
  s.duration = run.t[rows - 1] - t0;
  apply_twin_sets(o, s, &tw.overridden);

  tw.run = simulate_run(s, registry, as_flown ? nullptr : &*platform, {}, nullptr, &given);
  tw.compute_description = as_flown ? given.compute_description : platform_name + ": " + tw.run.log.metadata["compute_model"];
  // The twin scored by the flight's own rule, as the flight was.
  tw.paper_rule = report.paper.rule;
  if (report.paper.rule == "blimp") {
    const double v = metrics::paper_blimp_rmse(tw.run.log);
    tw.paper.emplace_back("rmse_blimp", std::isfinite(v) ? std::optional<double>(v) : std::nullopt);
  } else if (report.paper.rule == "quadrotor") {
    // The flight's rule pairs each logged (lookahead) reference with the state that much later;
    // the twin's log holds the reference of its own instant, so it pairs with no lookahead.
    metrics::QuadRule rule = report.paper.quad_rule;
    rule.lookahead_s = 0;
    for (const bool clip : {true, false}) {
      rule.clip = clip;
      const metrics::QuadRmse q = metrics::paper_quad_rmse(tw.run.log, rule);
      tw.paper.emplace_back(clip ? "rmse_quad_clipped" : "rmse_quad_with_transients",
                            q.defined ? std::optional<double>(q.rmse) : std::nullopt);
    }
  }
  return tw;
}

}  // namespace nrtrack::cli::replay
