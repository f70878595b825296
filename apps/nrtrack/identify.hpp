// SPDX-License-Identifier: BSD-3-Clause
// identify.hpp — `nrtrack identify`: the vehicle's identifiable parameters fitted to flights by
// output error (docs/identify.md). Windows of each flight are simulated from a logged state with
// the logged commands (saturated at the vehicle's limits, delayed), their initial velocities free,
// and the parameters chosen that make the simulated outputs follow the logged ones.
#pragma once

#include "replay.hpp"
#include <nrtrack/run/resolve.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace nrtrack::cli::identify {

// One flight, prepared once: the log's rows in the model's units.
struct Flight {
  std::string path, label;          // label: the file's stem
  std::string controller, trajectory;  // trajectory "" when no suite names it
  double period_s = 0;              // row spacing (median)
  double window_s = 0;              // window length
  std::vector<double> t;            // rows
  std::vector<double> x;            // rows * nx, the model's state; NaN where not finite
  std::vector<double> u;            // rows * nu, saturated at the limits; NaN where not finite
  std::vector<unsigned char> measured;  // the row's state was measured (finite, not a held sample)
  std::vector<int> column;              // per model state: the log's state column, -1 where the log lacks it
                                        // (every window then starts it free)
  std::vector<size_t> windows;      // first rows of the windows
  size_t held_rows = 0;
};

// The windows: `length_s` long, one every `every_s`.
struct WindowPlan {
  double length_s = 4.0, every_s = 2.0;
};

// Reads and prepares `path` for `vehicle`; throws Failure naming the file when the log is another
// vehicle's, its commands do not map, or it has no window.
Flight prepare_flight(const std::string& path, const plugins::Vehicle& vehicle, const WindowPlan& plan);
Flight prepare_flight(const flightlog::FlightLog& log, const plugins::Vehicle& vehicle, const WindowPlan& plan);

// What a window is simulated with besides the vehicle: the command delay, a constant bias added
// to each saturated command, a constant world-frame force.
struct Conditions {
  double delay_s = 0;
  std::vector<double> input_bias;  // nu; empty: none
  std::array<double, 3> force_n{};
};

// A window's scoring: which outputs count (vehicle output indices) and which states start free
// (their value at the window's first row is fitted, e.g. the velocities whose logged values lag).
struct Scoring {
  std::vector<int> outputs;
  std::vector<int> free_states;
  bool solve_force = false;  // a per-flight constant world force, fitted with the windows (linear)
};

// Sum of squared output errors of every window of `flights`, each window's free states at their
// best (Gauss-Newton on exact forward sensitivities), per flight; with
// `solve_force`, each flight's force is solved first and written to `forces` (flights' order).
struct WindowScore {
  double sum_squares = 0;
  size_t samples = 0;  // output samples compared
  std::vector<std::array<double, 3>> forces;
  std::vector<std::vector<double>> output_sum_squares;  // [flight][scored output]
  std::vector<size_t> flight_samples;                   // per flight, per output
};
WindowScore score_windows(const plugins::Vehicle& vehicle, const std::vector<const Flight*>& flights,
                          const std::vector<Conditions>& conditions, const Scoring& scoring, int jobs);

// The whole state at row `begin`: the logged states, and the free ones fitted to the window
// that starts there (as score_windows fits them). Empty when the window cannot be simulated.
std::vector<double> fitted_state(const plugins::Vehicle& vehicle, const Flight& flight, size_t begin,
                                 const Conditions& conditions, const Scoring& scoring);

// --- the fit (cli_identify_fit.cpp)

// A fitted quantity: a vehicle parameter element, the delay or an input bias.
struct Quantity {
  std::string name;     // "yaw_torque_gain", "damping[5]", "delay", "bias tau_z"
  std::string unit;
  double nominal = 0, lower = 0, upper = 0;
  std::string key;      // parameter key, "" for delay/bias
  int index = 0;        // element of the key
};

// A vehicle's identification: what is fitted, on which outputs, and what is held and why.
struct Recipe {
  std::string vehicle;  // plugin name
  std::vector<Quantity> quantities;   // fitted on the yaw-like channel below
  Scoring scoring;                    // of the quantities above
  Scoring force_scoring;              // per-flight net force (after the quantities)
  std::vector<double> delay_grid_s;   // delays tried (the fit takes the best)
  int bias_input = -1;                // the input that carries `bias` quantities, -1 none
  std::vector<std::pair<std::string, std::string>> held;  // parameter, why the data cannot fit it
  WindowPlan plan;  // the windows' default length and spacing (the vehicle's time scale)
};
// The recipe of an installed vehicle plugin; nullptr when nrtrack has none for it.
const Recipe* recipe_for(const std::string& plugin);
// The vehicles with a recipe, "blimp, quadrotor".
std::string recipe_vehicles();
// Each quantity's value in `base` (0 for the delay and biases: none).
std::vector<double> nominal_values(const VehicleSetup& base, const Recipe& recipe);

struct FitResult {
  std::vector<double> values;  // per quantity
  double delay_s = 0;
  double cost_nominal = 0, cost_fitted = 0;  // the recipe's window cost
  int evaluations = 0;
  std::string stop;
};
// Fits the recipe's quantities on `flights`.
FitResult fit(const VehicleSetup& base, const Recipe& recipe,
              const std::vector<const Flight*>& flights, int jobs);

// The vehicle with the fit's values set (the quantities that are parameters).
VehicleSetup fitted_vehicle(const VehicleSetup& base, const Recipe& recipe, const std::vector<double>& values);
// The conditions of each flight for a fit (delay, bias; force from `forces` when given).
std::vector<Conditions> conditions_of(const Recipe& recipe, const FitResult& r, size_t flights, int nu,
                                      const std::vector<std::array<double, 3>>* forces = nullptr);

}  // namespace nrtrack::cli::identify
