// SPDX-License-Identifier: BSD-3-Clause
// test_reference.hpp — a reference r(t) for the controller given by a C++ callable, so the tests
// do not depend on the trajectory library.
#pragma once

#include <nrtrack/abi.h>

#include <cmath>
#include <functional>

namespace nrtrack::nr::testing {

// fill(t, r, rdot): r and rdot have ny entries; rdot may be null.
using ReferenceFunction = std::function<void(double t, double* r, double* rdot)>;

class TestReference {
 public:
  TestReference(int ny, ReferenceFunction fill) : fill_(std::move(fill)) {
    c_ = {this, ny, &TestReference::sample};
  }
  TestReference(const TestReference&) = delete;
  TestReference& operator=(const TestReference&) = delete;
  const nrtrack_reference& c() const { return c_; }
  double last_time() const { return last_t_; }

 private:
  static int sample(void* ctx, double t, double* r, double* rdot, double* rddot) {
    auto* self = static_cast<TestReference*>(ctx);
    self->last_t_ = t;
    self->fill_(t, r, rdot);
    if (rddot)
      for (int i = 0; i < self->c_.ny; ++i) rddot[i] = 0.0;
    return 0;
  }
  ReferenceFunction fill_;
  nrtrack_reference c_{};
  double last_t_ = 0.0;
};

// The blimp's Circle A (docs/trajectories.md#blimp-set): radius 0.8 m about the origin, period 50 s, z -1.3 m,
// yaw 0, phase from the start position (x0, y0).
inline ReferenceFunction circle_horz(double x0, double y0) {
  return [x0, y0](double t, double* r, double* rdot) {
    const double w = 2.0 * 3.14159265358979323846 / 50.0;
    const double a = std::atan2(y0, x0);
    r[0] = 0.8 * std::cos(w * t + a);
    r[1] = 0.8 * std::sin(w * t + a);
    r[2] = -1.3;
    r[3] = 0.0;
    if (rdot) {
      rdot[0] = -0.8 * w * std::sin(w * t + a);
      rdot[1] = 0.8 * w * std::cos(w * t + a);
      rdot[2] = 0.0;
      rdot[3] = 0.0;
    }
  };
}

// A fixed point: r = p, rdot = 0.
inline ReferenceFunction fixed_point(double x, double y, double z, double yaw) {
  return [=](double, double* r, double* rdot) {
    r[0] = x;
    r[1] = y;
    r[2] = z;
    r[3] = yaw;
    if (rdot)
      for (int i = 0; i < 4; ++i) rdot[i] = 0.0;
  };
}

}  // namespace nrtrack::nr::testing
