// SPDX-License-Identifier: BSD-3-Clause
// polyline_path.cpp — precomputes each leg's start corner and velocity.
#include "polyline_path.hpp"

#include <stdexcept>

namespace nrtrack::trajectory {

PolylinePath::PolylinePath(const std::vector<PlanarPoint>& points, double segment_s, double z)
    : segment_s_(segment_s), inv_segment_s_(1.0 / segment_s), z_(z) {
  if (points.size() < 2 || !(segment_s > 0.0))
    throw std::logic_error("PolylinePath needs two corners and a positive leg time");
  legs_.reserve(points.size() - 1);
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const PlanarPoint& p = points[k];
    const PlanarPoint& q = points[k + 1];
    legs_.push_back({p.x, p.y, (q.x - p.x) / segment_s, (q.y - p.y) / segment_s});
  }
  loop_s_ = segment_s * static_cast<double>(legs_.size());
}

}  // namespace nrtrack::trajectory
