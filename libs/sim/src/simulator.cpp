// simulator.cpp — the closed loop: controller ticks at its own period, the plant integrated by
// RK4 at a fine step in between, commands applied after latency and delay.
#include <nrtrack/sim/simulator.hpp>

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

}  // namespace

Result simulate(const plugins::Vehicle& plant, plugins::Controller& controller,
                const trajectory::Trajectory& reference, const Options& o) {
  const int nx = plant.nx(), nu = plant.nu();
  const double period = controller.period();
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
  if (o.input_delay_s < 0 || o.latency.fixed_s < 0 || o.latency.cpu_scale <= 0)
    throw std::runtime_error("delays must be non-negative and the CPU scale positive");

  const double t_end = o.duration_s > 0 ? o.duration_s : reference.duration();
  const nrtrack_reference ref = as_reference(reference);
  const auto& info = plant.info();

  // Initial condition: at rest on the reference's first point unless given.
  std::vector<double> x(nx), u(nu), u_cmd(nu), y(nx), xdot(nx);
  {
    double r0[trajectory::kOutputs];
    reference.sample(0.0, r0, nullptr, nullptr);
    plant.equilibrium(r0, x.data(), u.data());
    if (!o.x0.empty()) x = o.x0;
    if (!o.u0.empty()) u = o.u0;
  }
  u_cmd = u;

  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const bool disturbed = o.gust_std_n > 0 || o.wind_force_n[0] != 0 || o.wind_force_n[1] != 0 ||
                         o.wind_force_n[2] != 0;
  if (disturbed && !plant.model().vt->f_ext)
    throw std::runtime_error("vehicle '" + plant.name() + "' does not support wind forces");
  std::array<double, 3> gust{};

  Result res;
  auto& log = res.log;
  log.state_names.assign(info.state_names, info.state_names + nx);
  log.input_names.assign(info.input_names, info.input_names + nu);
  log.output_state.assign(info.output_state, info.output_state + info.ny);
  log.input_lo.resize(nu);
  log.input_hi.resize(nu);
  controller.input_limits(log.input_lo.data(), log.input_hi.data());
  const size_t ticks = static_cast<size_t>(std::floor(t_end / period + 1e-9)) + 1;
  log.reserve(ticks);

  auto measure = [&] {
    for (int i = 0; i < nx; ++i)
      y[i] = x[i] + (o.noise_std.empty() ? 0.0 : o.noise_std[i] * normal(rng));
  };
  measure();
  controller.reset(0.0, y.data(), u.data());

  // Pending commands: at most one per tick within delay + one period of latency overlap.
  CommandQueue queue(nu, static_cast<size_t>(std::ceil(o.input_delay_s / period)) + 4);
  double busy_until = -1.0;  // the controller is still computing until then
  std::vector<double> k1(nx), k2(nx), k3(nx), k4(nx), xs(nx);
  auto deriv = [&](const std::vector<double>& xv, std::vector<double>& out) {
    if (disturbed) {
      const double fw[3] = {o.wind_force_n[0] + gust[0], o.wind_force_n[1] + gust[1],
                            o.wind_force_n[2] + gust[2]};
      plant.model().vt->f_ext(plant.model().self, xv.data(), u.data(), fw, out.data());
    } else {
      plant.f(xv.data(), u.data(), out.data());
    }
  };
  const double gust_decay = std::exp(-o.plant_step_s / o.gust_tau_s);
  const double gust_kick = o.gust_std_n * std::sqrt(1.0 - gust_decay * gust_decay);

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
      const auto start = std::chrono::steady_clock::now();
      const bool ok = controller.step(t, y.data(), ref, u_cmd.data(), &step_error);
      const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                          std::chrono::steady_clock::now() - start)
                          .count();
      if (!ok) {
        res.diverged = true;
        res.message = "controller failed at t = " + std::to_string(t) + " s: " + step_error;
        res.t_end = t;
        break;
      }
      solve_ns = ns;
      flags |= runlog::kControllerTick;
      double latency = 0.0;
      if (o.latency.mode == Latency::Mode::kFixed) latency = o.latency.fixed_s;
      else if (o.latency.mode == Latency::Mode::kMeasured) latency = 1e-9 * ns * o.latency.cpu_scale;
      busy_until = t + latency;
      queue.push(t + latency + o.input_delay_s, u_cmd.data());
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
    for (int i = 0; i < nu; ++i)
      if (u_cmd[i] <= log.input_lo[i] + 1e-9 * std::max(1.0, std::fabs(log.input_lo[i])) ||
          u_cmd[i] >= log.input_hi[i] - 1e-9 * std::max(1.0, std::fabs(log.input_hi[i])))
        flags |= runlog::kSaturated;
    log.flags.push_back(flags);
    res.t_end = t;
    if (k + 1 == ticks) break;

    // Plant: RK4 from t to the next tick, commands taking effect at sub-step boundaries.
    const double t_next = static_cast<double>(k + 1) * period;
    double ts = t;
    while (ts < t_next - 1e-12) {
      queue.release(ts, u.data());
      const double h = std::min(o.plant_step_s, t_next - ts);
      deriv(x, k1);
      for (int i = 0; i < nx; ++i) xs[i] = x[i] + 0.5 * h * k1[i];
      deriv(xs, k2);
      for (int i = 0; i < nx; ++i) xs[i] = x[i] + 0.5 * h * k2[i];
      deriv(xs, k3);
      for (int i = 0; i < nx; ++i) xs[i] = x[i] + h * k3[i];
      deriv(xs, k4);
      for (int i = 0; i < nx; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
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
