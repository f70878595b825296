// SPDX-License-Identifier: BSD-3-Clause
// blimp_set.cpp — the eight blimp trajectories of the TCST paper (docs/trajectories.md#blimp-set).
//
// Each is a closed form tracked for TT seconds from t = 0 (no ramp, no start hover), then held
// for 3 s: the original appends len(np.arange(TT, TT + SETTLE_TIME + 1, dT)) samples with
// SETTLE_TIME = 2, which is 3 s whatever dT. Circles and helices are centred on (0, 0) with the
// phase of the start pose; lemniscates are centred on the start pose.
//
// Deliberate differences from the original Trajectories.py (also in docs/trajectories.md):
//  * During the hold every derivative is zero. The original zeroed ṙ, r̈ for circle_horz, helix
//    and helix_spin but froze them at their last value for the other five (docs/original-code.md#blimp-quirks),
//    i.e. fed a moving reference rate to a stationary reference.
//  * The phase is atan2(y0, x0) for every start. The original's sign-based formula gave 0 instead
//    of π when y0 == 0 and x0 < 0, which makes the reference jump across the circle.
//  * The hold is at r(TT), so r is continuous; the original held its last sample r(TT − dT).
//  * Kept as in the paper: the yaw reference starts at 0 whatever the start yaw ψ0 (the original
//    never reads ψ0), and the circles impose their radius at once, so a start off the circle
//    makes a step in r.
// Options::speed scales time uniformly (periods, tracking time and spin rate divide by it; the
// 3 s hold does not). The paper flew the blimp at speed 1 only. Options::cushion_s is ignored.
#include "catalogue.hpp"
#include "harmonic_path.hpp"
#include "sample.hpp"

#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

namespace nrtrack::trajectory {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kHoldS = 3.0;
constexpr Vec4 kDefaultStart{0.8, 0.0, -1.3, 0.0};  // the authors' simulator start

class BlimpTrajectory final : public Trajectory {
 public:
  BlimpTrajectory(const char* name, const std::array<Axis, kOutputs>& axes, double tracking_s)
      : name_(name), path_(axes), tracking_s_(tracking_s) {
    Sample s;
    path_.eval(0.0, s);
    first_ = s.r;
    path_.eval(tracking_s_, s);
    last_ = s.r;
  }

  void sample(double t, double* r, double* rdot, double* rddot) const override {
    if (t >= 0.0 && t < tracking_s_) {
      Sample s;
      path_.eval(t, s);
      store(s, r, rdot, rddot);
    } else {
      store_rest(t < 0.0 ? first_ : last_, r, rdot, rddot);
    }
  }
  double duration() const override { return tracking_s_ + kHoldS; }
  bool smooth() const override { return true; }
  double track_begin() const override { return 0.0; }
  double track_end() const override { return tracking_s_; }
  std::string name() const override { return name_; }

 private:
  const char* name_;
  HarmonicPath path_;
  double tracking_s_;
  Vec4 first_{};
  Vec4 last_{};
};

struct Setup {
  double x0, y0, z0;
  double speed;
  double omega(double period_s) const { return kTwoPi * speed / period_s; }
  double seconds(double s) const { return s / speed; }
};

Setup setup(const Options& o) {
  const Vec4 p = o.start.value_or(kDefaultStart);
  return {p[0], p[1], p[2], o.speed};
}

std::unique_ptr<Trajectory> make_blimp(const char* name, const std::array<Axis, kOutputs>& axes,
                                       double tracking_s) {
  return std::make_unique<BlimpTrajectory>(name, axes, tracking_s);
}

// Circle A: x = 0.8 cos(ωt + a), y = 0.8 sin(ωt + a), z = −1.3, ψ = 0; P = TT = 50 s.
std::unique_ptr<Trajectory> circle_horz(const Options& o) {
  const Setup s = setup(o);
  const double w = s.omega(50.0);
  const double a = std::atan2(s.y0, s.x0);
  return make_blimp("circle_horz", {cosine(0.8, w, a), sine(0.8, w, a), constant(-1.3), constant(0.0)},
                    s.seconds(50.0));
}

// Circle B: x = 0.6 cos(ωt + a), y = y0, z = −1.0 + 0.6 sin(ωt + a), ψ = 0;
// a = atan2(z0 + 1.0, x0); P = 35 s, TT = 45 s.
std::unique_ptr<Trajectory> circle_vert(const Options& o) {
  const Setup s = setup(o);
  const double w = s.omega(35.0);
  const double a = std::atan2(s.z0 + 1.0, s.x0);
  return make_blimp("circle_vert",
                    {cosine(0.6, w, a), constant(s.y0), sine(0.6, w, a, -1.0), constant(0.0)},
                    s.seconds(45.0));
}

// Lemniscate A: x = x0 + 0.6 sin(2ωt), y = y0 + 0.6 sin(ωt), z = −1.1 (fixed), ψ = 0; P = TT = 60 s.
std::unique_ptr<Trajectory> fig8_horz(const Options& o) {
  const Setup s = setup(o);
  const double w = s.omega(60.0);
  return make_blimp("fig8_horz",
                    {sine(0.6, 2.0 * w, 0.0, s.x0), sine(0.6, w, 0.0, s.y0), constant(-1.1), constant(0.0)},
                    s.seconds(60.0));
}

// Lemniscate B: x = x0 + 0.6 sin(ωt), y = y0, z = z0 + 0.6 sin(2ωt), ψ = 0; P = TT = 60 s.
std::unique_ptr<Trajectory> fig8_vert_short(const Options& o) {
  const Setup s = setup(o);
  const double w = s.omega(60.0);
  return make_blimp("fig8_vert_short",
                    {sine(0.6, w, 0.0, s.x0), constant(s.y0), sine(0.6, 2.0 * w, 0.0, s.z0), constant(0.0)},
                    s.seconds(60.0));
}

// Lemniscate C: x = x0 + 0.4 sin(2ωt), y = y0, z = z0 + 0.4 sin(ωt), ψ = 0; P = TT = 60 s.
std::unique_ptr<Trajectory> fig8_vert_tall(const Options& o) {
  const Setup s = setup(o);
  const double w = s.omega(60.0);
  return make_blimp("fig8_vert_tall",
                    {sine(0.4, 2.0 * w, 0.0, s.x0), constant(s.y0), sine(0.4, w, 0.0, s.z0), constant(0.0)},
                    s.seconds(60.0));
}

// Helix A: x = 0.5 cos(ωt + a), y = 0.5 sin(ωt + a), z = z0 + 0.4 sin(ωt), ψ = 0; P = TT = 60 s.
// Helix B adds ψ = 2π·3·t/60 (three turns).
std::unique_ptr<Trajectory> helix_with_spin(const char* name, const Options& o, double turns) {
  const Setup s = setup(o);
  const double w = s.omega(60.0);
  const double a = std::atan2(s.y0, s.x0);
  return make_blimp(name,
                    {cosine(0.5, w, a), sine(0.5, w, a), sine(0.4, w, 0.0, s.z0), ramp(turns * w)},
                    s.seconds(60.0));
}
std::unique_ptr<Trajectory> helix(const Options& o) { return helix_with_spin("helix", o, 0.0); }
std::unique_ptr<Trajectory> helix_spin(const Options& o) { return helix_with_spin("helix_spin", o, 3.0); }

// Circle C: Circle A's shape with P = TT = 45 s, plus ψ = 2π·3·t/45 (three turns, 0.4189 rad/s).
std::unique_ptr<Trajectory> circle_horz_spin(const Options& o) {
  const Setup s = setup(o);
  const double w = s.omega(45.0);
  const double a = std::atan2(s.y0, s.x0);
  return make_blimp("circle_horz_spin",
                    {cosine(0.8, w, a), sine(0.8, w, a), constant(-1.3), ramp(3.0 * w)},
                    s.seconds(45.0));
}

constexpr Entry kEntries[] = {
    {"circle_horz", "Circle A (Horizontal Circle): r 0.8 m about (0, 0) at z -1.3 m, period 50 s, 50 s + 3 s hold",
     circle_horz},
    {"circle_vert", "Circle B (Vertical Circle): r 0.6 m in x-z about z -1.0 m, period 35 s, 45 s + 3 s hold",
     circle_vert},
    {"fig8_horz", "Lemniscate A (Horizontal Lemniscate): 0.6 m figure-8 in x-y from the start at z -1.1 m, 60 s + 3 s hold",
     fig8_horz},
    {"fig8_vert_short", "Lemniscate B (Vertical Short Lemniscate): 0.6 m figure-8 in x-z from the start, 60 s + 3 s hold",
     fig8_vert_short},
    {"fig8_vert_tall", "Lemniscate C (Vertical Tall Lemniscate): 0.4 m figure-8 in x-z from the start, 60 s + 3 s hold",
     fig8_vert_tall},
    {"helix", "Helix A (Regular Helix): r 0.5 m about (0, 0), z +-0.4 m about the start, 60 s + 3 s hold", helix},
    {"helix_spin", "Helix B (Yawing Helix): Helix A with 3 yaw turns, 60 s + 3 s hold", helix_spin},
    {"circle_horz_spin", "Circle C (Yawing Horizontal Circle): r 0.8 m at z -1.3 m with 3 yaw turns, 45 s + 3 s hold",
     circle_horz_spin},
};

}  // namespace

std::span<const Entry> blimp_entries() { return kEntries; }

}  // namespace nrtrack::trajectory
