// SPDX-License-Identifier: BSD-3-Clause
// quadrotor_model.hpp — the quadrotor of the paper, written once (docs/models.md#quadrotor-model; paper eq. (23)).
//
// State  x = [px py pz vx vy vz phi theta psi]: NED position and velocity, ZYX Euler angles
//        (psi continuous).
// Input  u = [F p q r]: collective thrust (N, positive up) and body rates (rad/s, FRD).
// Dynamics: p' = v, v' = g e3 - (F/m) R(Theta) e3, Theta' = W(phi, theta) [p q r].
// Thrust and body rates are the commanded setpoints; there is no drag, rotor or attitude-loop
// model, as in the authors' predictor.
//
// f() is a template on the scalar so the same lines give the simulation (double), exact
// Jacobians (Dual<K>) and generated C. Keep it branch-free in S.
#pragma once

#include <nrtrack/dual.hpp>

#include <cmath>

namespace nrtrack::vehicles {

struct QuadrotorParams {
  double mass = 1.5;  // kg: the SITL iris; the Holybro X500 V2 hardware config uses 1.75
  double g = 9.806;   // m/s^2
};

class QuadrotorModel {
 public:
  static constexpr int nx = 9, nu = 4, ny = 4;

  explicit QuadrotorModel(const QuadrotorParams& p = {}) : p_(p), inv_mass_(1.0 / p.mass) {}
  const QuadrotorParams& params() const { return p_; }

  // `force_world` (N, world frame; may be null): an external force such as wind, an acceleration
  // F / m of the body.
  template <class S>
  void f(const S* x, const S* u, S* xdot, const double* force_world = nullptr) const {
    S sphi, cphi, sth, cth, spsi, cpsi;
    sincos(x[6], sphi, cphi);
    sincos(x[7], sth, cth);
    sincos(x[8], spsi, cpsi);
    const S a = u[0] * inv_mass_;  // specific thrust
    xdot[0] = x[3];
    xdot[1] = x[4];
    xdot[2] = x[5];
    xdot[3] = -a * (sphi * spsi + cphi * cpsi * sth);
    xdot[4] = -a * (cphi * spsi * sth - cpsi * sphi);
    xdot[5] = p_.g - a * cphi * cth;
    if (force_world)
      for (int i = 0; i < 3; ++i) xdot[3 + i] += force_world[i] * inv_mass_;
    const S inv_cth = 1.0 / cth;
    const S tth = sth * inv_cth;
    xdot[6] = u[1] + sphi * tth * u[2] + cphi * tth * u[3];
    xdot[7] = cphi * u[2] - sphi * u[3];
    xdot[8] = (sphi * u[2] + cphi * u[3]) * inv_cth;
  }

  // Hovering at position y[0..2], heading y[3], with thrust m g.
  void equilibrium(const double* y, double* x, double* u) const {
    for (int i = 0; i < nx; ++i) x[i] = 0.0;
    x[0] = y[0];
    x[1] = y[1];
    x[2] = y[2];
    x[8] = y[3];
    u[0] = p_.mass * p_.g;
    u[1] = u[2] = u[3] = 0.0;
  }

 private:
  QuadrotorParams p_;
  double inv_mass_;
};

}  // namespace nrtrack::vehicles
