// SPDX-License-Identifier: BSD-3-Clause
// prediction.hpp — what the NR flow needs from a predictor, and the fixed-capacity types that
// keep every tick free of heap allocation.
//
// A predictor integrates the vehicle from the measured state over the lookahead with the input
// held (zero-order hold) and returns
//   y    = C x(t+T)                         the predicted outputs,
//   J    = dy/du                            their sensitivity to the held input (ny x nu),
//   rate = (dy/dx) f(x, u)                  how fast y moves because the state is moving now
//                                           (the blimp's "enhanced" term; zero if not asked for).
#pragma once

#include "core/nr_core_double.h"

#include <nrtrack/abi.h>
#include <nrtrack/sdk/integrator.hpp>

#include <Eigen/Core>

namespace nrtrack::nr {

// The capacities of the C core as the plugin compiles it (core/nr_core_double.h): states, and
// inputs and outputs.
inline constexpr int kMaxStates = NR_CORE_MAX_NX;
inline constexpr int kMaxChannels = NR_CORE_MAX_NU;

// Dynamic size, fixed capacity: Eigen keeps the storage inline, so none of these allocate.
using ChannelVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxChannels, 1>;
using ChannelMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                    kMaxChannels, kMaxChannels>;
using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStates, 1>;

struct Prediction {
  ChannelVector y;     // ny
  ChannelMatrix J;     // ny x nu
  ChannelVector rate;  // ny; zero when the rate term is off

  void resize(int ny, int nu) {
    y.setZero(ny);
    J.setZero(ny, nu);
    rate.setZero(ny);
  }
};

// How a predictor obtains the rate term (dy/dx) f(x0, u).
//
// With u held the prediction is the flow phi_T of an autonomous ODE, and moving x0 along its own
// motion only shifts time: (d phi_T / d x0) f(x0, u) = f(phi_T(x0), u). kEndState uses that
// identity (one f at the predicted end state); it is exact for the ODE and differs from the
// derivative of the discrete integrator by the integrator's own error (docs/nr.md gives the
// measured size). kSensitivity differentiates the integrator along f(x0, u), as the blimp
// original's jax.jacfwd did, at the price of one more tangent in every model evaluation.
enum class RateTerm { kOff, kEndState, kSensitivity };

// The numerical scheme of the lookahead integration: the SDK's one integrator.
using sdk::Integrator;

// How the lookahead is integrated: `steps` steps of `step_s` with the input held.
struct Horizon {
  Integrator integrator = Integrator::kRk4;
  double step_s = 0.05;
  int steps = 1;
};

class Predictor {
 public:
  virtual ~Predictor() = default;
  // Fills `out` (already sized ny, nu) for state x (nx) and held input u (nu). Must not allocate.
  virtual void predict(const double* x, const double* u, Prediction& out) = 0;
};

}  // namespace nrtrack::nr
