// SPDX-License-Identifier: BSD-3-Clause
// cli_replay_model_fit.cpp — how well the vehicle model predicts the logged flight.
//
// From each logged state (every `stride`-th row), integrate the model with the logged inputs
// held between rows (zero-order hold, as the vehicle received them) up to the first row at
// least `lookahead` later, and compare the predicted outputs with the logged ones there. The
// lookahead defaults to the NR controller's, so the numbers say how good the predictions it
// steers by are on this vehicle.
#include "replay.hpp"

#include <nrtrack/metrics/metrics.hpp>
#include <nrtrack/metrics/paper.hpp>
#include <nrtrack/sdk/integrator.hpp>

#include <algorithm>
#include <cmath>

namespace nrtrack::cli::replay {

namespace {

constexpr double kMaxStep = 0.01;  // s; RK4 sub-step inside each logged interval

}  // namespace

ModelFit fit_model(const flightlog::FlightLog& log, const plugins::Vehicle& vehicle, const ModelIo& io,
                   double lookahead_s, size_t stride) {
  ModelFit fit;
  fit.vehicle = vehicle.name();
  fit.lookahead_s = lookahead_s;
  if (io.thrust_map) fit.thrust_map = flightlog::name_of(*io.thrust_map);
  const runlog::RunLog& run = log.log;
  const size_t rows = run.rows(), nx = static_cast<size_t>(vehicle.nx()), nu = static_cast<size_t>(vehicle.nu());
  const auto& info = vehicle.info();
  const std::vector<size_t> target = metrics::lookahead_pairs(run.t, 0, rows, lookahead_s);

  std::vector<double> x(nx), x_end(nx), u(nu);
  sdk::ExplicitIntegrator<> rk4(vehicle.nx());
  auto model = [&](int, const double* z, double* zdot) { vehicle.f(z, u.data(), zdot); };
  struct Sums {
    double sum = 0, sum2 = 0, max_abs = 0;
  } sums[NRTRACK_NY];
  for (size_t r = 0; r < rows; r += std::max<size_t>(stride, 1)) {
    const size_t j = target[r];
    if (j >= rows || !io.state(log, r, x.data()) || !io.state(log, j, x_end.data())) {
      ++fit.skipped;
      continue;
    }
    bool ok = true;
    for (size_t k = r; k < j && ok; ++k) {
      const double dt = run.t[k + 1] - run.t[k];
      if (!(dt > 0)) continue;  // repeated timestamps: nothing to integrate
      if (!io.input(log, k, u.data())) {
        ok = false;
        break;
      }
      const int steps = static_cast<int>(std::ceil(dt / kMaxStep - 1e-9));
      const double h = dt / steps;
      for (int s = 0; s < steps; ++s) rk4.step<sdk::Integrator::kRk4>(h, x.data(), model);
      for (double v : x) ok = ok && std::isfinite(v);
    }
    if (!ok) {
      ++fit.skipped;
      continue;
    }
    for (int o = 0; o < info.ny; ++o) {
      const size_t idx = static_cast<size_t>(info.output_state[o]);
      double e = x[idx] - x_end[idx];
      if (info.output_is_angle && info.output_is_angle[o]) e = metrics::wrap_angle(e);
      sums[o].sum += e;
      sums[o].sum2 += e * e;
      sums[o].max_abs = std::max(sums[o].max_abs, std::fabs(e));
    }
    ++fit.samples;
  }
  for (int o = 0; o < info.ny; ++o) {
    OutputError e;
    e.name = info.state_names[info.output_state[o]];
    if (fit.samples) {
      const double n = static_cast<double>(fit.samples);
      e.mean = sums[o].sum / n;
      e.rms = std::sqrt(sums[o].sum2 / n);
      e.max_abs = sums[o].max_abs;
    }
    fit.outputs.push_back(e);
  }
  return fit;
}

}  // namespace nrtrack::cli::replay
