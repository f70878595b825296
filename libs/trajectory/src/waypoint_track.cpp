// SPDX-License-Identifier: BSD-3-Clause
// waypoint_track.cpp — the user trajectory: waypoints joined by linear or cubic pieces.
//
// linear: straight lines between waypoints; ṙ is exact between them, r̈ = 0; smooth() false.
// cubic:  a clamped C² cubic spline per output, with zero velocity at the first and last
//         waypoint. It passes through every waypoint, ṙ and r̈ are continuous inside, and ṙ
//         meets the zero-velocity hold before and after the track, so NMPC and FBL get usable
//         derivatives. (A natural spline would leave a velocity step at both ends; Catmull-Rom
//         would leave r̈ steps at every waypoint.)
// Before the first waypoint and after the last the end values hold with zero derivatives.
#include "sample.hpp"
#include "user_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace nrtrack::trajectory {
namespace {

// One piece on [t_k, t_{k+1}]: q(s) = c0 + c1 s + c2 s² + c3 s³, s = t − t_k, per output.
struct Piece {
  Vec4 c0, c1, c2, c3;

  Sample at(double s) const {
    Sample out;
    for (int j = 0; j < kOutputs; ++j) {
      out.r[j] = c0[j] + s * (c1[j] + s * (c2[j] + s * c3[j]));
      out.v[j] = c1[j] + s * (2.0 * c2[j] + 3.0 * s * c3[j]);
      out.a[j] = 2.0 * c2[j] + 6.0 * s * c3[j];
    }
    return out;
  }
};

bool all_finite(const Vec4& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// Slopes of the clamped cubic spline through (t_i, y_i) with zero end slopes: the C² conditions
// m_{i−1}/h_{i−1} + 2(1/h_{i−1} + 1/h_i) m_i + m_{i+1}/h_i = 3(Δ_{i−1}/h_{i−1} + Δ_i/h_i),
// solved by the Thomas algorithm (the system is strictly diagonally dominant).
std::vector<double> clamped_slopes(const std::vector<double>& t, const std::vector<double>& y) {
  const std::size_t n = t.size();
  std::vector<double> m(n, 0.0);
  if (n < 3) return m;
  std::vector<double> diag(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    const double d0 = (y[i] - y[i - 1]) / h0, d1 = (y[i + 1] - y[i]) / h1;
    diag[i] = 2.0 * (1.0 / h0 + 1.0 / h1);
    rhs[i] = 3.0 * (d0 / h0 + d1 / h1);
    if (i > 1) {  // eliminate the sub-diagonal 1/h0 against row i − 1 (super-diagonal 1/h0 too)
      const double w = (1.0 / h0) / diag[i - 1];
      diag[i] -= w * (1.0 / h0);
      rhs[i] -= w * rhs[i - 1];
    }
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    const double sup = (i + 2 < n) ? 1.0 / (t[i + 1] - t[i]) : 0.0;
    m[i] = (rhs[i] - sup * m[i + 1]) / diag[i];
  }
  return m;
}

class WaypointTrack final : public Trajectory {
 public:
  WaypointTrack(std::string name, const std::vector<Waypoint>& points, Interpolation how)
      : name_(std::move(name)), smooth_(how == Interpolation::cubic) {
    const std::size_t n = points.size();
    times_.reserve(n);
    for (const Waypoint& w : points) times_.push_back(w.t);
    first_ = points.front().p;
    last_ = points.back().p;

    pieces_.assign(n - 1, Piece{});
    std::vector<double> y(n);
    for (int j = 0; j < kOutputs; ++j) {
      for (std::size_t i = 0; i < n; ++i) y[i] = points[i].p[j];
      const std::vector<double> m = smooth_ ? clamped_slopes(times_, y) : std::vector<double>(n, 0.0);
      for (std::size_t k = 0; k + 1 < n; ++k) {
        const double h = times_[k + 1] - times_[k];
        const double slope = (y[k + 1] - y[k]) / h;
        Piece& p = pieces_[k];
        p.c0[j] = y[k];
        if (smooth_) {  // cubic Hermite with end slopes m_k, m_{k+1}
          p.c1[j] = m[k];
          p.c2[j] = (3.0 * slope - 2.0 * m[k] - m[k + 1]) / h;
          p.c3[j] = (m[k] + m[k + 1] - 2.0 * slope) / (h * h);
        } else {
          p.c1[j] = slope;
        }
      }
    }
  }

  void sample(double t, double* r, double* rdot, double* rddot) const override {
    if (!(t >= times_.front())) return store_rest(first_, r, rdot, rddot);
    if (t >= times_.back()) return store_rest(last_, r, rdot, rddot);
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) -
                                                   times_.begin()) - 1;
    store(pieces_[k].at(t - times_[k]), r, rdot, rddot);
  }
  double duration() const override { return times_.back(); }
  bool smooth() const override { return smooth_; }
  double track_begin() const override { return times_.front(); }
  double track_end() const override { return times_.back(); }
  std::string name() const override { return name_; }

  // Index of the first piece with a non-finite coefficient, or non-finite values at its end
  // (where |s| is largest); pieces_.size() when every piece is finite.
  std::size_t first_non_finite_piece() const {
    for (std::size_t k = 0; k < pieces_.size(); ++k) {
      const Piece& p = pieces_[k];
      const Sample end = p.at(times_[k + 1] - times_[k]);
      for (const Vec4* v : {&p.c0, &p.c1, &p.c2, &p.c3, &end.r, &end.v, &end.a})
        if (!all_finite(*v)) return k;
    }
    return pieces_.size();
  }

 private:
  std::string name_;
  bool smooth_;
  std::vector<double> times_;
  std::vector<Piece> pieces_;
  Vec4 first_{}, last_{};
};

}  // namespace

std::unique_ptr<Trajectory> make_waypoint_track(const std::string& path, const char* unit, std::string name,
                                                const std::vector<Waypoint>& points, Interpolation how) {
  auto track = std::make_unique<WaypointTrack>(std::move(name), points, how);
  if (const std::size_t k = track->first_non_finite_piece(); k + 1 < points.size())
    fail(path, points[k + 1].line,
         point_prefix(unit, k + 1) + "the path from the previous point (line " + std::to_string(points[k].line) +
             ") is not finite in double precision: times " + number_text(points[k + 1].t - points[k].t) +
             " s apart, or values too large");
  return track;
}

}  // namespace nrtrack::trajectory
