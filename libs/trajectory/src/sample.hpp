// SPDX-License-Identifier: BSD-3-Clause
// sample.hpp — one evaluated reference point (r, ṙ, r̈) and writing it to sample()'s outputs.
#pragma once

#include <nrtrack/trajectory/trajectory.hpp>

namespace nrtrack::trajectory {

struct Sample {
  Vec4 r{};
  Vec4 v{};  // ṙ
  Vec4 a{};  // r̈
};

// Copies s to the non-null outputs.
inline void store(const Sample& s, double* r, double* rdot, double* rddot) {
  for (int i = 0; i < kOutputs; ++i) {
    if (r) r[i] = s.r[i];
    if (rdot) rdot[i] = s.v[i];
    if (rddot) rddot[i] = s.a[i];
  }
}

// A point at rest: position p, zero derivatives.
inline void store_rest(const Vec4& p, double* r, double* rdot, double* rddot) {
  for (int i = 0; i < kOutputs; ++i) {
    if (r) r[i] = p[i];
    if (rdot) rdot[i] = 0.0;
    if (rddot) rddot[i] = 0.0;
  }
}

}  // namespace nrtrack::trajectory
