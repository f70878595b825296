// newton_flow.hpp — the Newton-Raphson flow update: from a prediction of the outputs at t + T and
// the reference there, move the held input u one control period along
//   alpha on outputs (blimp):  u' = phi + v,           phi = J^-1 (alpha . e + edot)
//   alpha on inputs (quad):    u' = alpha . (phi + v), phi = J^-1 (e + edot)
// with e = r(t+T) - y (angles wrapped to (-pi, pi]), edot = rdot(t+T) - rate when the rate term
// is on (else 0), v the integral-CBF correction, and u+ = u + dt u'.
//
// Separate from the predictor on purpose: tests drive it with any prediction (e.g. a memoryless
// plant y = g(u)), and the controller is this plus a predictor.
#pragma once

#include "integral_cbf.hpp"
#include "jacobian_inverse.hpp"
#include "prediction.hpp"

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
};

// What happened in one update, for the controller's counters.
struct FlowEvents {
  bool damped_pinv = false;
  bool cbf_active = false;
};

class NewtonFlow {
 public:
  explicit NewtonFlow(const NewtonFlowSettings& settings);

  // One update of u (nu values, in place) from prediction p and the reference r, rdot (ny each;
  // rdot is read only with the rate term). Must not allocate.
  FlowEvents advance(const Prediction& p, const double* r, const double* rdot, double* u);

  // The terms of the last update, for logs and tests.
  const ChannelVector& error() const { return e_; }          // e (wrapped)
  const ChannelVector& rate_error() const { return edot_; }  // edot (0 without the rate term)
  const ChannelVector& direction() const { return phi_; }    // phi
  const ChannelVector& cbf_correction() const { return v_; }  // v
  const ChannelVector& input_rate() const { return udot_; }  // u'
  double reciprocal_condition() const { return inverse_.last_reciprocal_condition(); }
  const NewtonFlowSettings& settings() const { return s_; }

 private:
  NewtonFlowSettings s_;
  JacobianInverse inverse_;
  std::optional<IntegralCbf> cbf_;
  ChannelVector e_, edot_, target_, phi_, v_, udot_;
};

// a wrapped to (-pi, pi].
double wrap_angle(double a);

}  // namespace nrtrack::nr
