// SPDX-License-Identifier: BSD-3-Clause
// fbl_controller.hpp — feedback linearisation of sigma = [x y z psi] with a roll/pitch HOCBF QP
// (docs/fbl.md; paper eqs. (17)-(19)). One tick:
//   1. one model Jacobian at (x, u = 0): f0, df/dx, G = df/du;
//   2. sigma-double-dot = A + B u (output_decoupling), e = sigma - r (yaw wrapped),
//      e-dot = C f0 - r-dot, q = -k1 e - k2 e-dot (+ r-ddot), u_nom = B^-1 (q - A);
//   3. the roll and pitch barrier rows (attitude_barrier) and the QP (barrier_qp).
// step() allocates nothing: every buffer is sized in the constructor.
#pragma once

#include "attitude_barrier.hpp"
#include "barrier_qp.hpp"
#include "fbl_config.hpp"
#include "output_decoupling.hpp"
#include "vehicle_structure.hpp"

#include <nrtrack/sdk/controller.hpp>

#include <Eigen/Core>

#include <vector>

namespace nrtrack::fbl {

class FblController {
 public:
  FblController(const sdk::Params& params, const sdk::Vehicle& vehicle);
  FblController(const FblConfig& config, const sdk::Vehicle& vehicle);

  double period() const { return 1.0 / config_.rate_hz; }
  void reset(double t, const double* x, const double* u0);
  void step(double t, const double* x, const sdk::Reference& ref, double* u);
  void input_limits(double* lo, double* hi) const;
  int counters(nrtrack_counter* out, int max) const;

  // What the last step computed, for tests and diagnostics.
  const OutputDecoupling& decoupling() const { return decoupling_; }
  const Eigen::Vector4d& nominal_input() const { return u_nom_; }
  const BarrierQp& last_qp() const { return qp_; }
  const BarrierRow& pitch_row() const { return pitch_row_; }
  const BarrierRow& roll_row() const { return roll_row_; }
  const BarrierQpSolution& last_solution() const { return solution_; }
  const FblConfig& config() const { return config_; }

 private:
  FblConfig config_;
  sdk::Vehicle vehicle_;
  VehicleStructure structure_;

  std::vector<double> zero_input_, f0_, jx_, g_;  // jacobian() outputs
  OutputDecoupling decoupling_;
  Eigen::Vector4d u_nom_ = Eigen::Vector4d::Zero();
  Eigen::Vector4d u_last_ = Eigen::Vector4d::Zero();
  BarrierRow pitch_row_, roll_row_;
  BarrierQp qp_;
  BarrierQpSolution solution_;

  // Event counters (see counters()).
  double barrier_active_ = 0, qp_relaxed_ = 0, max_violation_ = 0, held_command_ = 0;
};

}  // namespace nrtrack::fbl
