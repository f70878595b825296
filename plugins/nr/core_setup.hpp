// SPDX-License-Identifier: BSD-3-Clause
// core_setup.hpp — the C core's setup (core/nr_core.h) built from the plugin's C++ settings.
//
// The C struct points at arrays; this class owns them, so a setup and what it points to live and
// die together (not copyable, not movable). The core calls the vehicle plugin's f and jvp
// directly (the vtable's signatures are the core's) and records a failure's result. A C++ Predictor is adapted to the core's
// callback: its exception is caught at the boundary, kept, and rethrown by model_failed() after
// the core has returned NR_CORE_MODEL_FAILED; it never crosses C frames.
#pragma once

#include "newton_flow.hpp"
#include "prediction.hpp"

#include <nrtrack/sdk/vehicle_model.hpp>

#include <array>
#include <exception>
#include <memory>
#include <optional>

namespace nrtrack::nr {

using CoreWork = nrtrack_nr_core_work;

class CoreSetup {
 public:
  // The flow (steps 3-6) for ny outputs and nu inputs; no prediction yet.
  CoreSetup(int ny, int nu, const NewtonFlowSettings& flow);
  // Only the Jacobian inverse (step 4).
  CoreSetup(int ny, int nu, const JacobianInverseSettings& inverse);
  // Only the barrier (step 5).
  explicit CoreSetup(const IntegralCbfSettings& cbf);
  CoreSetup(const CoreSetup&) = delete;
  CoreSetup& operator=(const CoreSetup&) = delete;

  // Steps 1-2 with the exact predictor through this vehicle (outputs, sizes and model).
  void predict_with(const sdk::Vehicle& vehicle, const Horizon& horizon, RateTerm rate);
  // Steps 1-2 by this predictor instead (finite differences), after predict_with(vehicle, ...)
  // gave the sizes; it must outlive the setup.
  void predict_with(Predictor& predictor);

  const nrtrack_nr_core_setup& c() const { return c_; }

  // The core's step and predict for this setup: a fixed-size variant when the vehicle has a
  // shipped vehicle's shape (nr_core_double.h), else the generic one.
  int step(CoreWork& w, const double* x, const double* r, const double* rdot, double* u) const {
    return step_(&c_, &w, x, r, rdot, u);
  }
  int predict(CoreWork& w, const double* x, const double* u) const {
    return predict_(&c_, &w, x, u);
  }
  // u = u0; NR_CORE_BAD_INPUT (u unchanged) when u0 is not finite.
  int set_input(const double* u0, double* u) const { return nrtrack_nr_core_set_input(&c_, u0, u); }

  // After a core result of NR_CORE_MODEL_FAILED: throws what the predictor threw, or the
  // vehicle's PluginError naming the failed call (as sdk::Vehicle's checked calls do).
  [[noreturn]] void model_failed(const CoreWork& work) const;

 private:
  static int call_predictor(void* self, const double* x, const double* u, double* y, double* J,
                            double* rate);

  void set_inverse(const JacobianInverseSettings& inverse);
  void set_barrier(const IntegralCbfSettings& cbf);

  nrtrack_nr_core_setup c_{};
  decltype(&nrtrack_nr_core_step) step_ = &nrtrack_nr_core_step;
  decltype(&nrtrack_nr_core_predict) predict_ = &nrtrack_nr_core_predict;
  std::optional<sdk::Vehicle> vehicle_;  // for the messages of a failed call
  Predictor* predictor_ = nullptr;
  Prediction prediction_;  // the predictor's result before it is copied into the core's arrays
  std::array<int, kMaxChannels> output_state_{}, output_is_angle_{};
  std::array<double, kMaxChannels * (kMaxChannels + 1)> input_seed_{};
  ChannelVector alpha_, lower_, upper_, gamma_, switch_, limit_lower_, limit_upper_;
  ChannelMatrix alpha_matrix_;
  mutable std::exception_ptr error_;
};

// A workspace for the core, allocated once (about 30 KB at the plugin's capacities).
inline std::unique_ptr<CoreWork> make_core_work() { return std::make_unique<CoreWork>(); }

}  // namespace nrtrack::nr
