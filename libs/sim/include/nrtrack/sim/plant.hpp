// SPDX-License-Identifier: BSD-3-Clause
// nrtrack/sim/plant.hpp — the simulated vehicle: its state integrated by RK4 at the plant step,
// the input acting on it (saturated at the actuator limits, through the actuators' lag where the
// vehicle states one) and the disturbances on it. The closed loop (simulator.hpp) and
// `nrtrack plant --dds` (the same plant as a vehicle on DDS) both fly it.
#pragma once

#include <nrtrack/plugin_loader/instances.hpp>
#include <nrtrack/runlog/run_log.hpp>
#include <nrtrack/error.hpp>
#include <nrtrack/sdk/input_lag.hpp>
#include <nrtrack/sdk/integrator.hpp>
#include <nrtrack/sim/simulator.hpp>
#include <nrtrack/trajectory/trajectory.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace nrtrack::sim {

// Commands waiting to take effect (latency + transport delay), oldest first.
class CommandQueue {
 public:
  CommandQueue(int nu, size_t capacity) : nu_(nu), t_(capacity), u_(capacity * nu) {}
  void push(double t_apply, const double* u) {
    if (size_ == t_.size()) pop();  // cannot happen with the sized capacity; keep newest
    const size_t slot = (head_ + size_) % t_.size();
    t_[slot] = t_apply;
    for (int i = 0; i < nu_; ++i) u_[slot * nu_ + i] = u[i];
    ++size_;
  }
  // Moves every command due by time t into `applied`.
  void release(double t, double* applied) {
    while (size_ && t_[head_] <= t + 1e-12) {
      for (int i = 0; i < nu_; ++i) applied[i] = u_[head_ * nu_ + i];
      pop();
    }
  }

 private:
  void pop() {
    head_ = (head_ + 1) % t_.size();
    --size_;
  }
  int nu_;
  std::vector<double> t_, u_;
  size_t head_ = 0, size_ = 0;
};

// Measurement noise, constant wind and Ornstein-Uhlenbeck gusts. One seeded generator, drawn in
// a fixed order (the noise at every tick, the gusts after every plant step), so a seed fixes the
// whole run.
class Disturbances {
 public:
  Disturbances(const plugins::Vehicle& plant, const Options& o)
      : o_(o),
        rng_(o.seed),
        acts_(o.gust_std_n > 0 || o.wind_force_n[0] != 0 || o.wind_force_n[1] != 0 ||
              o.wind_force_n[2] != 0),
        gust_decay_(std::exp(-o.plant_step_s / o.gust_tau_s)),
        gust_kick_(o.gust_std_n * std::sqrt(1.0 - gust_decay_ * gust_decay_)) {
    if (acts_ && !plant.has_f_ext())
      throw std::runtime_error("vehicle '" + plant.name() + "' does not support wind forces");
  }
  // y = x + noise.
  void measure(const std::vector<double>& x, std::vector<double>& y) {
    for (size_t i = 0; i < x.size(); ++i)
      y[i] = x[i] + (o_.noise_std.empty() ? 0.0 : o_.noise_std[i] * normal_(rng_));
  }
  bool force_acts() const { return acts_; }
  // The world-frame force on the vehicle now (N).
  void force(double* fw) const {
    for (int i = 0; i < 3; ++i) fw[i] = o_.wind_force_n[i] + gust_[i];
  }
  // The gusts one plant step later.
  void advance() {
    if (o_.gust_std_n > 0)
      for (auto& g : gust_) g = gust_decay_ * g + gust_kick_ * normal_(rng_);
  }

 private:
  const Options& o_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  bool acts_;
  double gust_decay_, gust_kick_;
  std::array<double, 3> gust_{};
};

// The plant between two ticks: its state, the command acting on it (saturated at the actuator
// limits), RK4 at the plant step with commands taking effect at sub-step boundaries. A vehicle
// with an actuator lag (sdk/input_lag.hpp) feels the command through it: the filter's states ride
// after the vehicle's in the integrated block, stepped by the same RK4 at the same step.
class Plant {
 public:
  Plant(const plugins::Vehicle& v, const Options& o, const trajectory::Trajectory& reference,
        Disturbances& disturbances)
      : v_(v), o_(o), dist_(disturbances), x(v.nx()), u(v.nu()), lo(v.nu()), hi(v.nu()),
        lag_(sdk::ActuatorLag::of(v)), z_(static_cast<size_t>(v.nx() + lag_.states())),
        rk4_(static_cast<int>(z_.size())) {
    // RK4 steps much longer than a lag are unstable (h > 2.78 tau): the lag must outlast the step.
    if (lag_.shortest() < o.plant_step_s)
      throw Error("vehicle '" + v.name() + "': input_lag " + std::to_string(lag_.shortest()) +
                      " s is shorter than the plant step (" + std::to_string(o.plant_step_s) +
                      " s); give a shorter --plant-step or a longer lag",
                  ErrorKind::kBadInput, "input_lag");
    // At rest on the reference's first point unless given.
    double r0[trajectory::kOutputs];
    reference.sample(0.0, r0, nullptr, nullptr);
    v.equilibrium(r0, x.data(), u.data());
    if (!o.x0.empty()) x = o.x0;
    if (!o.u0.empty()) u = o.u0;
    v.input_limits(lo.data(), hi.data());
    saturate();
    settle_actuators();
  }
  // The actuators at rest at the command now (a start, a reset of the state).
  void settle_actuators() {
    if (lag_.lags()) std::copy(u.begin(), u.end(), z_.begin() + static_cast<long>(x.size()));
  }
  // What the vehicle feels now: the command through the actuators' lag (the command itself
  // without one).
  const double* actuated() const { return lag_.lags() ? z_.data() + x.size() : u.data(); }
  // From t to t_next.
  void advance(double t, double t_next, CommandQueue& queue) {
    const size_t nx = x.size();
    auto deriv = [&](int, const double* zv, double* out) {
      const double* felt = lag_.lags() ? zv + nx : u.data();
      if (dist_.force_acts()) {
        double fw[3];
        dist_.force(fw);
        v_.f_ext(zv, felt, fw, out);
      } else {
        v_.f(zv, felt, out);
      }
      if (lag_.lags()) lag_.derivative(u.data(), zv + nx, out + nx);
    };
    std::copy(x.begin(), x.end(), z_.begin());
    for (double ts = t; ts < t_next - 1e-12;) {
      queue.release(ts, u.data());
      saturate();
      if (lag_.lags()) lag_.pass_through(u.data(), z_.data() + nx);
      const double h = std::min(o_.plant_step_s, t_next - ts);
      rk4_.step<sdk::Integrator::kRk4>(h, z_.data(), deriv);
      ts += h;
      dist_.advance();
    }
    std::copy(z_.begin(), z_.begin() + static_cast<long>(nx), x.begin());
  }

 private:
  void saturate() {
    for (size_t i = 0; i < u.size(); ++i) u[i] = std::clamp(u[i], lo[i], hi[i]);
  }
  const plugins::Vehicle& v_;
  const Options& o_;
  Disturbances& dist_;

 public:
  std::vector<double> x, u;  // the true state; the command acting now (saturated)
  std::vector<double> lo, hi;  // the actuators' limits

 private:
  sdk::ActuatorLag lag_;
  std::vector<double> z_;  // the integrated block: x, then the actuators' states when they lag
  sdk::ExplicitIntegrator<> rk4_;  // workspace, sized once
};

// "px=0.1 py=2 ...": every state by name, for messages.
std::string state_text(const plugins::Vehicle& v, const std::vector<double>& x);
// "diverged at t = ... (state = value beyond its limit): <every state>", or "" when none did.
std::string divergence(const plugins::Vehicle& plant, const std::vector<double>& x, double t);

// Appends one log row: t, the state, the input, the reference r (trajectory::kOutputs values), the
// compute time (-1: none) and flags, kSaturated added when an input is at its logged limit.
void log_row(runlog::RunLog& log, double t, const std::vector<double>& x, const std::vector<double>& u,
             const double* r, int64_t solve_ns, uint32_t flags);

}  // namespace nrtrack::sim
