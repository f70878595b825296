// SPDX-License-Identifier: BSD-3-Clause
// harmonic_path.hpp — the closed form shared by every smooth built-in trajectory.
//
// Each output is q(t) = c + A·sin(ωt + φ) + B·cos(ωt + φ) + ν·t: circles, lemniscates and helices
// are one or two sinusoids per axis, spins are the ν·t ramp. The derivatives are written out:
//   q̇ = Aω·cos θ − Bω·sin θ + ν,   q̈ = −Aω²·sin θ − Bω²·cos θ,   θ = ωt + φ.
// Aω, Bω, Aω², Bω² are folded at construction so eval() is two multiplies per term.
#pragma once

#include "sample.hpp"

#include <array>
#include <cmath>

namespace nrtrack::trajectory {

struct Axis {
  double centre = 0.0;
  double sin_amp = 0.0;
  double cos_amp = 0.0;
  double omega = 0.0;
  double phase = 0.0;
  double rate = 0.0;
};

// Axis builders, read like the formulas: sine(0.6, 2ω) is 0.6·sin(2ωt).
constexpr Axis constant(double c) { return {.centre = c}; }
constexpr Axis sine(double amp, double omega, double phase = 0.0, double centre = 0.0) {
  return {.centre = centre, .sin_amp = amp, .omega = omega, .phase = phase};
}
constexpr Axis cosine(double amp, double omega, double phase = 0.0, double centre = 0.0) {
  return {.centre = centre, .cos_amp = amp, .omega = omega, .phase = phase};
}
// c + ν·t; a yaw spin of one turn per `period` is ramp(2π / period).
constexpr Axis ramp(double rate, double centre = 0.0) { return {.centre = centre, .rate = rate}; }

class HarmonicPath {
 public:
  static constexpr bool kSmooth = true;

  explicit HarmonicPath(const std::array<Axis, kOutputs>& axes) {
    for (int i = 0; i < kOutputs; ++i) {
      const Axis& a = axes[i];
      Term& k = terms_[i];
      k.centre = a.centre;
      k.rate = a.rate;
      k.omega = a.omega;
      k.phase = a.phase;
      k.oscillates = (a.sin_amp != 0.0 || a.cos_amp != 0.0) && a.omega != 0.0;
      k.s0 = a.sin_amp;
      k.c0 = a.cos_amp;
      k.s1 = a.sin_amp * a.omega;
      k.c1 = a.cos_amp * a.omega;
      k.s2 = -a.sin_amp * a.omega * a.omega;
      k.c2 = -a.cos_amp * a.omega * a.omega;
      // A constant sinusoid (ω = 0) is just an offset.
      if (!k.oscillates) k.centre += a.sin_amp * std::sin(a.phase) + a.cos_amp * std::cos(a.phase);
    }
  }

  void eval(double t, Sample& out) const {
    for (int i = 0; i < kOutputs; ++i) {
      const Term& k = terms_[i];
      double q = k.centre + k.rate * t;
      double qd = k.rate;
      double qdd = 0.0;
      if (k.oscillates) {
        const double th = k.omega * t + k.phase;
        const double s = std::sin(th);
        const double c = std::cos(th);
        q += k.s0 * s + k.c0 * c;
        qd += k.s1 * c - k.c1 * s;
        qdd = k.s2 * s + k.c2 * c;
      }
      out.r[i] = q;
      out.v[i] = qd;
      out.a[i] = qdd;
    }
  }

 private:
  struct Term {
    double centre, rate, omega, phase;
    double s0, c0, s1, c1, s2, c2;
    bool oscillates;
  };
  std::array<Term, kOutputs> terms_{};
};

}  // namespace nrtrack::trajectory
