// newton_flow.cpp — see newton_flow.hpp.
#include "newton_flow.hpp"

#include <cmath>
#include <numbers>

namespace nrtrack::nr {

double wrap_angle(double a) {
  const double w = std::remainder(a, 2.0 * std::numbers::pi);  // [-pi, pi]
  return w <= -std::numbers::pi ? w + 2.0 * std::numbers::pi : w;
}

NewtonFlow::NewtonFlow(const NewtonFlowSettings& settings) : s_(settings), inverse_(settings.inverse) {
  if (s_.cbf) cbf_.emplace(*s_.cbf);
}

FlowEvents NewtonFlow::advance(const Prediction& p, const double* r, const double* rdot,
                               double* u) {
  const int ny = static_cast<int>(p.y.size());
  const int nu = static_cast<int>(p.J.cols());
  const bool on_outputs = s_.alpha_on == AlphaOn::kOutputs;
  FlowEvents events;

  e_.resize(ny);
  edot_.setZero(ny);
  for (int i = 0; i < ny; ++i) {
    const double e = r[i] - p.y(i);
    // Both r and y are continuous angles; the shortest way round is what the vehicle should
    // turn. The rate error is a rate, never wrapped.
    e_(i) = s_.output_is_angle(i) ? wrap_angle(e) : e;
    if (s_.rate_term) edot_(i) = rdot[i] - p.rate(i);
  }
  if (!on_outputs) {
    target_ = e_ + edot_;
  } else if (s_.alpha_matrix) {
    target_.noalias() = *s_.alpha_matrix * e_;
    target_ += edot_;
  } else {
    target_ = s_.alpha.cwiseProduct(e_) + edot_;
  }

  events.damped_pinv = inverse_.apply(p.J, target_, phi_);

  if (cbf_) {
    events.cbf_active = cbf_->correct(u, phi_, v_);
  } else {
    v_.setZero(nu);
  }

  udot_ = phi_ + v_;
  if (!on_outputs && s_.alpha_matrix) {
    target_.noalias() = *s_.alpha_matrix * udot_;  // target_ is free once phi is computed
    udot_ = target_;
  } else if (!on_outputs) {
    udot_ = s_.alpha.cwiseProduct(udot_);
  }
  for (int j = 0; j < nu; ++j) u[j] += s_.dt * udot_(j);
  return events;
}

}  // namespace nrtrack::nr
