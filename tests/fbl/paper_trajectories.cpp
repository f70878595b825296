// SPDX-License-Identifier: BSD-3-Clause
// paper_trajectories.cpp — closed forms of docs/trajectories.md#blimp-set (periods, radii, centres, phases).
#include "paper_trajectories.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nrtrack::fbl::testing {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kQuarter = 0.5 * M_PI;  // cos(a) = sin(a + pi/2)

Harmonic constant(double c) { return {c, 0.0, 0.0, 0.0}; }

}  // namespace

std::vector<std::string> PaperTrajectory::names() {
  return {"circle_horz",     "circle_vert",      "fig8_horz", "fig8_vert_short",
          "fig8_vert_tall",  "circle_horz_spin", "helix",     "helix_spin"};
}

PaperTrajectory::PaperTrajectory(const std::string& name, const std::array<double, 3>& s)
    : name_(name) {
  const double x0 = s[0], y0 = s[1], z0 = s[2];
  auto circle = [&](double radius, double period, double z) {
    const double w = kTwoPi / period, a = std::atan2(y0, x0);
    position_ = {Harmonic{0.0, radius, w, a + kQuarter}, Harmonic{0.0, radius, w, a},
                 constant(z)};
  };
  if (name == "circle_horz") {
    tracking_s_ = 50.0;
    circle(0.8, 50.0, -1.3);
  } else if (name == "circle_vert") {
    tracking_s_ = 45.0;
    const double w = kTwoPi / 35.0, a = std::atan2(z0 + 1.0, x0);
    position_ = {Harmonic{0.0, 0.6, w, a + kQuarter}, constant(y0), Harmonic{-1.0, 0.6, w, a}};
  } else if (name == "fig8_horz") {
    tracking_s_ = 60.0;
    const double w = kTwoPi / 60.0;
    position_ = {Harmonic{x0, 0.6, 2 * w, 0.0}, Harmonic{y0, 0.6, w, 0.0}, constant(-1.1)};
  } else if (name == "fig8_vert_short") {
    tracking_s_ = 60.0;
    const double w = kTwoPi / 60.0;
    position_ = {Harmonic{x0, 0.6, w, 0.0}, constant(y0), Harmonic{z0, 0.6, 2 * w, 0.0}};
  } else if (name == "fig8_vert_tall") {
    tracking_s_ = 60.0;
    const double w = kTwoPi / 60.0;
    position_ = {Harmonic{x0, 0.4, 2 * w, 0.0}, constant(y0), Harmonic{z0, 0.4, w, 0.0}};
  } else if (name == "circle_horz_spin") {
    tracking_s_ = 45.0;
    circle(0.8, 45.0, -1.3);
    yaw_rate_ = kTwoPi * 3.0 / 45.0;
  } else if (name == "helix" || name == "helix_spin") {
    tracking_s_ = 60.0;
    const double w = kTwoPi / 60.0, a = std::atan2(y0, x0);
    position_ = {Harmonic{0.0, 0.5, w, a + kQuarter}, Harmonic{0.0, 0.5, w, a},
                 Harmonic{z0, 0.4, w, 0.0}};
    if (name == "helix_spin") yaw_rate_ = kTwoPi * 3.0 / 60.0;
  } else {
    throw std::invalid_argument("unknown paper trajectory '" + name + "'");
  }
}

void PaperTrajectory::sample(double t, double* r, double* rdot, double* rddot) const {
  const bool holding = t > tracking_s_;
  const double tc = std::clamp(t, 0.0, tracking_s_);
  for (int i = 0; i < 3; ++i) {
    const Harmonic& h = position_[i];
    const double arg = h.omega * tc + h.phase;
    r[i] = h.offset + h.amplitude * std::sin(arg);
    const double v = holding ? 0.0 : h.amplitude * h.omega * std::cos(arg);
    const double a = holding ? 0.0 : -h.amplitude * h.omega * h.omega * std::sin(arg);
    if (rdot) rdot[i] = v;
    if (rddot) rddot[i] = a;
  }
  r[3] = yaw_rate_ * tc;
  if (rdot) rdot[3] = holding ? 0.0 : yaw_rate_;
  if (rddot) rddot[3] = 0.0;
}

nrtrack_reference PaperTrajectory::as_reference() const {
  auto sample_fn = [](void* ctx, double t, double* r, double* rdot, double* rddot) {
    static_cast<const PaperTrajectory*>(ctx)->sample(t, r, rdot, rddot);
    return 0;
  };
  return {const_cast<PaperTrajectory*>(this), 4, sample_fn};
}

}  // namespace nrtrack::fbl::testing
