// SPDX-License-Identifier: BSD-3-Clause
// trajectory_checks.hpp — sampling shorthands and the derivative / continuity checks the
// trajectory tests share.
#pragma once

#include <nrtrack/trajectory/trajectory.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace nrtrack::trajectory::testing {

struct Point {
  Vec4 r{}, v{}, a{};
};

inline Point at(const Trajectory& tr, double t) {
  Point p;
  tr.sample(t, p.r.data(), p.v.data(), p.a.data());
  return p;
}

inline double planar_speed(const Vec4& v) { return std::hypot(v[0], v[1]); }
inline double speed3(const Vec4& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// ṙ and r̈ against central differences of r (and of ṙ) at n times spread over (t0, t1).
inline void expect_derivatives_match(const Trajectory& tr, double t0, double t1, int n = 400,
                                     double tol = 1e-6) {
  constexpr double h = 2e-4;
  for (int k = 0; k < n; ++k) {
    const double t = t0 + 2 * h + (t1 - t0 - 4 * h) * (k + 0.5) / n;
    const Point p = at(tr, t), lo = at(tr, t - h), hi = at(tr, t + h);
    for (int i = 0; i < kOutputs; ++i) {
      const double v_fd = (hi.r[i] - lo.r[i]) / (2 * h);
      const double a_fd = (hi.r[i] - 2 * p.r[i] + lo.r[i]) / (h * h);
      const double a_fd_v = (hi.v[i] - lo.v[i]) / (2 * h);
      ASSERT_NEAR(p.v[i], v_fd, tol) << tr.name() << " output " << i << " at t = " << t;
      ASSERT_NEAR(p.a[i], a_fd, 10 * tol) << tr.name() << " output " << i << " at t = " << t;
      ASSERT_NEAR(p.a[i], a_fd_v, tol) << tr.name() << " output " << i << " at t = " << t;
    }
  }
}

// Largest |r(t + dt) − r(t)| over [t0, t1) sampled every dt, per output.
inline double largest_step(const Trajectory& tr, double t0, double t1, double dt) {
  double worst = 0.0;
  Point prev = at(tr, t0);
  for (double t = t0 + dt; t < t1; t += dt) {
    const Point p = at(tr, t);
    for (int i = 0; i < kOutputs; ++i) worst = std::max(worst, std::abs(p.r[i] - prev.r[i]));
    prev = p;
  }
  return worst;
}

}  // namespace nrtrack::trajectory::testing
