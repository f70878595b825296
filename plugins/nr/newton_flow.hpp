// SPDX-License-Identifier: BSD-3-Clause
// newton_flow.hpp — the Newton-Raphson flow update: from a prediction of the outputs at t + T and
// the reference there, move the held input u one control period along
//   alpha on outputs (blimp):  u' = phi + v,           phi = J^-1 (alpha . e + edot)
//   alpha on inputs (quad):    u' = alpha . (phi + v), phi = J^-1 (e + edot)
// with e = r(t+T) - y (angles wrapped to (-pi, pi]), edot = rdot(t+T) - rate when the rate term
// is on (else 0), v the integral-CBF correction, and u+ = u + dt u'.
//
// The C core's steps 3-6 (core/nr_core.c, flow) for C++ callers: tests drive it with any
// prediction (e.g. a memoryless plant y = g(u)).
#pragma once

#include "integral_cbf.hpp"
#include "jacobian_inverse.hpp"
#include "prediction.hpp"

#include <memory>
#include <optional>

namespace nrtrack::nr {

enum class AlphaOn { kOutputs, kInputs };

struct NewtonFlowSettings {
  ChannelVector alpha;                 // ny (on outputs) or nu (on inputs), 1/s
  std::optional<ChannelMatrix> alpha_matrix;  // replaces alpha . (...) by alpha_matrix (...)
  AlphaOn alpha_on = AlphaOn::kOutputs;
  bool rate_term = false;              // add edot = rdot - (dy/dx) f
  double dt = 0.01;                    // control period, s
  Eigen::Matrix<bool, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxChannels, 1> output_is_angle;
  JacobianInverseSettings inverse;
  std::optional<IntegralCbfSettings> cbf;  // none: no barrier
  // The command's limits (nu each, +-infinity where none): the core clamps every command into
  // them. None: unclamped, the paper's flow (input_clamp: false).
  struct Limits {
    ChannelVector lower, upper;
  };
  std::optional<Limits> limits;
};

// What happened in one update, for the controller's counters.
struct FlowEvents {
  bool damped_pinv = false;
  bool cbf_active = false;
};

class CoreSetup;

class NewtonFlow {
 public:
  explicit NewtonFlow(const NewtonFlowSettings& settings);
  ~NewtonFlow();

  // One update of u (nu values, in place) from prediction p and the reference r, rdot (ny each;
  // rdot is read only with the rate term). Allocates only on the first update and when the
  // sizes change (the core's setup for them).
  FlowEvents advance(const Prediction& p, const double* r, const double* rdot, double* u);

  // The terms of the last update, for tests.
  using Terms = Eigen::Map<const Eigen::VectorXd>;
  Terms error() const { return {work_->e, ny_}; }           // e (wrapped)
  Terms rate_error() const { return {work_->edot, ny_}; }   // edot (0 without the rate term)
  Terms direction() const { return {work_->phi, nu_}; }     // phi
  Terms cbf_correction() const { return {work_->v, nu_}; }  // v
  Terms input_rate() const { return {work_->udot, nu_}; }   // u'
  double reciprocal_condition() const { return work_->rcond; }
  const NewtonFlowSettings& settings() const { return s_; }

 private:
  NewtonFlowSettings s_;
  int ny_ = 0, nu_ = 0;  // known at the first update
  std::unique_ptr<CoreSetup> core_;
  std::unique_ptr<nrtrack_nr_core_work> work_;
};

// a wrapped to (-pi, pi].
double wrap_angle(double a);

}  // namespace nrtrack::nr
