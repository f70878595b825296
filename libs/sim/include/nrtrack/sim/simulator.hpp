// SPDX-License-Identifier: BSD-3-Clause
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

// The computer the controller runs on: how long each step takes, and when its command acts.
struct Latency {
  enum class Mode {
    kNone,       // instantaneous: each command acts at its tick (compute is measured, not applied)
    kFixed,      // every step takes fixed_s
    kMeasured,   // the step's measured wall time times cpu_scale (a slower CPU)
    kLognormal,  // drawn per step (seeded) with mean_s and std_s: a positive distribution with
                 // exactly that mean and standard deviation
    kReported,   // what the controller says its step took, step_cost_s() asked right after each
                 // step: a processor in the loop's cycle count over its clock
  };
  // kBlocking: a command acts the moment its step finishes; ticks that come while the step is
  // still running are missed. kDecoupled (the paper's quadrotor NMPC "compute-and-publish"):
  // a publisher sends the newest finished command at every tick, so a command acts at the first
  // tick after its step finishes; with delay_compensation the step starts from the state
  // predicted (the controller's own model, input held) to the tick it will be published at.
  enum class Architecture { kBlocking, kDecoupled };
  Mode mode = Mode::kNone;
  double fixed_s = 0.0;
  double cpu_scale = 1.0;
  double mean_s = 0.0, std_s = 0.0;
  Architecture architecture = Architecture::kBlocking;
  bool delay_compensation = false;
  // The controller's model, needed by delay_compensation only; must outlive the run.
  const plugins::Vehicle* prediction_model = nullptr;
  // kReported only: the compute time of the step that has just returned, s.
  std::function<double()> step_cost_s;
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
  // One row per controller tick; solve_ns is the compute time the loop used (the emulated one
  // under a latency mode, else the measured one).
  runlog::RunLog log;
  bool diverged = false;
  std::string message;                       // why the run stopped early (time and state)
  double t_end = 0.0;
  size_t ticks = 0;
  size_t deadline_misses = 0;
  std::vector<nrtrack_counter> counters;     // the controller's, at the end
};

// `plant` is integrated, its inputs saturated at the plant's actuator limits; `controller` was
// created on its own model (which may differ from the plant: model mismatch). Throws
// nrtrack::Error (bad input) only for invalid options.
Result simulate(const plugins::Vehicle& plant, plugins::Controller& controller,
                const trajectory::Trajectory& reference, const Options& options);

// Adapts a Trajectory to the C reference a controller samples.
nrtrack_reference as_reference(const trajectory::Trajectory& trajectory);

}  // namespace nrtrack::sim
