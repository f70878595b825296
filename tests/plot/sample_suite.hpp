// SPDX-License-Identifier: BSD-3-Clause
// sample_suite.hpp — a synthetic suite report for the report tests and the browser test: the
// blimp's circle (NR, NMPC, FBL simulated and an NR flight), a quadrotor helix with a flight log
// that has only x, y, z, yaw and a leading reference, and a section of broken runs (diverged,
// empty, missing) with hostile labels.
#pragma once

#include <nrtrack/plot/suite_report.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace nrtrack::plot::testing {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Deterministic jitter in [-1, 1] (no <random>: its distributions differ between libraries).
inline double jitter(uint64_t i, uint64_t salt) {
  uint64_t z = i * 0x9E3779B97F4A7C15ull + salt * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) / static_cast<double>(1ull << 52) - 1.0;
}

inline double wrap(double a) {
  double w = std::remainder(a, 2 * std::numbers::pi);
  return w <= -std::numbers::pi ? w + 2 * std::numbers::pi : w;
}

struct Tracking {
  double e0 = 0.3;      // initial position error [m]
  double tau = 3;       // decay [s]
  double steady = 0.02; // radial offset that stays [m]
  double wobble = 0.0;  // amplitude of a slow oscillation [m]
  double solve_us = 40; // median compute [us]
  double spike_us = 0;  // occasional spikes [us]
  uint64_t salt = 1;
};

// The blimp's horizontal circle: radius 1 m at 1.3 m height, one lap in 40 s, yaw along the
// path (the reference yaw wrapped to (-pi, pi], the state's unwrapped, so the error must wrap).
inline runlog::RunLog blimp_circle(const Tracking& k, double duration = 40, double dt = 0.01, bool flight = false) {
  runlog::RunLog log;
  log.metadata = {{"vehicle", "blimp"}, {"trajectory", "circle_horz"}};
  if (flight) {
    // A flight log's layout: fewer states, in another order, and the logger's input names.
    log.state_names = {"psi", "x", "y", "z", "vx", "vy"};
    log.output_state = {1, 2, 3, 0};
    log.input_names = {"fx", "fy", "fz", "tauz"};
  } else {
    log.state_names = {"vx", "vy", "vz", "wx", "wy", "wz", "x", "y", "z", "phi", "theta", "psi"};
    log.output_state = {6, 7, 8, 11};
    log.input_names = {"fx", "fy", "fz", "tau_z"};
  }
  log.input_lo = {-0.035, -0.035, -0.2, -0.001};
  log.input_hi = {0.035, 0.035, 0.2, 0.001};
  const size_t rows = static_cast<size_t>(duration / dt) + 1, nx = log.state_names.size();
  const double w = 2 * std::numbers::pi / 40;
  for (size_t r = 0; r < rows; ++r) {
    const double t = dt * static_cast<double>(r), a = w * t;
    const double decay = std::exp(-t / k.tau);
    const double radial = k.steady + k.wobble * std::sin(0.7 * t) + k.e0 * decay * std::cos(1.3 * t);
    const double tangential = k.e0 * decay * std::sin(1.3 * t);
    const double rad = 1 + radial;
    const double x = rad * std::cos(a) - tangential * std::sin(a), y = rad * std::sin(a) + tangential * std::cos(a);
    const double z = -1.3 + 0.25 * decay * std::cos(0.9 * t) + 0.005 * jitter(r, k.salt + 7);
    const double psi = a + 0.4 * decay * std::sin(1.1 * t) + 0.01 * std::sin(0.5 * t);
    std::vector<double> state(nx, 0.0);
    state[static_cast<size_t>(log.output_state[0])] = x;
    state[static_cast<size_t>(log.output_state[1])] = y;
    state[static_cast<size_t>(log.output_state[2])] = z;
    state[static_cast<size_t>(log.output_state[3])] = psi;
    log.t.push_back(t);
    log.x.insert(log.x.end(), state.begin(), state.end());
    log.ref.insert(log.ref.end(), {std::cos(a), std::sin(a), -1.3, wrap(a)});
    const double fx = std::clamp(0.03 * std::sin(a) - 0.05 * decay * std::cos(1.3 * t), -0.035, 0.035);
    const double fy = std::clamp(-0.03 * std::cos(a) + 0.04 * decay * std::sin(1.3 * t), -0.035, 0.035);
    const double fz = -0.15 * decay * std::cos(0.9 * t);
    const double tz = std::clamp(0.0002 + 0.002 * decay * std::cos(1.1 * t), -0.001, 0.001);
    log.u.insert(log.u.end(), {fx, fy, fz, tz});
    const bool tick = r % 5 == 0;  // controller at 20 Hz, plant at 100 Hz
    double us = k.solve_us * (1 + 0.15 * jitter(r, k.salt));
    if (k.spike_us > 0 && jitter(r, k.salt + 3) > 0.97) us += k.spike_us * (0.5 + 0.5 * jitter(r, k.salt + 5));
    log.solve_ns.push_back(tick ? static_cast<int64_t>(us * 1e3) : -1);
    log.flags.push_back(tick ? runlog::kControllerTick : 0u);
  }
  return log;
}

// A quadrotor helix: radius 1.5 m, climbing 2 m over 30 s. `lead_s` > 0 logs r(t + lead) as
// the reference (the quadrotor loggers' lookahead target); `flight` keeps only x, y, z, yaw.
inline runlog::RunLog quad_helix(const Tracking& k, double lead_s = 0, bool flight = false, double t0 = 0) {
  runlog::RunLog log;
  log.metadata = {{"vehicle", "quadrotor"}, {"trajectory", "helix"}};
  if (flight) {
    log.state_names = {"x", "y", "z", "yaw"};
    log.output_state = {0, 1, 2, 3};
    log.input_names = {"throttle", "roll_rate", "pitch_rate", "yaw_rate"};
    log.input_lo = {0, -0.8, -0.8, -0.8};
    log.input_hi = {1, 0.8, 0.8, 0.8};
  } else {
    log.state_names = {"x", "y", "z", "vx", "vy", "vz", "roll", "pitch", "yaw"};
    log.output_state = {0, 1, 2, 8};
    log.input_names = {"thrust", "p", "q", "r"};
    log.input_lo = {0, -0.8, -0.8, -0.8};
    log.input_hi = {27, 0.8, 0.8, 0.8};
  }
  const size_t nx = log.state_names.size();
  const double dt = flight ? 0.02 : 0.01, duration = 30, w = 2 * std::numbers::pi / 15;
  const auto ref = [&](double t) {
    return std::array<double, 4>{1.5 * std::sin(w * t), 1.5 - 1.5 * std::cos(w * t), -0.6 - 2.0 * t / duration,
                                 wrap(0.2 * t)};
  };
  const size_t rows = static_cast<size_t>(duration / dt) + 1;
  for (size_t r = 0; r < rows; ++r) {
    const double t = dt * static_cast<double>(r) + (flight ? 0.003 * jitter(r, 11) : 0);
    const double decay = std::exp(-t / k.tau);
    const auto p = ref(t);
    std::vector<double> state(nx, 0.0);
    state[static_cast<size_t>(log.output_state[0])] = p[0] + k.steady * std::cos(w * t) + k.e0 * decay + 0.01 * jitter(r, k.salt);
    state[static_cast<size_t>(log.output_state[1])] = p[1] + k.steady * std::sin(w * t) + k.wobble * std::sin(1.7 * t);
    state[static_cast<size_t>(log.output_state[2])] = p[2] + 0.6 * decay;
    state[static_cast<size_t>(log.output_state[3])] = 0.2 * t + 0.05 * decay;  // unwrapped
    log.t.push_back(t0 + t);
    log.x.insert(log.x.end(), state.begin(), state.end());
    const auto q = ref(t + lead_s);
    log.ref.insert(log.ref.end(), q.begin(), q.end());
    if (flight)
      log.u.insert(log.u.end(), {0.55 + 0.1 * decay + 0.02 * jitter(r, 3), 0.3 * std::cos(w * t), -0.3 * std::sin(w * t), 0.2});
    else
      log.u.insert(log.u.end(), {14.7 + 3 * decay * std::cos(2 * t), 0.3 * std::cos(w * t) + 0.5 * decay, -0.3 * std::sin(w * t), 0.2});
    double us = k.solve_us * (1 + 0.2 * jitter(r, k.salt));
    if (k.spike_us > 0 && jitter(r, k.salt + 3) > 0.98) us += k.spike_us;
    log.solve_ns.push_back(static_cast<int64_t>(us * 1e3));
    log.flags.push_back(runlog::kControllerTick);
  }
  return log;
}

// The NMPC blimp run that diverges at t = 3.2 s: NaN state and no compute afterwards.
inline runlog::RunLog diverged(double at_s) {
  runlog::RunLog log = blimp_circle(Tracking{0.3, 2, 0.02, 0, 45, 2000, 9}, 8);
  const size_t nx = log.state_names.size();
  for (size_t r = 0; r < log.rows(); ++r)
    if (log.t[r] >= at_s) {
      for (size_t i = 0; i < nx; ++i) log.x[r * nx + i] = kNaN;
      log.u[r * 4] = kNaN;
      log.solve_ns[r] = -1;
    }
  return log;
}

class SampleSuite {
 public:
  SampleSuite() {
    SuiteReport& s = report;
    s.title = "paper-blimp on paper-blimp-laptop";
    s.notes = {"nrtrack 0.9.0 (Release, native)", "2 cores, Linux", "seed 1", "synthetic runs for the report tests"};

    ReportTable t1;
    t1.caption = "Table I \u2014 combined RMSE (x, y, z, \u03c8) [m]";
    t1.columns = {"trajectory", "NR", "NMPC", "FBL"};
    t1.cells = {{"Circle A (circle_horz)", "0.0412", "0.0387", "0.0913"},
                {"Helix (helix)", "0.0655", "n/a (diverged)", "0.1204"},
                {"Lemniscate (fig8_horz)", "0.0501", "0.0566", "0.0840"}};
    t1.best = {{false, false, true, false}, {false, true, false, false}, {false, true, false, false}};
    t1.footnotes = {"Bold: the lowest RMSE per trajectory.", "NMPC on the helix diverged at t = 3.2 s."};
    ReportTable t2;
    t2.caption = "Table III \u2014 compute per step (median / p99) [ms]";
    t2.columns = {"controller", "median", "p99", "max", "ratio to NR"};
    t2.cells = {{"NR", "0.038", "0.052", "0.091", "1"}, {"NMPC", "0.236", "3.6", "7.9", "6.2"},
                {"FBL", "0.0008", "0.0011", "0.004", "0.021"}};
    t2.best = {{false, false, false, false, false}, {false, false, false, false, false},
               {false, true, true, true, false}};
    s.tables = {t1, t2};

    ReportBars rmse;
    rmse.title = "combined RMSE";
    rmse.unit = "m";
    rmse.groups = {"Circle A (circle_horz)", "Helix (helix)", "Lemniscate (fig8_horz)"};
    rmse.controllers = {"nr", "nmpc", "fbl"};
    rmse.values = {{0.0412, 0.0387, 0.0913}, {0.0655, kNaN, 0.1204}, {0.0501, 0.0566, 0.0840}};
    ReportBars compute;
    compute.title = "compute per step (median)";
    compute.unit = "ms";
    compute.log_scale = true;
    compute.groups = rmse.groups;
    compute.controllers = rmse.controllers;
    compute.values = {{0.038, 0.236, 0.0008}, {0.041, kNaN, 0.0009}, {0.039, 0.251, 0.0008}};
    s.bars = {rmse, compute};

    const auto& nr = logs.emplace_back(blimp_circle(Tracking{0.35, 3, 0.015, 0.0, 38, 0, 1}));
    const auto& nmpc = logs.emplace_back(blimp_circle(Tracking{0.35, 2, 0.01, 0.006, 43, 2500, 2}));
    const auto& fbl = logs.emplace_back(blimp_circle(Tracking{0.35, 5, 0.04, 0.02, 0.8, 0, 3}));
    const auto& nr_flight = logs.emplace_back(blimp_circle(Tracking{0.4, 4, 0.05, 0.03, 840, 4000, 4}, 40, 0.05, true));
    ReportSection circle;
    circle.title = "Circle A (circle_horz), 1x";
    circle.series = {{"nr", "NR (sim)", &nr, false, 0.05, ""},
                     {"nmpc", "NMPC (sim)", &nmpc, false, 0.05, ""},
                     {"fbl", "FBL (sim)", &fbl, false, 0.05, ""},
                     {"nr", "NR (flight)", &nr_flight, true, 0.05, "official_NR_CH.log, the paper's flight"}};
    s.sections.push_back(circle);

    const auto& qnr = logs.emplace_back(quad_helix(Tracking{0.4, 2, 0.03, 0.0, 0.64, 0, 5}));
    const auto& qmpc = logs.emplace_back(quad_helix(Tracking{0.4, 1.5, 0.02, 0.01, 236, 3400, 6}));
    const auto& qflight = logs.emplace_back(quad_helix(Tracking{0.5, 3, 0.08, 0.04, 520, 0, 7}, 0.8, true, 1234.5));
    ReportSection helix;
    helix.title = "Helix (helix), quadrotor";
    ReportSeries flight{"nr", "NR (flight)", &qflight, true, 0.01, "nr_comp_0_quad_CH.log"};
    flight.reference_lead_s = 0.8;
    helix.series = {{"nr", "NR (sim)", &qnr, false, 0.01, ""}, {"nmpc", "NMPC (sim)", &qmpc, false, 0.01, ""}, flight};
    s.sections.push_back(helix);

    const auto& div = logs.emplace_back(diverged(3.2));
    const auto& empty = logs.emplace_back([] {
      runlog::RunLog l = blimp_circle(Tracking{}, 0);
      l.t.clear(); l.x.clear(); l.u.clear(); l.ref.clear(); l.solve_ns.clear(); l.flags.clear();
      return l;
    }());
    const auto& other = logs.emplace_back(blimp_circle(Tracking{0.2, 2, 0.03, 0.01, 120, 0, 12}, 8));
    ReportSection broken;
    broken.title = "Broken runs <script>alert('t')</script> & \"quotes\"";
    broken.series = {{"nmpc", "NMPC (sim)", &div, false, 0.05, "diverged at t = 3.2 s"},
                     {"fbl", "FBL (sim)", &empty, false, 0.05, "no rows logged"},
                     {"nr", "NR (sim)", nullptr, false, 0.05, "did not start: </li><script>x()</script>"},
                     {"my_ctrl</svg><img src=x onerror=alert(1)>", "custom <b>ctrl</b>", &other, false, 0, ""}};
    s.sections.push_back(broken);
  }
  SampleSuite(const SampleSuite&) = delete;
  SampleSuite& operator=(const SampleSuite&) = delete;

  std::deque<runlog::RunLog> logs;  // the series point into it
  SuiteReport report;
};

}  // namespace nrtrack::plot::testing
