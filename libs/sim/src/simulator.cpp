// SPDX-License-Identifier: BSD-3-Clause
// simulator.cpp — the closed loop: controller ticks at its own period, the plant integrated by
// RK4 at a fine step in between, commands applied after compute latency and transport delay and
// saturated at the plant's actuator limits. simulate() reads as the loop; its parts are the
// disturbances and the plant (plant.cpp, shared with `plant --dds`), the computer the controller
// runs on, and the log (below).
#include <nrtrack/sim/simulator.hpp>

#include <nrtrack/sim/plant.hpp>

#include <nrtrack/sdk/integrator.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

namespace nrtrack::sim {

namespace {

// How long each step takes on the emulated computer (Latency::Mode), seeded apart from noise so
// adding a compute model does not change the noise a run sees.
class ComputeClock {
 public:
  ComputeClock(const Latency& l, uint64_t seed) : l_(l), rng_(seed ^ 0x9e3779b97f4a7c15ull) {
    if (l.mode == Latency::Mode::kLognormal) {
      // ln c ~ N(mu, s^2) has mean exp(mu + s^2/2) and variance (exp(s^2) - 1) mean^2.
      const double s2 = std::log1p((l.std_s * l.std_s) / (l.mean_s * l.mean_s));
      lognormal_ = std::lognormal_distribution<double>(std::log(l.mean_s) - 0.5 * s2, std::sqrt(s2));
    }
  }
  // The compute time of a step that measured `measured_s` of wall time here.
  double duration(double measured_s) {
    switch (l_.mode) {
      case Latency::Mode::kNone: return 0.0;
      case Latency::Mode::kFixed: return l_.fixed_s;
      case Latency::Mode::kMeasured: return measured_s * l_.cpu_scale;
      case Latency::Mode::kLognormal: return l_.std_s > 0 ? lognormal_(rng_) : l_.mean_s;
      case Latency::Mode::kReported: return l_.step_cost_s();
    }
    return 0.0;
  }
  // What a step is expected to take, for delay compensation (the last one when measured).
  double expected(double last_s) const {
    switch (l_.mode) {
      case Latency::Mode::kFixed: return l_.fixed_s;
      case Latency::Mode::kLognormal: return l_.mean_s;
      default: return last_s;
    }
  }
  bool emulated() const { return l_.mode != Latency::Mode::kNone; }

 private:
  const Latency& l_;
  std::mt19937_64 rng_;
  std::lognormal_distribution<double> lognormal_;
};

void validate(const plugins::Vehicle& plant, double period, const Options& o) {
  const int nx = plant.nx(), nu = plant.nu();
  if (!(period > 0) || !std::isfinite(period))
    throw Error("controller period must be positive");
  if (!(o.plant_step_s > 0) || o.plant_step_s > period)
    throw Error("plant step must be positive and no longer than the control period");
  if (!o.noise_std.empty() && static_cast<int>(o.noise_std.size()) != nx)
    throw Error("noise needs one standard deviation per state (" +
                std::to_string(nx) + ")");
  if (!o.x0.empty() && static_cast<int>(o.x0.size()) != nx)
    throw Error("initial state needs " + std::to_string(nx) + " values");
  if (!o.u0.empty() && static_cast<int>(o.u0.size()) != nu)
    throw Error("initial input needs " + std::to_string(nu) + " values");
  const auto& l = o.latency;
  if (o.input_delay_s < 0 || l.fixed_s < 0 || !(l.cpu_scale > 0))
    throw Error("delays must be non-negative and the CPU scale positive");
  if (l.mode == Latency::Mode::kLognormal && (!(l.mean_s > 0) || !(l.std_s >= 0)))
    throw Error("a compute-time distribution needs a positive mean and std >= 0");
  if (l.mode == Latency::Mode::kReported && !l.step_cost_s)
    throw Error("a reported compute time needs the controller's step cost");
  if (l.delay_compensation) {
    if (l.architecture != Latency::Architecture::kDecoupled)
      throw Error("delay compensation goes with the decoupled architecture");
    if (!l.prediction_model || l.prediction_model->nx() != nx || l.prediction_model->nu() != nu)
      throw Error("delay compensation needs the controller's model of the plant");
  }
}

// Limits shown in the log: the narrower of the controller's and the plant's, per input.
void log_limits(const plugins::Controller& controller, const std::vector<double>& plant_lo,
                const std::vector<double>& plant_hi, runlog::RunLog& log) {
  const size_t nu = plant_lo.size();
  log.input_lo.resize(nu);
  log.input_hi.resize(nu);
  controller.input_limits(log.input_lo.data(), log.input_hi.data());
  for (size_t i = 0; i < nu; ++i) {
    log.input_lo[i] = std::max(log.input_lo[i], plant_lo[i]);
    log.input_hi[i] = std::min(log.input_hi[i], plant_hi[i]);
  }
}


// The computer the controller runs on: whether a tick finds it free, how long a step takes
// there, when its command goes out (blocking or decoupled, with delay compensation) and when it
// acts (plus the transport delay).
class ControlComputer {
 public:
  ControlComputer(plugins::Controller& c, const nrtrack_reference& ref, double period,
                  int nx, int nu, const Options& o)
      : c_(c), ref_(ref), period_(period), o_(o), lat_(o.latency),
        decoupled_(lat_.architecture == Latency::Architecture::kDecoupled), clock_(lat_, o.seed),
        queue(nu, static_cast<size_t>(std::ceil(o.input_delay_s / period)) + 4),
        u_cmd(nu), x_pred_(nx), model_rk4_(nx) {}

  bool busy(double t) const { return t + 1e-12 < busy_until_; }

  // Starts a step at tick time t from the measurement y while the plant receives u_now; false
  // (and `error`) when it failed.
  bool step(double t, const std::vector<double>& y, const std::vector<double>& u_now,
            int64_t& solve_ns, std::string& error) {
    double t_step = t;
    const double* state = y.data();
    if (decoupled_ && lat_.delay_compensation) {
      // Predict the state at the publish tick with the controller's own model.
      const double publish_wait = std::max(1.0, std::ceil(clock_.expected(last_compute_s_) / period_ - 1e-9));
      const double horizon = publish_wait * period_;
      x_pred_ = y;
      const int n = std::max(1, static_cast<int>(std::ceil(horizon / o_.plant_step_s - 1e-9)));
      auto model = [&](int, const double* xv, double* out) {
        lat_.prediction_model->f(xv, u_now.data(), out);
      };
      for (int i = 0; i < n; ++i) model_rk4_.step<sdk::Integrator::kRk4>(horizon / n, x_pred_.data(), model);
      t_step = t + horizon;
      state = x_pred_.data();
    }
    const auto start = std::chrono::steady_clock::now();
    const bool ok = c_.step(t_step, state, ref_, u_cmd.data(), &error);
    const auto wall_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                             std::chrono::steady_clock::now() - start).count();
    if (!ok) return false;
    const double compute_s = clock_.duration(1e-9 * static_cast<double>(wall_ns));
    last_compute_s_ = compute_s;
    // Saturated, not wrapped: a time past int64's 292 years of ns stays the longest there is.
    constexpr double kMaxNs = 9.2e18;
    solve_ns = clock_.emulated() ? static_cast<int64_t>(std::llround(std::min(compute_s * 1e9, kMaxNs))) : wall_ns;
    busy_until_ = t + compute_s;
    double t_apply = t + compute_s;
    if (decoupled_)  // published at the first tick after the step finished
      t_apply = t + std::max(1.0, std::ceil(compute_s / period_ - 1e-9)) * period_;
    queue.push(t_apply + o_.input_delay_s, u_cmd.data());
    return true;
  }

 private:
  plugins::Controller& c_;
  const nrtrack_reference& ref_;
  double period_;
  const Options& o_;
  const Latency& lat_;
  bool decoupled_;
  ComputeClock clock_;

 public:
  CommandQueue queue;          // commands waiting to act, oldest first
  std::vector<double> u_cmd;   // the newest command

 private:
  std::vector<double> x_pred_;
  sdk::ExplicitIntegrator<> model_rk4_;
  double busy_until_ = -1.0;   // still computing until then
  double last_compute_s_ = 0.0;
};

// The log's columns and limits, sized for the whole run.
void start_log(runlog::RunLog& log, const plugins::Vehicle& plant,
               const plugins::Controller& controller, const Plant& p, size_t ticks) {
  const auto& info = plant.info();
  log.state_names.assign(info.state_names, info.state_names + plant.nx());
  log.input_names.assign(info.input_names, info.input_names + plant.nu());
  log.output_state.assign(info.output_state, info.output_state + info.ny);
  log_limits(controller, p.lo, p.hi, log);
  log.reserve(ticks);
}

// One row: the true state at the tick with the reference at the same instant.
void log_tick(runlog::RunLog& log, double t, const trajectory::Trajectory& reference,
              const std::vector<double>& x, const std::vector<double>& u_cmd, int64_t solve_ns,
              uint32_t flags) {
  double r[trajectory::kOutputs];
  reference.sample(t, r, nullptr, nullptr);
  log_row(log, t, x, u_cmd, r, solve_ns, flags);
}

}  // namespace

Result simulate(const plugins::Vehicle& plant, plugins::Controller& controller,
                const trajectory::Trajectory& reference, const Options& o) {
  const double period = controller.period();
  validate(plant, period, o);
  const double t_end = o.duration_s > 0 ? o.duration_s : reference.duration();
  const nrtrack_reference ref = as_reference(reference);
  const size_t ticks = static_cast<size_t>(std::floor(t_end / period + 1e-9)) + 1;

  Disturbances disturbances(plant, o);
  Plant p(plant, o, reference, disturbances);
  ControlComputer computer(controller, ref, period, plant.nx(), plant.nu(), o);
  computer.u_cmd = p.u;
  Result res;
  start_log(res.log, plant, controller, p, ticks);

  std::vector<double> y(plant.nx());
  disturbances.measure(p.x, y);
  controller.reset(0.0, y.data(), p.u.data());

  double next_progress = 0.0;
  std::string step_error;
  for (size_t k = 0; k < ticks; ++k) {
    const double t = static_cast<double>(k) * period;
    if (o.progress && t >= next_progress) {
      o.progress(t, t_end);
      next_progress = t + std::max(1.0, t_end / 50.0);
    }
    disturbances.measure(p.x, y);
    uint32_t flags = 0;
    int64_t solve_ns = -1;
    if (!computer.busy(t)) {
      if (!computer.step(t, y, p.u, solve_ns, step_error)) {
        res.diverged = true;
        res.message = "controller failed at t = " + std::to_string(t) + " s: " + step_error;
        res.t_end = t;
        break;
      }
      flags |= runlog::kControllerTick;
    } else {
      flags |= runlog::kDeadlineMiss;  // still computing the previous command
      ++res.deadline_misses;
    }
    ++res.ticks;
    log_tick(res.log, t, reference, p.x, computer.u_cmd, solve_ns, flags);
    res.t_end = t;
    if (k + 1 == ticks) break;

    const double t_next = static_cast<double>(k + 1) * period;
    p.advance(t, t_next, computer.queue);
    if (auto why = divergence(plant, p.x, t_next); !why.empty()) {
      res.diverged = true;
      res.message = std::move(why);
      res.t_end = t_next;
      break;
    }
  }
  res.counters = controller.counters();
  return res;
}

}  // namespace nrtrack::sim
