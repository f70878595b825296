// SPDX-License-Identifier: BSD-3-Clause
// replay.hpp — the pieces of `nrtrack replay` (cmd_replay.cpp wires them together):
// reading and analysing a log (libs/flightlog), the model-fit and counterfactual runs on vehicle
// and controller plugins, the ULog topic listing, and the table / JSON output.
#pragma once

#include <nrtrack/run/simulate_run.hpp>
#include "subcommand.hpp"

#include <nrtrack/flightlog/analysis.hpp>
#include <nrtrack/flightlog/flight_log.hpp>
#include <nrtrack/flightlog/throttle_map.hpp>
#include <nrtrack/metrics/metrics.hpp>
#include <nrtrack/plugin_loader/instances.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace nrtrack::cli::replay {

struct Options {
  std::string log;
  std::string format;
  std::string mapping;
  std::string plot;
  bool json = false;
  bool topics = false;
  bool allow_damaged = false;
  // --model-fit
  bool model_fit = false;
  std::string vehicle;  // default: the log's vehicle (quadrotor hardware: quadrotor_hw)
  std::vector<std::string> vehicle_sets;
  std::optional<double> lookahead_s;  // unset: 1.2 s blimp, 0.8 s quadrotor (the NR lookaheads)
  size_t fit_stride = 1;
  std::string thrust_map;  // default: from the log's platform
  // --controller
  std::string controller;
  std::string config;
  std::vector<std::string> sets;
  bool reset_each_row = false;
  std::string commands_csv;
  // --twin
  bool twin = false;
  std::vector<std::string> twin_sets;  // KEY=VALUE over what the twin estimated
};

// --- log <-> vehicle model (cli_replay_model_io.cpp)

// How a FlightLog's states and inputs map onto a vehicle plugin's.
struct ModelIo {
  bool usable = false;         // states and inputs both map
  bool inputs_usable = false;  // the inputs map (a log with part of the state still has its commands)
  std::string why_not;  // when !usable
  // Quadrotor logs give normalised throttle; the model takes thrust in N.
  std::optional<flightlog::ThrustMap> thrust_map;
  // Logged values -> model vectors (nx, nu); false when a value is not finite.
  bool state(const flightlog::FlightLog& log, size_t row, double* x) const;
  bool input(const flightlog::FlightLog& log, size_t row, double* u) const;
  // A model input back in the log's units (thrust -> throttle).
  double input_in_log_units(size_t index, double model_value) const;
};

ModelIo model_io(const flightlog::FlightLog& log, const plugins::Vehicle& vehicle,
                 const std::string& thrust_map_name);

// An option an nrtrack log's run was given (`option.NAME` metadata, one value), or "".
std::string logged_option(const flightlog::FlightLog& log, const std::string& option);
// The vehicle spec replay uses when --vehicle is not given; "" when the log does not say.
std::string default_vehicle(const flightlog::FlightLog& log);

// --- model fit (cli_replay_model_fit.cpp)

struct OutputError {
  std::string name;
  double mean = 0, rms = 0, max_abs = 0;  // prediction minus logged, in the output's unit
};

struct ModelFit {
  std::string vehicle;
  std::string thrust_map;  // "" when not needed
  double lookahead_s = 0;
  size_t samples = 0;   // predictions compared
  size_t skipped = 0;   // start rows without a full window, finite data or a finite prediction
  std::vector<OutputError> outputs;  // x, y, z, yaw
};

ModelFit fit_model(const flightlog::FlightLog& log, const plugins::Vehicle& vehicle,
                   const ModelIo& io, double lookahead_s, size_t stride);

// --- counterfactual (cli_replay_counterfactual.cpp)

struct InputComparison {
  std::string name;
  double logged_mean = 0, controller_mean = 0;
  double rms_difference = 0, max_abs_difference = 0;  // log units
};

struct Counterfactual {
  std::string controller;
  double period_s = 0;
  bool reset_each_row = false;
  std::vector<double> commands;  // rows * nu, log units; NaN where the step failed
  std::vector<double> step_us;   // rows; wall-clock time of the row's step, NaN where none ran
  metrics::Compute compute;
  size_t failures = 0;
  std::string first_failure;
  std::vector<InputComparison> inputs;
};

Counterfactual run_counterfactual(const flightlog::FlightLog& log, plugins::Controller& controller,
                                  const ModelIo& io, bool reset_each_row);

// Writes t, the logged inputs and the controller's, and the step time, as CSV.
void write_commands_csv(const flightlog::FlightLog& log, const Counterfactual& cf,
                        const std::string& path);

// --- flight twin (cli_replay_twin.cpp)

// The conditions the twin does not estimate, stated (docs/replay.md#flight-twin---twin): the
// command-to-vehicle delay that every blimp controller showed (docs/fidelity.md), and the gust
// level of a flight too short to estimate it from.
constexpr double kTwinGustN = 0.0025;
constexpr double kTwinInputDelayMs = 50;

struct Twin {
  std::string controller;
  SimulateOptions options;              // the run as flown, estimated pieces in place
  std::vector<std::string> overridden;  // keys --twin-set changed
  size_t rows = 0, start_row = 0, held_rows = 0, force_rows = 0;
  std::array<double, 3> force_n{};  // the mean world force the model leaves unexplained (the twin's wind)
  std::vector<double> noise;         // per state, the states' units
  double gust_n = 0;                 // the gust level estimated (N per axis, OU with tau 2 s)
  std::string compute_description;
  RunOutput run;
  std::string paper_rule;  // the flight's rule ("blimp", "quadrotor"), when the twin could be scored by it
  // The twin's figures by that rule, under the flight's keys (rmse_blimp; rmse_quad_clipped,
  // rmse_quad_with_transients); nullopt where the twin has none.
  std::vector<std::pair<std::string, std::optional<double>>> paper;
  // The states the log lacks (the quadrotor logs' velocities and attitude), fitted to the first
  // window (docs/identify.md); empty for a full-state log.
  std::vector<std::string> fitted_states;
};

// A row that repeats the previous one in every state: the logger held its last sample.
bool held_sample(const runlog::RunLog& log, size_t row);

// The log's metadata value, or "".
std::string metadata_or_empty(const flightlog::FlightLog& log, const std::string& key);
// Flies the twin of `log` (its reference, start, controller, compute and conditions); `o` gives
// --vehicle, --controller, --config, --set and --twin-set. Throws Failure.
Twin fly_twin(const flightlog::FlightLog& log, const flightlog::Report& report, const Options& o,
              const plugins::Registry& registry);

// --- output (cli_replay_output.cpp)

struct Extras {
  std::optional<ModelFit> model_fit;
  std::string model_fit_unavailable;
  std::optional<Counterfactual> counterfactual;
  std::optional<Twin> twin;
};

void print_table(const flightlog::FlightLog& log, const flightlog::Report& report, const Extras& extras);
// The flight's figure by its paper rule under `key` (rmse_blimp, rmse_quad_clipped,
// rmse_quad_with_transients); NaN where it has none.
double flight_paper_figure(const flightlog::Report& report, const std::string& key);
std::string report_json(const flightlog::FlightLog& log, const flightlog::Report& report, const Extras& extras);

// --- ULog topics (cli_replay_topics.cpp)

void list_topics(const Options& options);

}  // namespace nrtrack::cli::replay
