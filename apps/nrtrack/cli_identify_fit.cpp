// SPDX-License-Identifier: BSD-3-Clause
// cli_identify_fit.cpp — what `identify` fits for each vehicle (its recipe) and the fit itself:
// the recipe's quantities by NLopt's BOBYQA on the window cost at each delay of a grid, then each
// flight's constant world force (net weight, air current) in closed form (docs/identify.md).
#include "identify.hpp"
#include <nrtrack/run/option_numbers.hpp>

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace nrtrack::cli::identify {

namespace {

// The blimp (paper §III-A; docs/identify.md says what each line rests on). Outputs: 0 x, 1 y,
// 2 z, 3 yaw; states: 0-2 body velocity, 3-5 body rates.
Recipe blimp_recipe() {
  Recipe r;
  r.vehicle = "blimp";
  r.quantities = {
      {"yaw_torque_gain", "", 0, 0.2, 10.0, "yaw_torque_gain", 0},
      {"damping[5]", "N m s", 0, 0.0, 0.005, "damping", 5},
      {"bias tau_z", "N m", 0, -3e-4, 3e-4, "", 0},
  };
  r.scoring = {{3}, {5}, false};
  r.force_scoring = {{0, 1, 2}, {0, 1, 2}, true};
  r.delay_grid_s = {0.0, 0.025, 0.05, 0.075, 0.1, 0.125, 0.15};
  r.bias_input = 3;
  r.held = {
      {"i_rb", "the flights cannot tell a yaw torque gain from a smaller yaw inertia; the gain carries the "
               "yaw response, so the inertia of the roll and pitch pendulum stays nominal"},
      {"added_mass[1..2], damping[1..2]", "y and z answer the controllers' disturbance rejection as much as "
               "their mass: closed-loop flights cannot separate the two"},
      {"added_mass[0], damping[0]", "x: the flights' surge response is the nominal one (inverse dynamics: "
               "0.19-0.20 kg against the nominal model's 0.185 kg through the same fit, docs/fidelity.md)"},
      {"r_z, thrust_lever", "the flights' roll/pitch pendulum fits a lower CG, but the flown NR goes unstable "
               "in roll against it, which the flights contradict"},
      {"input_lower, input_upper", "the actuators' limits; the commands are saturated at them"},
  };
  return r;
}

// The quadrotor from the paper's 4-state logs (x, y, z, yaw; throttle and body rates): the altitude
// channel gives the mass against the thrust map and the thrust's lag (the motors) behind the
// command, the velocities and the attitude start free.
// States: 0-2 position, 3-5 velocity, 6-8 attitude; outputs 0 x, 1 y, 2 z, 3 yaw.
Recipe quadrotor_recipe() {
  Recipe r;
  r.vehicle = "quadrotor";
  r.quantities = {
      {"mass", "kg", 0, 0.5, 5.0, "mass", 0},
      {"input_lag[0]", "s", 0, 0.01, 0.3, "input_lag", 0},
  };
  r.scoring = {{0, 1, 2}, {3, 4, 5, 6, 7}, false};
  r.force_scoring = {{0, 1, 2}, {3, 4, 5, 6, 7}, true};
  // The delay held (a grid of one): the twins' stated command delay, so that a twin on this vehicle
  // flies the delay the lag was fitted with.
  r.delay_grid_s = {replay::kTwinInputDelayMs * 1e-3};
  r.held = {
      {"delay", "the flights cannot tell the command delay from the lags: delay and lags fit alike at "
                "0.08 + 0, 0.06 + 0.035 and 0.1 + 0.01 s; the delay is held at the twins' stated 50 ms "
                "and the thrust lag fitted behind it"},
      {"thrust map", "the flights cannot tell the mass from the thrust map's scale: the mass carries both, "
                     "the platform's throttle-to-thrust curve stays"},
      {"input_lag[1..3]", "the body rates' lag (PX4's rate loop): fitted per axis it runs to the fit's floor "
                          "(10-14 ms, the logs' 10 ms rows) and leaves the position windows as they were; "
                          "held at 0, the commanded rates act at once"},
      {"g", "gravity"},
      {"input_lower, input_upper", "the actuators' limits; the commands are saturated at them"},
  };
  r.plan = {2.0, 1.0};
  return r;
}

const std::map<std::string, Recipe>& recipes() {
  static const std::map<std::string, Recipe> all = {{"blimp", blimp_recipe()}, {"quadrotor", quadrotor_recipe()}};
  return all;
}

}  // namespace

const Recipe* recipe_for(const std::string& plugin) {
  const auto it = recipes().find(plugin);
  return it == recipes().end() ? nullptr : &it->second;
}

std::string recipe_vehicles() {
  std::string out;
  for (const auto& [name, recipe] : recipes()) out += (out.empty() ? "" : ", ") + name;
  return out;
}

std::vector<double> nominal_values(const VehicleSetup& base, const Recipe& recipe) {
  std::vector<double> out;
  for (const Quantity& q : recipe.quantities) {
    const std::vector<double> v = q.key.empty() ? std::vector<double>{} : base.params.get(q.key);
    out.push_back(static_cast<size_t>(q.index) < v.size() ? v[static_cast<size_t>(q.index)] : 0.0);
  }
  return out;
}

VehicleSetup fitted_vehicle(const VehicleSetup& base, const Recipe& recipe, const std::vector<double>& values) {
  config::ParamSet params = base.params;
  std::map<std::string, std::vector<double>> arrays;
  for (size_t i = 0; i < recipe.quantities.size(); ++i) {
    const Quantity& q = recipe.quantities[i];
    if (q.key.empty()) continue;
    auto& v = arrays.try_emplace(q.key, params.get(q.key)).first->second;
    v[static_cast<size_t>(q.index)] = values[i];
  }
  for (const auto& [key, v] : arrays) {
    std::string text = key + "=";
    for (size_t k = 0; k < v.size(); ++k) {
      if (k) text += ',';
      text += exact_number(v[k]);
    }
    params.set(text, "identify");
  }
  plugins::Vehicle v(*base.plugin, params.values());
  return VehicleSetup{base.spec, base.config_path, std::move(params), std::move(v), base.plugin};
}

std::vector<Conditions> conditions_of(const Recipe& recipe, const FitResult& r, size_t flights, int nu,
                                      const std::vector<std::array<double, 3>>* forces) {
  Conditions c;
  c.delay_s = r.delay_s;
  if (recipe.bias_input >= 0) {
    c.input_bias.assign(static_cast<size_t>(nu), 0.0);
    for (size_t i = 0; i < recipe.quantities.size(); ++i)
      if (recipe.quantities[i].key.empty() && i < r.values.size())
        c.input_bias[static_cast<size_t>(recipe.bias_input)] += r.values[i];
  }
  std::vector<Conditions> out(flights, c);
  if (forces)
    for (size_t f = 0; f < flights && f < forces->size(); ++f) out[f].force_n = (*forces)[f];
  return out;
}

FitResult fit(const VehicleSetup& base, const Recipe& recipe,
              const std::vector<const Flight*>& flights, int jobs) {
  const size_t n = recipe.quantities.size();
  const int nu = base.vehicle.nu();
  FitResult result;
  const std::vector<double> nominal = nominal_values(base, recipe);
  std::vector<double> lo(n), hi(n);
  for (size_t i = 0; i < n; ++i) {
    lo[i] = recipe.quantities[i].lower;
    hi[i] = recipe.quantities[i].upper;
  }
  auto cost = [&](const std::vector<double>& values, double delay) {
    FitResult probe;
    probe.values = values;
    probe.delay_s = delay;
    const VehicleSetup v = fitted_vehicle(base, recipe, values);
    ++result.evaluations;
    return score_windows(v.vehicle, flights, conditions_of(recipe, probe, flights.size(), nu), recipe.scoring, jobs)
        .sum_squares;
  };
  result.cost_nominal = cost(nominal, 0.0);

  // BOBYQA on the quantities scaled to [0, 1] (their ranges differ by eight orders of magnitude).
  auto minimise = [&](std::vector<double> start, double delay, double& best) {
    std::vector<double> z(n);
    for (size_t i = 0; i < n; ++i) z[i] = std::clamp((start[i] - lo[i]) / (hi[i] - lo[i]), 0.0, 1.0);
    nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(n));
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_initial_step(std::vector<double>(n, 0.1));
    opt.set_xtol_rel(1e-4);
    opt.set_ftol_rel(1e-7);
    opt.set_maxeval(120);
    auto values_of = [&](const std::vector<double>& zz) {
      std::vector<double> v(n);
      for (size_t i = 0; i < n; ++i) v[i] = lo[i] + zz[i] * (hi[i] - lo[i]);
      return v;
    };
    auto fn = [&](const std::vector<double>& zz) { return cost(values_of(zz), delay); };
    using Fn = decltype(fn);
    opt.set_min_objective(
        [](const std::vector<double>& zz, std::vector<double>&, void* data) { return (*static_cast<Fn*>(data))(zz); },
        &fn);
    try {
      const auto rc = opt.optimize(z, best);
      result.stop = rc == nlopt::MAXEVAL_REACHED ? "evaluation budget reached" : "converged";
    } catch (const nlopt::roundoff_limited&) {
      best = fn(z);
      result.stop = "stopped by round-off";
    }
    return values_of(z);
  };

  // The delay by a grid (the commands are held per row, so the cost is a staircase in it),
  // alternating with the quantities: fit at the grid's middle, score every delay with that fit,
  // refit at the best, until the best delay stays (a delay and a gain trade off, so one pass can
  // stop at the wrong pair).
  constexpr int kRounds = 4;
  double best_delay = recipe.delay_grid_s[recipe.delay_grid_s.size() / 2], best = 0;
  std::vector<double> values = minimise(nominal, best_delay, best);
  for (int round = 0; round < kRounds; ++round) {
    const double fitted_at = best_delay;
    for (double d : recipe.delay_grid_s)
      if (d != fitted_at)
        if (const double c = cost(values, d); c < best) best = c, best_delay = d;
    if (best_delay == fitted_at) break;
    values = minimise(values, best_delay, best);
  }
  // One more BOBYQA from there: the first run stops at its tolerance in the long valley where the
  // yaw gain trades against the damping, at a point that moves with the model's last bits (a
  // held-out refit came out at 2.36 on one instruction-set level, 2.81 on the others); restarted,
  // every level lands on the same minimum.
  values = minimise(values, best_delay, best);
  result.values = values;
  result.delay_s = best_delay;
  result.cost_fitted = best;
  return result;
}

}  // namespace nrtrack::cli::identify
