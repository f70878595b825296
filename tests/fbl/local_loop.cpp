// SPDX-License-Identifier: BSD-3-Clause
// local_loop.cpp — RK4 plant + ZOH controller, recording one row per controller tick.
#include "local_loop.hpp"

#include <nrtrack/sdk/integrator.hpp>

#include <cmath>

namespace nrtrack::fbl::testing {
namespace {

void rk4_step(const vehicles::BlimpModel& m, BlimpState& x, const BlimpInput& u, double h) {
  sdk::ExplicitIntegrator<12> rk4;
  rk4.step<sdk::Integrator::kRk4>(h, x.data(), [&](int, const double* z, double* zdot) {
    m.f<double>(z, u.data(), zdot);
  });
}

bool finite_and_upright(const BlimpState& x) {
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return std::fabs(x[10]) < 1.55;
}

}  // namespace

LoopResult run_local_loop(FblController& controller, const vehicles::BlimpModel& plant,
                          const PaperTrajectory& reference, const LoopOptions& o) {
  LoopResult out;
  const double t_end = o.duration_s < 0.0 ? reference.duration() : o.duration_s;
  const double period = controller.period();
  const int substeps = std::max(1, static_cast<int>(std::lround(period / o.plant_step_s)));
  const double h = period / substeps;

  double r0[4];
  reference.sample(0.0, r0, nullptr, nullptr);
  BlimpState x{};
  BlimpInput u{};
  const double y0[4] = {r0[0] + o.initial_offset[0], r0[1] + o.initial_offset[1],
                        r0[2] + o.initial_offset[2], r0[3] + o.initial_offset[3]};
  plant.equilibrium(y0, x.data(), u.data());
  controller.reset(0.0, x.data(), u.data());

  const nrtrack_reference c_ref = reference.as_reference();
  const sdk::Reference ref(c_ref);
  double sum_sq = 0.0;
  const long ticks = static_cast<long>(std::floor(t_end / period + 1e-9));
  for (long k = 0; k <= ticks; ++k) {
    const double t = k * period;
    controller.step(t, x.data(), ref, u.data());
    std::array<double, 4> r, rd;
    reference.sample(t, r.data(), rd.data(), nullptr);
    out.t.push_back(t);
    out.x.push_back(x);
    out.u.push_back(u);
    out.r.push_back(r);
    out.rdot.push_back(rd);
    const double e[4] = {x[6] - r[0], x[7] - r[1], x[8] - r[2], x[11] - r[3]};
    sum_sq += e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3];
    out.max_abs_roll = std::max(out.max_abs_roll, std::fabs(x[9]));
    out.max_abs_pitch = std::max(out.max_abs_pitch, std::fabs(x[10]));
    if (k == ticks) break;
    for (int s = 0; s < substeps; ++s) {
      rk4_step(plant, x, u, h);
      // Between ticks too: the barrier is a continuous-time guarantee.
      out.max_abs_roll = std::max(out.max_abs_roll, std::fabs(x[9]));
      out.max_abs_pitch = std::max(out.max_abs_pitch, std::fabs(x[10]));
    }
    if (!finite_and_upright(x)) {
      out.diverged = true;
      break;
    }
  }
  out.rmse = std::sqrt(sum_sq / static_cast<double>(out.t.size()));
  return out;
}

}  // namespace nrtrack::fbl::testing
