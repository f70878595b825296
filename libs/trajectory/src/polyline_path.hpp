// SPDX-License-Identifier: BSD-3-Clause
// polyline_path.hpp — a closed horizontal polygon flown at constant speed per leg, repeated.
//
// Vertex k is reached at τ = k·T_seg (mod the loop time n·T_seg). Between corners ṙ is the leg's
// exact velocity; r̈ is zero (the corners are velocity steps), so smooth() is false.
#pragma once

#include "sample.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace nrtrack::trajectory {

struct PlanarPoint {
  double x, y;
};

class PolylinePath {
 public:
  static constexpr bool kSmooth = false;

  // `points` are the corners in flight order, the last equal to the first for a closed loop;
  // there are points.size() − 1 legs of `segment_s` seconds each, at height z and yaw 0.
  PolylinePath(const std::vector<PlanarPoint>& points, double segment_s, double z);

  void eval(double tau, Sample& out) const {
    const double u = tau - loop_s_ * std::floor(tau / loop_s_);  // [0, loop_s_]
    const std::size_t k = std::min(static_cast<std::size_t>(u * inv_segment_s_), legs_.size() - 1);
    const Leg& leg = legs_[k];
    const double s = u - static_cast<double>(k) * segment_s_;
    out.r = {leg.x + leg.vx * s, leg.y + leg.vy * s, z_, 0.0};
    out.v = {leg.vx, leg.vy, 0.0, 0.0};
    out.a = {};
  }

 private:
  struct Leg {
    double x, y, vx, vy;  // start corner and constant velocity
  };
  std::vector<Leg> legs_;
  double segment_s_;
  double inv_segment_s_;
  double loop_s_;
  double z_;
};

}  // namespace nrtrack::trajectory
