// simulator.cpp — the closed loop: controller ticks at its own period, the plant integrated by
// RK4 at a fine step in between, commands applied after compute latency and transport delay and
// saturated at the plant's actuator limits.
#include <nrtrack/sim/simulator.hpp>

#include <nrtrack/sdk/integrator.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

namespace nrtrack::sim {

namespace {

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

std::string state_text(const plugins::Vehicle& v, const std::vector<double>& x) {
  std::string s;
  char buf[64];
  for (int i = 0; i < v.nx(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%s=%.6g", i ? " " : "", v.info().state_names[i], x[i]);
    s += buf;
  }
  return s;
}

// Returns the index of the first state that is non-finite or beyond its limit, or -1.
int diverged_state(const nrtrack_vehicle_info& info, const std::vector<double>& x) {
  for (int i = 0; i < info.nx; ++i) {
    if (!std::isfinite(x[i])) return i;
    const double lim = info.state_limit ? info.state_limit[i] : 0.0;
    if (lim > 0 && std::fabs(x[i]) > lim) return i;
  }
  return -1;
}

void validate(const plugins::Vehicle& plant, double period, const Options& o) {
  const int nx = plant.nx(), nu = plant.nu();
  if (!(period > 0) || !std::isfinite(period))
    throw std::runtime_error("controller period must be positive");
  if (!(o.plant_step_s > 0) || o.plant_step_s > period)
    throw std::runtime_error("plant step must be positive and no longer than the control period");
  if (!o.noise_std.empty() && static_cast<int>(o.noise_std.size()) != nx)
    throw std::runtime_error("noise needs one standard deviation per state (" +
                             std::to_string(nx) + ")");
  if (!o.x0.empty() && static_cast<int>(o.x0.size()) != nx)
    throw std::runtime_error("initial state needs " + std::to_string(nx) + " values");
  if (!o.u0.empty() && static_cast<int>(o.u0.size()) != nu)
    throw std::runtime_error("initial input needs " + std::to_string(nu) + " values");
  const auto& l = o.latency;
  if (o.input_delay_s < 0 || l.fixed_s < 0 || !(l.cpu_scale > 0))
    throw std::runtime_error("delays must be non-negative and the CPU scale positive");
  if (l.mode == Latency::Mode::kLognormal && (!(l.mean_s > 0) || !(l.std_s >= 0)))
    throw std::runtime_error("a compute-time distribution needs a positive mean and std >= 0");
  if (l.mode == Latency::Mode::kReported && !l.step_cost_s)
    throw std::runtime_error("a reported compute time needs the controller's step cost");
  if (l.delay_compensation) {
    if (l.architecture != Latency::Architecture::kDecoupled)
      throw std::runtime_error("delay compensation goes with the decoupled architecture");
    if (!l.prediction_model || l.prediction_model->nx() != nx || l.prediction_model->nu() != nu)
      throw std::runtime_error("delay compensation needs the controller's model of the plant");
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

bool beyond_limits(const runlog::RunLog& log, const std::vector<double>& u) {
  for (size_t i = 0; i < u.size(); ++i)
    if (u[i] <= log.input_lo[i] + 1e-9 * std::max(1.0, std::fabs(log.input_lo[i])) ||
        u[i] >= log.input_hi[i] - 1e-9 * std::max(1.0, std::fabs(log.input_hi[i])))
      return true;
  return false;
}

}  // namespace

Result simulate(const plugins::Vehicle& plant, plugins::Controller& controller,
                const trajectory::Trajectory& reference, const Options& o) {
  const double period = controller.period();
  validate(plant, period, o);
  const int nx = plant.nx(), nu = plant.nu();
  const double t_end = o.duration_s > 0 ? o.duration_s : reference.duration();
  const nrtrack_reference ref = as_reference(reference);
  const auto& info = plant.info();
  const auto& lat = o.latency;
  const bool decoupled = lat.architecture == Latency::Architecture::kDecoupled;

  // Initial condition: at rest on the reference's first point unless given.
  std::vector<double> x(nx), u(nu), u_cmd(nu), y(nx), x_pred(nx);
  {
    double r0[trajectory::kOutputs];
    reference.sample(0.0, r0, nullptr, nullptr);
    plant.equilibrium(r0, x.data(), u.data());
    if (!o.x0.empty()) x = o.x0;
    if (!o.u0.empty()) u = o.u0;
  }
  u_cmd = u;
  std::vector<double> plant_lo(nu), plant_hi(nu);
  plant.input_limits(plant_lo.data(), plant_hi.data());
  auto saturate = [&](std::vector<double>& v) {
    for (int i = 0; i < nu; ++i) v[i] = std::clamp(v[i], plant_lo[i], plant_hi[i]);
  };
  saturate(u);

  // Disturbances: measurement noise, constant wind and Ornstein-Uhlenbeck gusts.
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const bool disturbed = o.gust_std_n > 0 || o.wind_force_n[0] != 0 || o.wind_force_n[1] != 0 ||
                         o.wind_force_n[2] != 0;
  if (disturbed && !plant.has_f_ext())
    throw std::runtime_error("vehicle '" + plant.name() + "' does not support wind forces");
  std::array<double, 3> gust{};
  const double gust_decay = std::exp(-o.plant_step_s / o.gust_tau_s);
  const double gust_kick = o.gust_std_n * std::sqrt(1.0 - gust_decay * gust_decay);
  auto measure = [&] {
    for (int i = 0; i < nx; ++i)
      y[i] = x[i] + (o.noise_std.empty() ? 0.0 : o.noise_std[i] * normal(rng));
  };
  auto plant_deriv = [&](int, const double* xv, double* out) {
    if (disturbed) {
      const double fw[3] = {o.wind_force_n[0] + gust[0], o.wind_force_n[1] + gust[1],
                            o.wind_force_n[2] + gust[2]};
      plant.f_ext(xv, u.data(), fw, out);
    } else {
      plant.f(xv, u.data(), out);
    }
  };
  auto model_deriv = [&](int, const double* xv, double* out) {
    lat.prediction_model->f(xv, u.data(), out);
  };

  Result res;
  auto& log = res.log;
  log.state_names.assign(info.state_names, info.state_names + nx);
  log.input_names.assign(info.input_names, info.input_names + nu);
  log.output_state.assign(info.output_state, info.output_state + info.ny);
  log_limits(controller, plant_lo, plant_hi, log);
  const size_t ticks = static_cast<size_t>(std::floor(t_end / period + 1e-9)) + 1;
  log.reserve(ticks);

  measure();
  controller.reset(0.0, y.data(), u.data());

  // Pending commands: at most one per tick within delay + latency overlap.
  CommandQueue queue(nu, static_cast<size_t>(std::ceil(o.input_delay_s / period)) + 4);
  ComputeClock clock(lat, o.seed);
  sdk::ExplicitIntegrator<> plant_rk4(nx), model_rk4(nx);  // RK4 workspaces, sized once
  double busy_until = -1.0;  // the controller is still computing until then
  double last_compute_s = 0.0;

  // Starts a step at tick time t from the measurement; returns false when it failed.
  auto control_step = [&](double t, int64_t& solve_ns, std::string& error) {
    double t_step = t;
    const double* state = y.data();
    double publish_wait = 0.0;  // decoupled: ticks until the command goes out
    if (decoupled) {
      publish_wait = std::max(1.0, std::ceil(clock.expected(last_compute_s) / period - 1e-9));
      if (lat.delay_compensation) {
        // Predict the state at the publish tick with the controller's own model.
        x_pred = y;
        const double horizon = publish_wait * period;
        const int n = std::max(1, static_cast<int>(std::ceil(horizon / o.plant_step_s - 1e-9)));
        for (int i = 0; i < n; ++i)
          model_rk4.step<sdk::Integrator::kRk4>(horizon / n, x_pred.data(), model_deriv);
        t_step = t + horizon;
        state = x_pred.data();
      }
    }
    const auto start = std::chrono::steady_clock::now();
    const bool ok = controller.step(t_step, state, ref, u_cmd.data(), &error);
    const auto wall_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                             std::chrono::steady_clock::now() - start).count();
    if (!ok) return false;
    const double compute_s = clock.duration(1e-9 * static_cast<double>(wall_ns));
    last_compute_s = compute_s;
    solve_ns = clock.emulated() ? static_cast<int64_t>(std::llround(compute_s * 1e9)) : wall_ns;
    busy_until = t + compute_s;
    double t_apply = t + compute_s;
    if (decoupled)  // published at the first tick after the step finished
      t_apply = t + std::max(1.0, std::ceil(compute_s / period - 1e-9)) * period;
    queue.push(t_apply + o.input_delay_s, u_cmd.data());
    return true;
  };

  double next_progress = 0.0;
  std::string step_error;
  for (size_t k = 0; k < ticks; ++k) {
    const double t = static_cast<double>(k) * period;
    if (o.progress && t >= next_progress) {
      o.progress(t, t_end);
      next_progress = t + std::max(1.0, t_end / 50.0);
    }
    measure();
    uint32_t flags = 0;
    int64_t solve_ns = -1;
    if (t + 1e-12 >= busy_until) {
      if (!control_step(t, solve_ns, step_error)) {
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

    // Log the true state at the tick with the reference at the same instant.
    double r[trajectory::kOutputs];
    reference.sample(t, r, nullptr, nullptr);
    log.t.push_back(t);
    log.x.insert(log.x.end(), x.begin(), x.end());
    log.u.insert(log.u.end(), u_cmd.begin(), u_cmd.end());
    log.ref.insert(log.ref.end(), r, r + trajectory::kOutputs);
    log.solve_ns.push_back(solve_ns);
    if (beyond_limits(log, u_cmd)) flags |= runlog::kSaturated;
    log.flags.push_back(flags);
    res.t_end = t;
    if (k + 1 == ticks) break;

    // Plant: RK4 from t to the next tick, commands taking effect at sub-step boundaries.
    const double t_next = static_cast<double>(k + 1) * period;
    double ts = t;
    while (ts < t_next - 1e-12) {
      queue.release(ts, u.data());
      saturate(u);
      const double h = std::min(o.plant_step_s, t_next - ts);
      plant_rk4.step<sdk::Integrator::kRk4>(h, x.data(), plant_deriv);
      ts += h;
      if (o.gust_std_n > 0)
        for (auto& g : gust) g = gust_decay * g + gust_kick * normal(rng);
    }
    if (const int bad = diverged_state(info, x); bad >= 0) {
      res.diverged = true;
      char buf[160];
      std::snprintf(buf, sizeof buf, "diverged at t = %.3f s (%s = %.6g%s): ", t_next,
                    info.state_names[bad], x[bad],
                    std::isfinite(x[bad]) ? " beyond its limit" : "");
      res.message = buf + state_text(plant, x);
      res.t_end = t_next;
      break;
    }
  }
  res.counters = controller.counters();
  return res;
}

}  // namespace nrtrack::sim
