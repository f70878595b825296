// SPDX-License-Identifier: BSD-3-Clause
// paper_trajectories.hpp — the paper's eight blimp references (docs/trajectories.md#blimp-set) written
// inline for the fbl tests, until libs/trajectory is linked here. Each coordinate is
// offset + amplitude sin(w t + phase); yaw is a constant rate. After the tracked segment the
// pose holds for 3 s with zero derivatives.
#pragma once

#include <nrtrack/abi.h>

#include <array>
#include <string>
#include <vector>

namespace nrtrack::fbl::testing {

struct Harmonic {
  double offset = 0.0, amplitude = 0.0, omega = 0.0, phase = 0.0;
};

class PaperTrajectory {
 public:
  // `name` is one of names(); the start pose (x0, y0, z0) anchors it as in the original code.
  PaperTrajectory(const std::string& name, const std::array<double, 3>& start);
  static std::vector<std::string> names();

  void sample(double t, double* r, double* rdot, double* rddot) const;
  double duration() const { return tracking_s_ + kHoldS; }
  const std::string& name() const { return name_; }
  nrtrack_reference as_reference() const;

  static constexpr double kHoldS = 3.0;

 private:
  std::string name_;
  double tracking_s_ = 0.0;
  std::array<Harmonic, 3> position_{};
  double yaw_rate_ = 0.0;
};

}  // namespace nrtrack::fbl::testing
