// SPDX-License-Identifier: BSD-3-Clause
// cli_replay_counterfactual.cpp — what another controller would have commanded.
//
// The controller sees each logged state and the logged reference, in order, and its commands
// are recorded next to the logged ones; they are never applied (no closed loop), so the flight
// stays the logged one. Its internal state (NR's integrated input, NMPC's warm start) carries
// from row to row as it would on board, unless --reset-each-row restarts it at every row from
// the logged previous input.
#include "replay.hpp"

#include <nrtrack/runlog/atomic_file.hpp>
#include <nrtrack/runlog/number_text.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace nrtrack::cli::replay {

namespace {

// The logged reference as a function of time: points (t_r + lead, ref_r), linear between them,
// the slope as rdot (rddot 0), held at the ends. The loggers record samples, not the function.
class LoggedReference {
 public:
  explicit LoggedReference(const flightlog::FlightLog& log) {
    const runlog::RunLog& run = log.log;
    for (size_t r = 0; r < run.rows(); ++r) {
      const double* ref = &run.ref[r * NRTRACK_NY];
      if (!std::isfinite(ref[0]) || !std::isfinite(ref[1]) || !std::isfinite(ref[2]) || !std::isfinite(ref[3]))
        continue;
      const double t = run.t[r] + log.reference_lead_s;
      if (!t_.empty() && !(t > t_.back())) continue;  // keep time strictly increasing
      t_.push_back(t);
      r_.insert(r_.end(), ref, ref + NRTRACK_NY);
    }
  }
  bool empty() const { return t_.empty(); }

  int sample(double t, double* r, double* rdot, double* rddot) const {
    if (t_.empty()) return 1;
    const size_t n = t_.size();
    size_t i = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
    if (i == 0 || i >= n) {
      const size_t k = i == 0 ? 0 : n - 1;
      for (int a = 0; a < NRTRACK_NY; ++a) {
        r[a] = r_[k * NRTRACK_NY + static_cast<size_t>(a)];
        if (rdot) rdot[a] = 0;
        if (rddot) rddot[a] = 0;
      }
      return 0;
    }
    const size_t k = i - 1;
    const double dt = t_[i] - t_[k], f = (t - t_[k]) / dt;
    for (int a = 0; a < NRTRACK_NY; ++a) {
      const double r0 = r_[k * NRTRACK_NY + static_cast<size_t>(a)];
      const double r1 = r_[i * NRTRACK_NY + static_cast<size_t>(a)];
      r[a] = r0 + f * (r1 - r0);
      if (rdot) rdot[a] = (r1 - r0) / dt;
      if (rddot) rddot[a] = 0;
    }
    return 0;
  }

  static int sample_thunk(void* ctx, double t, double* r, double* rdot, double* rddot) {
    return static_cast<const LoggedReference*>(ctx)->sample(t, r, rdot, rddot);
  }

 private:
  std::vector<double> t_, r_;
};

}  // namespace

Counterfactual run_counterfactual(const flightlog::FlightLog& log, plugins::Controller& controller,
                                  const ModelIo& io, bool reset_each_row) {
  Counterfactual cf;
  cf.controller = controller.name();
  cf.period_s = controller.period();
  cf.reset_each_row = reset_each_row;
  const runlog::RunLog& run = log.log;
  const size_t rows = run.rows(), nx = run.state_names.size(), nu = run.input_names.size();
  const LoggedReference reference(log);
  if (reference.empty()) throw Failure(log.path + ": the log has no reference rows for the controller to track");
  nrtrack_reference ref{const_cast<LoggedReference*>(&reference), NRTRACK_NY,
                        &LoggedReference::sample_thunk};

  cf.commands.assign(rows * nu, std::numeric_limits<double>::quiet_NaN());
  cf.step_us.assign(rows, std::numeric_limits<double>::quiet_NaN());
  std::vector<double> x(nx), u(nu), u_prev(nu);
  bool started = false;
  for (size_t r = 0; r < rows; ++r) {
    if (!io.state(log, r, x.data())) continue;  // a row without a full state: no command
    const double t = run.t[r];
    if (!started || reset_each_row) {
      const size_t from = r > 0 ? r - 1 : r;
      if (!io.input(log, from, u_prev.data())) continue;
      try {
        controller.reset(t, x.data(), u_prev.data());
      } catch (const plugins::PluginError& e) {
        throw Failure("controller '" + cf.controller + "' could not start at row " + std::to_string(r + 1) +
                      " (t = " + std::to_string(t) + " s): " + e.what(), kRunFailed);
      }
      started = true;
    }
    std::string error;
    const auto begin = std::chrono::steady_clock::now();
    const bool ok = controller.step(t, x.data(), ref, u.data(), &error);
    const auto end = std::chrono::steady_clock::now();
    cf.step_us[r] = std::chrono::duration<double, std::micro>(end - begin).count();
    if (!ok) {
      if (cf.failures++ == 0) cf.first_failure = "row " + std::to_string(r + 1) + ": " + error;
      continue;
    }
    for (size_t i = 0; i < nu; ++i) cf.commands[r * nu + i] = io.input_in_log_units(i, u[i]);
  }
  std::vector<double> measured;
  for (double us : cf.step_us)
    if (std::isfinite(us)) measured.push_back(us);
  cf.compute = metrics::compute(std::move(measured), cf.period_s * 1e6);

  for (size_t i = 0; i < nu; ++i) {
    InputComparison c;
    c.name = run.input_names[i];
    double sl = 0, sc = 0, sd2 = 0;
    size_t n = 0;
    for (size_t r = 0; r < rows; ++r) {
      const double logged = run.u[r * nu + i], mine = cf.commands[r * nu + i];
      if (!std::isfinite(logged) || !std::isfinite(mine)) continue;
      sl += logged;
      sc += mine;
      sd2 += (mine - logged) * (mine - logged);
      c.max_abs_difference = std::max(c.max_abs_difference, std::fabs(mine - logged));
      ++n;
    }
    if (n) {
      c.logged_mean = sl / static_cast<double>(n);
      c.controller_mean = sc / static_cast<double>(n);
      c.rms_difference = std::sqrt(sd2 / static_cast<double>(n));
    }
    cf.inputs.push_back(c);
  }
  return cf;
}

void write_commands_csv(const flightlog::FlightLog& log, const Counterfactual& cf, const std::string& path) {
  const runlog::RunLog& run = log.log;
  const size_t nu = run.input_names.size();
  std::string out = "t";
  for (const auto& n : run.input_names) out += ",logged_" + n;
  for (const auto& n : run.input_names) out += "," + cf.controller + "_" + n;
  out += ",step_us\n";
  for (size_t r = 0; r < run.rows(); ++r) {
    runlog::append_number(out, run.t[r]);
    for (size_t i = 0; i < nu; ++i) {
      out += ',';
      runlog::append_number(out, run.u[r * nu + i]);
    }
    for (size_t i = 0; i < nu; ++i) {
      out += ',';
      runlog::append_number(out, cf.commands[r * nu + i]);
    }
    out += ',';
    runlog::append_number(out, cf.step_us[r]);
    out += '\n';
  }
  runlog::AtomicFile file(path, "commands CSV");
  file.write(out);
  file.commit();
}

}  // namespace nrtrack::cli::replay
