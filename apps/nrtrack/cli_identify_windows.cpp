// SPDX-License-Identifier: BSD-3-Clause
// cli_identify_windows.cpp — output-error windows: a flight's rows in the model's units, and the
// squared output error of each window simulated from a logged state with the logged commands,
// its free initial states (the lagged velocities) fitted by Gauss-Newton on the exact forward
// sensitivities of the one integrator (sdk/integrator.hpp) through the vehicle's jvp.
#include "identify.hpp"

#include <nrtrack/run/option_numbers.hpp>
#include <nrtrack/run/parallel_runs.hpp>

#include <nrtrack/flightlog/readers.hpp>
#include <nrtrack/metrics/metrics.hpp>
#include <nrtrack/sdk/input_lag.hpp>
#include <nrtrack/sdk/integrator.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace nrtrack::cli::identify {

namespace {

constexpr double kMaxStep = 0.025;    // s: RK4 sub-step; a multiple of it is a whole-sub-step delay
// Simulations per window: the free states enter almost linearly, so one Gauss-Newton step from
// the logged values, a second simulation there, and the second step taken in closed form (the
// projection below) converge; one simulation alone leaves the yaw damping 4x off on the blimp.
constexpr int kGaussNewtonSteps = 2;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Solves the n x n system M a = b in place (partial pivoting; M is small and symmetric positive
// semi-definite). A pivot below `tiny` leaves its unknown at 0 (a direction the data does not see).
void solve_small(std::vector<double>& M, std::vector<double>& b, size_t n) {
  const double tiny = 1e-14;
  for (size_t c = 0; c < n; ++c) {
    size_t p = c;
    for (size_t r = c + 1; r < n; ++r)
      if (std::fabs(M[r * n + c]) > std::fabs(M[p * n + c])) p = r;
    if (p != c) {
      for (size_t k = 0; k < n; ++k) std::swap(M[c * n + k], M[p * n + k]);
      std::swap(b[c], b[p]);
    }
    if (!(std::fabs(M[c * n + c]) > tiny)) continue;
    for (size_t r = c + 1; r < n; ++r) {
      const double f = M[r * n + c] / M[c * n + c];
      if (f == 0) continue;
      for (size_t k = c; k < n; ++k) M[r * n + k] -= f * M[c * n + k];
      b[r] -= f * b[c];
    }
  }
  for (size_t c = n; c-- > 0;) {
    if (!(std::fabs(M[c * n + c]) > tiny)) {
      b[c] = 0;
      continue;
    }
    double s = b[c];
    for (size_t k = c + 1; k < n; ++k) s -= M[c * n + k] * b[k];
    b[c] = s / M[c * n + c];
  }
}

// One simulated window: residuals (simulated minus logged, per measured row and scored output,
// row-major) and their sensitivities to the free states and the force (columns).
struct Simulation {
  bool ok = false;
  std::vector<double> r;       // m
  std::vector<double> S;       // m * (p + q), row-major
  std::vector<int> slot;       // m: which scored output
};

class WindowSimulator {
 public:
  // The integrated block: the vehicle's state, then its actuators' lag states when it has a lag
  // (sdk/input_lag.hpp), as the simulated plant integrates them; tangent columns after it.
  WindowSimulator(const plugins::Vehicle& v, const Scoring& s)
      : v_(v), s_(s), nx_(static_cast<size_t>(v.nx())), nu_(static_cast<size_t>(v.nu())),
        p_(s.free_states.size()), q_(s.solve_force ? 3 : 0), cols_(p_ + q_), lag_(sdk::ActuatorLag::of(v)),
        nz_(nx_ + static_cast<size_t>(lag_.states())), rk4_(static_cast<int>(nz_), static_cast<int>(cols_)),
        z_(nz_ * (1 + cols_)), u_(nu_), dx_(nx_ * cols_), du_(nu_ * cols_, 0.0), xdot_(nx_),
        dxdot_(nx_ * cols_), base_(nx_), unit_(nx_) {}

  // Simulates from row `b` to `end` with the free states at `x0_free`.
  void run(const Flight& f, size_t b, size_t end, const Conditions& c, const double* x0_free, Simulation& out) {
    out.ok = false;
    out.r.clear();
    out.S.clear();
    out.slot.clear();
    std::fill(z_.begin(), z_.end(), 0.0);
    for (size_t i = 0; i < nx_; ++i) z_[i] = f.x[b * nx_ + i];
    for (size_t j = 0; j < p_; ++j) {
      z_[static_cast<size_t>(s_.free_states[j])] = x0_free[j];
      z_[(1 + j) * nz_ + static_cast<size_t>(s_.free_states[j])] = 1.0;
    }
    const bool forced = q_ > 0 || c.force_n[0] != 0 || c.force_n[1] != 0 || c.force_n[2] != 0;
    const bool lags = lag_.lags();
    auto deriv = [&](int, const double* z, double* k) {
      const double* felt = lags ? z + nx_ : u_.data();  // what the vehicle feels: the lagged command
      for (size_t j = 0; j < cols_; ++j) {
        std::copy_n(z + (1 + j) * nz_, nx_, dx_.begin() + static_cast<long>(j * nx_));
        if (lags) std::copy_n(z + (1 + j) * nz_ + nx_, nu_, du_.begin() + static_cast<long>(j * nu_));
      }
      if (forced) v_.f_ext(z, felt, c.force_n.data(), base_.data());
      v_.jvp(z, felt, static_cast<int>(cols_), dx_.data(), du_.data(), xdot_.data(), dxdot_.data());
      std::copy(forced ? base_.begin() : xdot_.begin(), forced ? base_.end() : xdot_.end(), k);
      for (size_t j = 0; j < cols_; ++j)
        std::copy_n(dxdot_.begin() + static_cast<long>(j * nx_), nx_, k + (1 + j) * nz_);
      for (size_t j = 0; j < q_; ++j) {  // d/dF_j of f_ext: the unit force's effect (f_ext is linear in F)
        double e[3] = {c.force_n[0], c.force_n[1], c.force_n[2]};
        e[j] += 1.0;
        v_.f_ext(z, felt, e, unit_.data());
        for (size_t i = 0; i < nx_; ++i) k[(1 + p_ + j) * nz_ + i] += unit_[i] - base_[i];
      }
      if (lags) {
        lag_.derivative(u_.data(), z + nx_, k + nx_);
        for (size_t j = 0; j < cols_; ++j) lag_.tangent(z + (1 + j) * nz_ + nx_, k + (1 + j) * nz_ + nx_);
      }
    };
    size_t input_row = 0;
    bool settled = false;  // the actuators start at rest at the window's first command
    for (size_t k = b; k < end; ++k) {
      const double dt = f.t[k + 1] - f.t[k];
      if (dt > 0) {
        const int n = static_cast<int>(std::ceil(dt / std::min(kMaxStep, lag_.shortest()) - 1e-9));
        const double h = dt / n;
        for (int s = 0; s < n; ++s) {
          // The command the vehicle felt in this sub-step: the one logged at t - delay (held).
          const double tau = f.t[k] + (s + 0.5) * h - c.delay_s;
          while (input_row + 1 < f.t.size() && f.t[input_row + 1] <= tau) ++input_row;
          if (!set_input(f, input_row, c)) return;
          if (lags) {
            if (!settled) std::copy(u_.begin(), u_.end(), z_.begin() + static_cast<long>(nx_));
            lag_.pass_through(u_.data(), z_.data() + nx_);
          }
          settled = true;
          rk4_.step<sdk::Integrator::kRk4>(h, z_.data(), deriv);
        }
        for (size_t i = 0; i < nx_; ++i)
          if (!std::isfinite(z_[i])) return;
      }
      if (!f.measured[k + 1]) continue;
      for (size_t o = 0; o < s_.outputs.size(); ++o) {
        const int out_index = s_.outputs[o];
        const size_t idx = static_cast<size_t>(v_.output_state(out_index));
        double e = z_[idx] - f.x[(k + 1) * nx_ + idx];
        if (v_.output_is_angle(out_index)) e = metrics::wrap_angle(e);
        out.r.push_back(e);
        out.slot.push_back(static_cast<int>(o));
        for (size_t j = 0; j < cols_; ++j) out.S.push_back(z_[(1 + j) * nz_ + idx]);
      }
    }
    out.ok = !out.r.empty();
  }

 private:
  bool set_input(const Flight& f, size_t row, const Conditions& c) {
    for (size_t i = 0; i < nu_; ++i) {
      // A row without a finite command keeps the previous one (what the vehicle kept doing).
      if (const double v = f.u[row * nu_ + i]; std::isfinite(v)) u_[i] = v;
      else if (row == 0) return false;
      if (!c.input_bias.empty()) u_[i] += c.input_bias[i];
    }
    return true;
  }

  const plugins::Vehicle& v_;
  const Scoring& s_;
  size_t nx_, nu_, p_, q_, cols_;
  sdk::ActuatorLag lag_;
  size_t nz_;
  sdk::ExplicitIntegrator<> rk4_;
  std::vector<double> z_, u_, dx_, du_, xdot_, dxdot_, base_, unit_;
};

// A window after its free states are fitted: the residual and force sensitivity with the free
// directions projected out (what no initial velocity can explain).
struct WindowResult {
  bool ok = false;
  std::vector<double> r, SF;  // m, m * q
  std::vector<int> slot;
};

// Projects out the first p columns of S (m x cols) from r and from the remaining columns.
void project(const Simulation& sim, size_t p, size_t cols, WindowResult& out) {
  const size_t m = sim.r.size(), q = cols - p;
  std::vector<double> M(p * p, 0.0), b(p, 0.0);
  out.r = sim.r;
  out.SF.assign(m * q, 0.0);
  for (size_t i = 0; i < m; ++i)
    for (size_t j = 0; j < q; ++j) out.SF[i * q + j] = sim.S[i * cols + p + j];
  if (p == 0) return;
  for (size_t i = 0; i < m; ++i)
    for (size_t a = 0; a < p; ++a)
      for (size_t c = 0; c < p; ++c) M[a * p + c] += sim.S[i * cols + a] * sim.S[i * cols + c];
  // Columns to project: r, then each force column.
  for (size_t col = 0; col <= q; ++col) {
    std::vector<double> Mc = M;
    for (size_t a = 0; a < p; ++a) {
      b[a] = 0;
      for (size_t i = 0; i < m; ++i) b[a] += sim.S[i * cols + a] * (col == 0 ? sim.r[i] : out.SF[i * q + col - 1]);
    }
    solve_small(Mc, b, p);
    for (size_t i = 0; i < m; ++i) {
      double fit = 0;
      for (size_t a = 0; a < p; ++a) fit += sim.S[i * cols + a] * b[a];
      (col == 0 ? out.r[i] : out.SF[i * q + col - 1]) -= fit;
    }
  }
}

// The last row of the window that starts at row b.
size_t window_end(const Flight& f, size_t b) {
  size_t e = b;
  while (e + 1 < f.t.size() && f.t[e + 1] <= f.t[b] + f.window_s) ++e;
  return e;
}

// Simulates the window [b, end] with its free states fitted (Gauss-Newton steps from the logged
// values, 0 where the log lacks them); `s` holds the last simulation. Returns the free states,
// empty when the window could not be simulated.
std::vector<double> fit_free_states(const plugins::Vehicle& vehicle, const Flight& f, size_t b, size_t end,
                                    const Conditions& c, const Scoring& scoring, Simulation& s) {
  const size_t p = scoring.free_states.size(), cols = p + (scoring.solve_force ? 3 : 0);
  const size_t nx = static_cast<size_t>(vehicle.nx());
  WindowSimulator sim(vehicle, scoring);
  std::vector<double> free(p);
  for (size_t j = 0; j < p; ++j) {
    const double v = f.x[b * nx + static_cast<size_t>(scoring.free_states[j])];
    free[j] = std::isfinite(v) ? v : 0.0;
  }
  for (int step = 0; step < kGaussNewtonSteps; ++step) {
    sim.run(f, b, end, c, free.data(), s);
    if (!s.ok) return {};
    if (step + 1 == kGaussNewtonSteps) break;
    // The Gauss-Newton step on the free states alone (a force is solved per flight).
    std::vector<double> M(p * p, 0.0), g(p, 0.0);
    for (size_t r = 0; r < s.r.size(); ++r)
      for (size_t a = 0; a < p; ++a) {
        g[a] -= s.S[r * cols + a] * s.r[r];
        for (size_t k = 0; k < p; ++k) M[a * p + k] += s.S[r * cols + a] * s.S[r * cols + k];
      }
    solve_small(M, g, p);
    for (size_t a = 0; a < p; ++a) free[a] += g[a];
  }
  return free;
}

}  // namespace

Flight prepare_flight(const std::string& path, const plugins::Vehicle& vehicle, const WindowPlan& plan) {
  return prepare_flight(flightlog::read_flight_log(path), vehicle, plan);
}

Flight prepare_flight(const flightlog::FlightLog& log, const plugins::Vehicle& vehicle, const WindowPlan& plan) {
  const std::string& path = log.path;
  if (!log.vehicle.empty() && log.vehicle != vehicle.name())
    throw Failure(path + ": a " + log.vehicle + " flight cannot be fitted with vehicle '" + vehicle.name() + "'");
  const replay::ModelIo io = replay::model_io(log, vehicle, "");
  if (!io.inputs_usable) throw Failure(path + ": cannot fit vehicle '" + vehicle.name() + "' to this log: " + io.why_not);
  const runlog::RunLog& run = log.log;
  const size_t rows = run.rows(), nx = static_cast<size_t>(vehicle.nx()), nu = static_cast<size_t>(vehicle.nu());
  // The log's column of each model state: the outputs by their order (x, y, z, yaw), the rest by
  // name; -1 where the log does not hold it (the quadrotor logs' velocities and attitude), which
  // the windows then start free.
  std::vector<int> column(nx, -1);
  for (size_t o = 0; o < run.output_state.size() && static_cast<int>(o) < vehicle.ny(); ++o)
    column[static_cast<size_t>(vehicle.output_state(static_cast<int>(o)))] = run.output_state[o];
  for (size_t i = 0; i < nx; ++i)
    for (size_t c = 0; c < run.state_names.size() && column[i] < 0; ++c)
      if (run.state_names[c] == vehicle.info().state_names[i]) column[i] = static_cast<int>(c);
  const size_t log_nx = static_cast<size_t>(run.nx());
  Flight f;
  f.path = path;
  f.label = std::filesystem::path(path).stem().string();
  f.controller = log.controller;
  f.window_s = plan.length_s;
  f.t = run.t;
  f.x.assign(rows * nx, kNaN);
  f.u.assign(rows * nu, kNaN);
  f.measured.assign(rows, 0);
  f.column = column;
  std::vector<double> lo(nu), hi(nu);
  vehicle.input_limits(lo.data(), hi.data());
  for (size_t r = 0; r < rows; ++r) {
    bool state_ok = true;
    for (size_t i = 0; i < nx; ++i) {
      if (column[i] < 0) continue;
      f.x[r * nx + i] = run.x[r * log_nx + static_cast<size_t>(column[i])];
      state_ok = state_ok && std::isfinite(f.x[r * nx + i]);
    }
    if (io.input(log, r, &f.u[r * nu])) {
      for (size_t i = 0; i < nu; ++i) f.u[r * nu + i] = std::clamp(f.u[r * nu + i], lo[i], hi[i]);
    } else {
      std::fill_n(&f.u[r * nu], nu, kNaN);
    }
    const bool held = replay::held_sample(run, r);
    f.held_rows += held ? 1 : 0;
    f.measured[r] = state_ok && !held && (r == 0 || run.t[r] > run.t[r - 1]);
  }
  std::vector<double> dts;
  for (size_t r = 1; r < rows; ++r)
    if (run.t[r] > run.t[r - 1]) dts.push_back(run.t[r] - run.t[r - 1]);
  if (dts.empty()) throw Failure(path + ": fewer than two rows with increasing time: nothing to fit", kBadInput);
  std::nth_element(dts.begin(), dts.begin() + static_cast<long>(dts.size() / 2), dts.end());
  f.period_s = dts[dts.size() / 2];
  double next = -std::numeric_limits<double>::infinity();
  for (size_t r = 0; r < rows; ++r) {
    if (!f.measured[r] || run.t[r] < next || run.t[r] + plan.length_s > run.t.back()) continue;
    if (!std::isfinite(f.u[r * nu])) continue;
    f.windows.push_back(r);
    next = run.t[r] + plan.every_s;
  }
  if (f.windows.empty())
    throw Failure(path + ": no window of " + exact_number(plan.length_s) + " s starts on a measured row "
                  "(the flight is shorter, or its states are not finite)", kBadInput);
  return f;
}

WindowScore score_windows(const plugins::Vehicle& vehicle, const std::vector<const Flight*>& flights,
                          const std::vector<Conditions>& conditions, const Scoring& scoring, int jobs) {
  const size_t p = scoring.free_states.size(), q = scoring.solve_force ? 3 : 0, cols = p + q;
  struct Task {
    size_t flight, begin, end;
  };
  std::vector<Task> tasks;
  for (size_t fi = 0; fi < flights.size(); ++fi) {
    const Flight& f = *flights[fi];
    for (size_t b : f.windows) tasks.push_back({fi, b, window_end(f, b)});
  }
  std::vector<WindowResult> results(tasks.size());
  run_parallel(tasks.size(), jobs, [&](size_t i) {
    const Task& task = tasks[i];
    Simulation s;
    if (fit_free_states(vehicle, *flights[task.flight], task.begin, task.end, conditions[task.flight], scoring, s)
            .empty())
      return;
    WindowResult& out = results[i];
    project(s, p, cols, out);
    out.slot = s.slot;
    out.ok = true;
  });

  WindowScore score;
  score.forces.assign(flights.size(), {0, 0, 0});
  score.output_sum_squares.assign(flights.size(), std::vector<double>(scoring.outputs.size(), 0.0));
  score.flight_samples.assign(flights.size(), 0);
  // Each flight's force: least squares over its windows' projected residuals.
  std::vector<std::array<double, 3>> delta(flights.size(), {0, 0, 0});
  if (q > 0) {
    for (size_t fi = 0; fi < flights.size(); ++fi) {
      std::vector<double> M(9, 0.0), b(3, 0.0);
      for (size_t i = 0; i < tasks.size(); ++i) {
        if (tasks[i].flight != fi || !results[i].ok) continue;
        const WindowResult& w = results[i];
        for (size_t r = 0; r < w.r.size(); ++r)
          for (size_t a = 0; a < 3; ++a) {
            b[a] -= w.SF[r * 3 + a] * w.r[r];
            for (size_t c = 0; c < 3; ++c) M[a * 3 + c] += w.SF[r * 3 + a] * w.SF[r * 3 + c];
          }
      }
      solve_small(M, b, 3);
      for (size_t a = 0; a < 3; ++a) delta[fi][a] = b[a];
    }
  }
  for (size_t i = 0; i < tasks.size(); ++i) {
    const WindowResult& w = results[i];
    if (!w.ok) continue;
    const size_t fi = tasks[i].flight;
    for (size_t r = 0; r < w.r.size(); ++r) {
      double e = w.r[r];
      for (size_t a = 0; a < q; ++a) e += w.SF[r * q + a] * delta[fi][a];
      score.sum_squares += e * e;
      score.output_sum_squares[fi][static_cast<size_t>(w.slot[r])] += e * e;
    }
    score.samples += w.r.size();
    score.flight_samples[fi] += w.r.size() / std::max<size_t>(1, scoring.outputs.size());
  }
  for (size_t fi = 0; fi < flights.size(); ++fi)
    for (size_t a = 0; a < 3; ++a) score.forces[fi][a] = conditions[fi].force_n[a] + delta[fi][a];
  return score;
}

std::vector<double> fitted_state(const plugins::Vehicle& vehicle, const Flight& flight, size_t begin,
                                 const Conditions& conditions, const Scoring& scoring) {
  Simulation s;
  const std::vector<double> free =
      fit_free_states(vehicle, flight, begin, window_end(flight, begin), conditions, scoring, s);
  if (free.empty() && !scoring.free_states.empty()) return {};
  const size_t nx = static_cast<size_t>(vehicle.nx());
  std::vector<double> x(flight.x.begin() + static_cast<long>(begin * nx),
                        flight.x.begin() + static_cast<long>((begin + 1) * nx));
  for (size_t j = 0; j < free.size(); ++j) x[static_cast<size_t>(scoring.free_states[j])] = free[j];
  return x;
}

}  // namespace nrtrack::cli::identify
