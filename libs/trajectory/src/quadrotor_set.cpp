// SPDX-License-Identifier: BSD-3-Clause
// quadrotor_set.cpp — the ten quadrotor trajectories of the TCST paper (docs/trajectories.md#quadrotor-set).
//
// Timeline: hover at (0, 0, −0.6, ψ 0) for the cushion (default 8 s, TCST-NR), the trajectory for
// 30 s at phase τ = t − cushion, then hover for the cushion again. The controller adds its own
// lookahead by sampling r(t + T). The hover → trajectory and trajectory → hover switches are real
// steps in r (the hover point is not on the paths), as in the original.
//
// Choices where the public TCST-NR code and the DATA hardware logs (which the paper's numbers
// come from) disagree; see docs/trajectories.md:
//  * Yaw spin period 15 s (DATA logs, TCST-MPC) rather than the TCST-NR code's 20 s.
//  * Options::speed scales time uniformly: every period divides by it (xy 13 s, helix z 13 s,
//    spin 15 s, sawtooth/triangle legs), so r_2x(τ) = r_1x(2τ). The logs are mixed (NR HELIX_2x
//    kept a 13 s z period, the "circonly" runs kept a 1x spin); uniform scaling is the only rule
//    that makes "2x" one well-defined trajectory. The flight stays 30 s.
//  * fig8_horz at z −0.8 (code, NR 2x and MPC logs; the NR 1x log had −0.7); triangle at −0.7 (NR).
//  * The triangle has no proximity gate: the original held the first corner until the vehicle
//    came within 0.1 m, which makes r depend on the state. Here r is a function of t only.
// Options::start is refused (catalogue.cpp): the quadrotor paths are fixed in space.
#include "catalogue.hpp"
#include "harmonic_path.hpp"
#include "polyline_path.hpp"
#include "sample.hpp"

#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace nrtrack::trajectory {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kPeriodS = 13.0;      // circles, lemniscates, helix xy and z
constexpr double kSpinPeriodS = 15.0;  // one yaw turn
constexpr double kFlightS = 30.0;
constexpr double kCushionS = 8.0;  // TCST-NR; the MPC used 5 s
constexpr Vec4 kHover{0.0, 0.0, -0.6, 0.0};

template <class Path>
class CushionedTrajectory final : public Trajectory {
 public:
  CushionedTrajectory(const char* name, Path path, double cushion_s)
      : name_(name), path_(std::move(path)), cushion_s_(cushion_s), begin_(cushion_s),
        end_(cushion_s + kFlightS) {
    // The final hover faces the paper's heading 0, counted in whole turns from where a yawing
    // path ended, so the continuous yaw does not jump back by 4 pi (same heading, no unwinding).
    Sample s;
    path_.eval(kFlightS, s);
    end_hover_ = kHover;
    end_hover_[3] = kTwoPi * std::round(s.r[3] / kTwoPi);
  }

  void sample(double t, double* r, double* rdot, double* rddot) const override {
    if (t > begin_ && t < end_) {
      Sample s;
      path_.eval(t - begin_, s);
      store(s, r, rdot, rddot);
    } else {
      store_rest(t <= begin_ ? kHover : end_hover_, r, rdot, rddot);
    }
  }
  double duration() const override { return end_ + cushion_s_; }
  bool smooth() const override { return Path::kSmooth; }
  double track_begin() const override { return begin_; }
  double track_end() const override { return end_; }
  std::string name() const override { return name_; }

 private:
  const char* name_;
  Path path_;
  double cushion_s_, begin_, end_;
  Vec4 end_hover_;
};

double cushion(const Options& o) { return o.cushion_s.value_or(kCushionS); }
double omega(const Options& o) { return kTwoPi * o.speed / kPeriodS; }
double spin_rate(const Options& o) { return kTwoPi * o.speed / kSpinPeriodS; }

std::unique_ptr<Trajectory> harmonic(const char* name, const Options& o,
                                     const std::array<Axis, kOutputs>& axes) {
  return std::make_unique<CushionedTrajectory<HarmonicPath>>(name, HarmonicPath(axes), cushion(o));
}

// Circle A: (0.6 cos ωτ, 0.6 sin ωτ, −0.7, 0).
std::unique_ptr<Trajectory> circle_horz(const Options& o) {
  const double w = omega(o);
  return harmonic("circle_horz", o, {cosine(0.6, w), sine(0.6, w), constant(-0.7), constant(0.0)});
}

// Circle B: (0.35 cos ωτ, 0, −(0.75 + 0.35 sin ωτ), 0).
std::unique_ptr<Trajectory> circle_vert(const Options& o) {
  const double w = omega(o);
  return harmonic("circle_vert", o, {cosine(0.35, w), constant(0.0), sine(-0.35, w, 0.0, -0.75), constant(0.0)});
}

// Lemniscate A: (0.35 sin 2ωτ, 0.35 sin ωτ, −0.8, 0).
std::unique_ptr<Trajectory> fig8_horz(const Options& o) {
  const double w = omega(o);
  return harmonic("fig8_horz", o, {sine(0.35, 2.0 * w), sine(0.35, w), constant(-0.8), constant(0.0)});
}

// Lemniscate B: (0, 0.35 sin ωτ, −(0.8 + 0.35 sin 2ωτ), 0).
std::unique_ptr<Trajectory> fig8_vert_short(const Options& o) {
  const double w = omega(o);
  return harmonic("fig8_vert_short", o,
                  {constant(0.0), sine(0.35, w), sine(-0.35, 2.0 * w, 0.0, -0.8), constant(0.0)});
}

// Lemniscate C: (0, 0.35 sin 2ωτ, −(0.8 + 0.35 sin ωτ), 0).
std::unique_ptr<Trajectory> fig8_vert_tall(const Options& o) {
  const double w = omega(o);
  return harmonic("fig8_vert_tall", o,
                  {constant(0.0), sine(0.35, 2.0 * w), sine(-0.35, w, 0.0, -0.8), constant(0.0)});
}

// Helix A: (0.6 cos ωτ, 0.6 sin ωτ, −(0.8 + 0.3 sin ω_z τ), 0) with ω_z = ω.
std::unique_ptr<Trajectory> helix(const Options& o) {
  const double w = omega(o);
  return harmonic("helix", o, {cosine(0.6, w), sine(0.6, w), sine(-0.3, w, 0.0, -0.8), constant(0.0)});
}

// Helix B: Helix A with ψ = 2π τ / 15 s.
std::unique_ptr<Trajectory> helix_spin(const Options& o) {
  const double w = omega(o);
  return harmonic("helix_spin", o, {cosine(0.6, w), sine(0.6, w), sine(-0.3, w, 0.0, -0.8), ramp(spin_rate(o))});
}

// Circle C: Circle A with ψ = 2π τ / 15 s.
std::unique_ptr<Trajectory> circle_horz_spin(const Options& o) {
  const double w = omega(o);
  return harmonic("circle_horz_spin", o, {cosine(0.6, w), sine(0.6, w), constant(-0.7), ramp(spin_rate(o))});
}

// Sawtooth: 12 corners, 11 legs of 30/(11·speed) s, z −0.7, ψ 0, repeated.
std::unique_ptr<Trajectory> sawtooth(const Options& o) {
  const std::vector<PlanarPoint> corners = {
      {0.0, 0.0},  {0.0, 0.4},   {0.4, -0.4},  {0.4, 0.4},   {0.4, -0.4}, {0.0, 0.4},
      {0.0, -0.4}, {-0.4, 0.4},  {-0.4, -0.4}, {-0.4, 0.4},  {0.0, -0.4}, {0.0, 0.0}};
  const double leg_s = kFlightS / (11.0 * o.speed);
  return std::make_unique<CushionedTrajectory<PolylinePath>>("sawtooth", PolylinePath(corners, leg_s, -0.7),
                                                             cushion(o));
}

// Triangle: equilateral, side 0.6 m, corners (0, h/2), (0.3, −h/2), (−0.3, −h/2) with
// h = 0.6·√3/2; legs of 30/(3·speed) s, z −0.7, ψ 0, repeated; no proximity gate.
std::unique_ptr<Trajectory> triangle(const Options& o) {
  const double h = 0.6 * std::sqrt(3.0) / 2.0;
  const std::vector<PlanarPoint> corners = {{0.0, h / 2.0}, {0.3, -h / 2.0}, {-0.3, -h / 2.0}, {0.0, h / 2.0}};
  const double leg_s = kFlightS / (3.0 * o.speed);
  return std::make_unique<CushionedTrajectory<PolylinePath>>("triangle", PolylinePath(corners, leg_s, -0.7),
                                                             cushion(o));
}

constexpr Entry kEntries[] = {
    {"circle_horz", "Circle A (Horizontal Circle): r 0.6 m at z -0.7 m, period 13 s", circle_horz},
    {"circle_vert", "Circle B (Vertical Circle): r 0.35 m in x-z about z -0.75 m, period 13 s", circle_vert},
    {"fig8_horz", "Lemniscate A (Horizontal Lemniscate): 0.35 m figure-8 in x-y at z -0.8 m, period 13 s",
     fig8_horz},
    {"fig8_vert_short", "Lemniscate B (Vertical Short Lemniscate): 0.35 m figure-8 in y-z about z -0.8 m, period 13 s",
     fig8_vert_short},
    {"fig8_vert_tall", "Lemniscate C (Vertical Tall Lemniscate): 0.35 m figure-8 in y-z about z -0.8 m, period 13 s",
     fig8_vert_tall},
    {"helix", "Helix A (Regular Helix): r 0.6 m, z -0.8 +- 0.3 m, period 13 s", helix},
    {"helix_spin", "Helix B (Yawing Helix): Helix A with one yaw turn per 15 s", helix_spin},
    {"circle_horz_spin", "Circle C (Yawing Horizontal Circle): Circle A with one yaw turn per 15 s",
     circle_horz_spin},
    {"sawtooth", "Sawtooth: 11 straight legs over a 0.8 m square at z -0.7 m, 30 s per pass", sawtooth},
    {"triangle", "Triangle: equilateral, side 0.6 m at z -0.7 m, 10 s per side", triangle},
};

}  // namespace

std::span<const Entry> quadrotor_entries() { return kEntries; }

}  // namespace nrtrack::trajectory
