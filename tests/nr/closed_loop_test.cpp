// SPDX-License-Identifier: BSD-3-Clause
// Quick closed-loop sanity checks (whole-trajectory tracking belongs to the simulator): RK4 plant
// at 1 ms, the controller's command held between its ticks.
#include "in_process_vehicle.hpp"
#include "nr_controller.hpp"
#include "paper_configs.hpp"
#include "test_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace nrtrack::nr {
namespace {

using testing::ReferenceFunction;
using testing::TestReference;

struct LoopResult {
  double late_rms = 0.0;   // position error RMS over the second half, m
  double worst = 0.0;      // largest position error after the first 2 s, m
  std::vector<double> u_min, u_max;
};

LoopResult run_loop(const sdk::Vehicle& plant, NrController& controller,
                    const ReferenceFunction& reference, std::vector<double> x, double duration) {
  const int nx = plant.nx(), nu = plant.nu();
  TestReference ref(plant.ny(), reference);
  std::vector<double> u(nu), k1(nx), k2(nx), k3(nx), k4(nx), s(nx);
  controller.reset(0.0, x.data(), nullptr);
  LoopResult out;
  out.u_min.assign(nu, INFINITY);
  out.u_max.assign(nu, -INFINITY);
  const double dt = controller.period();
  const int substeps = static_cast<int>(std::lround(dt / 1e-3));
  const double h = dt / substeps;
  const int ticks = static_cast<int>(duration / dt);
  double sum = 0.0;
  int late = 0;
  for (int k = 0; k < ticks; ++k) {
    const double t = k * dt;
    controller.step(t, x.data(), sdk::Reference(ref.c()), u.data());
    for (int j = 0; j < nu; ++j) {
      out.u_min[j] = std::min(out.u_min[j], u[j]);
      out.u_max[j] = std::max(out.u_max[j], u[j]);
    }
    for (int n = 0; n < substeps; ++n) {
      auto axpy = [&](const std::vector<double>& k, double c) {
        for (int i = 0; i < nx; ++i) s[i] = x[i] + c * k[i];
      };
      plant.f(x.data(), u.data(), k1.data());
      axpy(k1, 0.5 * h);
      plant.f(s.data(), u.data(), k2.data());
      axpy(k2, 0.5 * h);
      plant.f(s.data(), u.data(), k3.data());
      axpy(k3, h);
      plant.f(s.data(), u.data(), k4.data());
      for (int i = 0; i < nx; ++i) x[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    }
    double r[4];
    reference(t + dt, r, nullptr);
    double e2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double e = r[i] - x[plant.output_state(i)];
      e2 += e * e;
    }
    if (t + dt > 2.0) out.worst = std::max(out.worst, std::sqrt(e2));
    if (t + dt > duration / 2) {
      sum += e2;
      ++late;
    }
  }
  out.late_rms = std::sqrt(sum / late);
  return out;
}

TEST(ClosedLoop, BlimpPaperConfigTracksCircleA) {
  testing::Blimp blimp;
  NrController controller(testing::blimp_paper_config(), blimp.vehicle());
  std::vector<double> x(12, 0.0);
  x[6] = 0.8;
  x[8] = -1.3;
  const LoopResult r = run_loop(blimp.vehicle(), controller, testing::circle_horz(0.8, 0.0), x, 30.0);
  RecordProperty("late_rms_m", std::to_string(r.late_rms));
  EXPECT_LT(r.late_rms, 0.03);
  EXPECT_LT(r.worst, 0.15);
}

TEST(ClosedLoop, QuadrotorPaperConfigTracksACircle) {
  testing::Quadrotor quad;
  NrController controller(testing::quadrotor_paper_config(), quad.vehicle());
  const double w = 2.0 * 3.14159265358979323846 / 13.0;
  const ReferenceFunction circle = [w](double t, double* r, double* rdot) {
    r[0] = 0.6 * std::cos(w * t);
    r[1] = 0.6 * std::sin(w * t);
    r[2] = -0.7;
    r[3] = 0.0;
    if (rdot) {
      rdot[0] = -0.6 * w * std::sin(w * t);
      rdot[1] = 0.6 * w * std::cos(w * t);
      rdot[2] = rdot[3] = 0.0;
    }
  };
  std::vector<double> x(9, 0.0);
  x[0] = 0.6;
  x[2] = -0.7;
  const LoopResult r = run_loop(quad.vehicle(), controller, circle, x, 26.0);
  RecordProperty("late_rms_m", std::to_string(r.late_rms));
  EXPECT_LT(r.late_rms, 0.05);
  EXPECT_LT(r.worst, 0.2);
  EXPECT_GE(r.u_min[0], 0.5 - 1e-9);  // thrust within the barrier's bounds
  EXPECT_LE(r.u_max[0], 27.0 + 1e-9);
}

}  // namespace
}  // namespace nrtrack::nr
