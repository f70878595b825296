// nrtrack/sim/simulator.hpp — closed-loop simulation: a plant integrated by RK4 at a fine step,
// a controller sampled at its own period with zero-order hold, optional noise, model mismatch,
// wind, input delay and real-time latency emulation. Deterministic for a given seed.
#pragma once

#include <nrtrack/plugin_loader/instances.hpp>
#include <nrtrack/runlog/run_log.hpp>
#include <nrtrack/trajectory/trajectory.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace nrtrack::sim {

struct Latency {
  enum class Mode { kNone, kFixed, kMeasured };
  Mode mode = Mode::kNone;
  double fixed_s = 0.0;    // kFixed: every command takes effect this long after its tick
  double cpu_scale = 1.0;  // kMeasured: measured compute time times this (a slower CPU)
};

struct Options {
  double plant_step_s = 1e-3;
  double duration_s = -1.0;                 // < 0: the trajectory's duration
  uint64_t seed = 1;
  std::vector<double> noise_std;            // per state (nx) or empty: measurement noise
  std::array<double, 3> wind_force_n{};     // constant world-frame force on the vehicle
  double gust_std_n = 0.0;                  // gust force (Ornstein-Uhlenbeck), per axis
  double gust_tau_s = 2.0;                  // gust correlation time
  double input_delay_s = 0.0;               // transport delay of every command
  Latency latency;
  std::vector<double> x0;                   // initial plant state; empty: rest on r(0)
  std::vector<double> u0;                   // initial command; empty: the equilibrium input
  // Called now and then with the simulated time, for progress output.
  std::function<void(double t, double t_end)> progress;
};

struct Result {
  runlog::RunLog log;                        // one row per controller tick
  bool diverged = false;
  std::string message;                       // why the run stopped early (time and state)
  double t_end = 0.0;
  size_t ticks = 0;
  size_t deadline_misses = 0;
  std::vector<nrtrack_counter> counters;     // the controller's, at the end
};

// `plant` is integrated; `controller` was created on its own model (which may differ from the
// plant: model mismatch). Throws std::runtime_error only for invalid options.
Result simulate(const plugins::Vehicle& plant, plugins::Controller& controller,
                const trajectory::Trajectory& reference, const Options& options);

// Adapts a Trajectory to the C reference a controller samples.
nrtrack_reference as_reference(const trajectory::Trajectory& trajectory);

}  // namespace nrtrack::sim
