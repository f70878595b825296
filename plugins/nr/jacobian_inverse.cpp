// SPDX-License-Identifier: BSD-3-Clause
// jacobian_inverse.cpp — see jacobian_inverse.hpp.
#include "jacobian_inverse.hpp"

namespace nrtrack::nr {

JacobianInverse::JacobianInverse(const JacobianInverseSettings& settings)
    : s_(settings), work_(std::make_unique<nrtrack_nr_core_work>()) {}

bool JacobianInverse::apply(const ChannelMatrix& J, const ChannelVector& b, ChannelVector& phi) {
  nrtrack_nr_core_setup s{};
  s.ny = static_cast<int>(J.rows());
  s.nu = static_cast<int>(J.cols());
  s.singular_threshold = s_.singular_threshold;
  s.pinv_damping = s_.pinv_damping;
  s.regularization = s_.regularization;
  phi.resize(s.nu);
  // J's storage is column-major with a leading dimension of J.rows(), as the core reads it.
  return nrtrack_nr_core_solve(&s, work_.get(), J.data(), b.data(), phi.data()) != 0;
}

}  // namespace nrtrack::nr
