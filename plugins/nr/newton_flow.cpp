// SPDX-License-Identifier: BSD-3-Clause
// newton_flow.cpp — see newton_flow.hpp.
#include "newton_flow.hpp"

#include "core_setup.hpp"

namespace nrtrack::nr {

double wrap_angle(double a) { return nrtrack_nr_core_wrap_angle(a); }

NewtonFlow::NewtonFlow(const NewtonFlowSettings& settings)
    : s_(settings), work_(std::make_unique<nrtrack_nr_core_work>()) {}

NewtonFlow::~NewtonFlow() = default;

FlowEvents NewtonFlow::advance(const Prediction& p, const double* r, const double* rdot,
                               double* u) {
  const int ny = static_cast<int>(p.y.size()), nu = static_cast<int>(p.J.cols());
  if (!core_ || ny != ny_ || nu != nu_) {  // sized by the first prediction (not in a loop)
    ny_ = ny;
    nu_ = nu;
    core_ = std::make_unique<CoreSetup>(ny, nu, s_);
  }
  nrtrack_nr_core_work& w = *work_;
  for (int i = 0; i < ny; ++i) {
    w.y[i] = p.y(i);
    w.rate[i] = p.rate(i);
    for (int j = 0; j < nu; ++j) w.J[i + ny * j] = p.J(i, j);
  }
  nrtrack_nr_core_flow(&core_->c(), &w, r, rdot, u);
  for (int j = 0; j < nu; ++j) u[j] = w.next[j];
  return {w.damped != 0, w.cbf_active != 0};
}

}  // namespace nrtrack::nr
