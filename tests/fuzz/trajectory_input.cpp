// SPDX-License-Identifier: BSD-3-Clause
// trajectory_input.cpp — a user trajectory file (`simulate --trajectory FILE`), read both as YAML
// waypoints and as CSV samples, then sampled across and beyond its span.
#include "inputs.hpp"

#include <nrtrack/trajectory/trajectory.hpp>

#include <array>
#include <cmath>
#include <limits>

namespace nrtrack::fuzz {

namespace {

using trajectory::Vec4;

struct Sample {
  Vec4 r, rdot, rddot;
};

Sample sample(const trajectory::Trajectory& tr, double t) {
  Sample s;
  tr.sample(t, s.r.data(), s.rdot.data(), s.rddot.data());
  return s;
}

// docs/trajectories.md: outside [first time, last time] the end values hold with zero
// derivatives, and the holds join the track (r is continuous at both ends).
void check_holds(const trajectory::Trajectory& tr) {
  const double begin = tr.track_begin(), end = tr.duration();
  if (!(begin >= 0 && begin < end))
    throw InvariantBroken("track from " + std::to_string(begin) + " s to " + std::to_string(end) + " s");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const Sample first = sample(tr, begin), last = sample(tr, end);
  for (double t : {std::nextafter(begin, -kInf), -kInf, std::nextafter(end, kInf), kInf}) {
    const Sample s = sample(tr, t);
    const Vec4& hold = t < begin ? first.r : last.r;
    if (s.r != hold || s.rdot != Vec4{} || s.rddot != Vec4{})
      throw InvariantBroken("the hold at t = " + std::to_string(t) + " s is not the end value at rest");
  }
  // Inside: every piece is reached (the sanitizers watch the indexing).
  constexpr int kPoints = 64;
  for (int k = 0; k <= kPoints; ++k) (void)sample(tr, begin + (end - begin) * k / kPoints);
}

}  // namespace

void trajectory_input(Bytes input) {
  const std::string text(as_text(input));
  for (const char* path : {"fuzz.yaml", "fuzz.csv"}) {
    try {
      check_holds(*trajectory::parse_file(path, text));
    } catch (const trajectory::TrajectoryError&) {
    }
  }
}

}  // namespace nrtrack::fuzz
