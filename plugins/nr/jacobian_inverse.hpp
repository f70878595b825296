// SPDX-License-Identifier: BSD-3-Clause
// jacobian_inverse.hpp — phi = J^-1 b for the Newton-Raphson direction, robust near singularity:
// the C core's solve (core/nr_core.c) for C++ callers.
//
// Well-conditioned square J (the normal case): the inverse (4 x 4 by cofactors, else LU with
// partial pivoting), formed to get the exact 1-norm
// condition number kappa_1 = |J|_1 |J^-1|_1; 1/kappa_1 is within a factor n of
// sigma_min/sigma_max, and it is what LAPACK's rcond reports.
// Near-singular J (1/kappa_1 < singular_threshold, or a zero pivot) or a non-square J: damped
// least squares through an SVD, phi = sum_i sigma_i / (sigma_i^2 + lambda^2) v_i u_i^T b with
// lambda = pinv_damping * sigma_max. It bounds the gain of any direction by 1/(2 lambda) where
// a plain pseudo-inverse would blow up.
// `regularization` adds that multiple of I to J first, as the blimp original always did
// (1e-4, before numpy's pinv); 0 by default.
#pragma once

#include "prediction.hpp"

#include <memory>

namespace nrtrack::nr {

struct JacobianInverseSettings {
  double singular_threshold = 1e-6;  // on 1/kappa_1, dimensionless
  double pinv_damping = 1e-6;        // lambda / sigma_max, dimensionless
  double regularization = 0.0;       // added to the diagonal of J, units of J
};

class JacobianInverse {
 public:
  explicit JacobianInverse(const JacobianInverseSettings& settings);

  // phi = J^-1 b. Returns true when the damped least-squares path was taken.
  bool apply(const ChannelMatrix& J, const ChannelVector& b, ChannelVector& phi);

  // 1/kappa_1 of the last square J that was inverted (0 if singular or not square).
  double last_reciprocal_condition() const { return work_->rcond; }

 private:
  JacobianInverseSettings s_;
  std::unique_ptr<nrtrack_nr_core_work> work_;
};

}  // namespace nrtrack::nr
