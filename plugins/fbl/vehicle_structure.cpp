// SPDX-License-Identifier: BSD-3-Clause
// vehicle_structure.cpp — structural checks of a vehicle for feedback linearisation, done with
// the model's own derivatives at its equilibrium and at a nearby non-symmetric state (so that a
// dependence hidden by symmetry at rest still shows).
#include "vehicle_structure.hpp"

#include <Eigen/LU>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace nrtrack::fbl {
namespace {

std::string state_name(const sdk::Vehicle& v, int i) {
  const char* const* names = v.info().state_names;
  return names && names[i] ? names[i] : "x[" + std::to_string(i) + "]";
}

int find_state(const sdk::Vehicle& v, const char* name) {
  const char* const* names = v.info().state_names;
  if (!names) return -1;
  for (int i = 0; i < v.nx(); ++i)
    if (names[i] && std::strcmp(names[i], name) == 0) return i;
  return -1;
}

struct Derivatives {
  std::vector<double> f0, Jx, G;  // f(x, u), df/dx (nx by nx), df/du (nx by nu), column-major
};

Derivatives derivatives_at(const sdk::Vehicle& v, const std::vector<double>& x,
                           const std::vector<double>& u) {
  Derivatives d;
  d.f0.resize(v.nx());
  d.Jx.resize(v.nx() * v.nx());
  d.G.resize(v.nx() * v.nu());
  v.jacobian(x.data(), u.data(), d.f0.data(), d.Jx.data(), d.G.data());
  return d;
}

// Largest |df_i/du_j| relative to the largest entry of df/du: zero for a relative-degree >= 2
// row, up to rounding.
double input_dependence(const Derivatives& d, int nx, int nu, int row) {
  double row_max = 0.0, all_max = 0.0;
  for (int j = 0; j < nu; ++j)
    for (int i = 0; i < nx; ++i) {
      const double g = std::fabs(d.G[j * nx + i]);
      all_max = std::max(all_max, g);
      if (i == row) row_max = std::max(row_max, g);
    }
  return all_max > 0.0 ? row_max / all_max : 0.0;
}

void require_relative_degree_two(const sdk::Vehicle& v, const Derivatives& d, int state,
                                 const char* role) {
  if (input_dependence(d, v.nx(), v.nu(), state) > 1e-12)
    throw std::invalid_argument(
        std::string("fbl needs every ") + role + " of relative degree 2, but the rate of '" +
        state_name(v, state) + "' depends on the input directly (relative degree 1); fbl " +
        "supports the blimp, a vehicle like the quadrotor needs a flatness-based controller");
}

// f(x, u0 + du) - f(x, u0) - G du must vanish: sigma-double-dot = A + B u is exact only then.
void require_affine_input(const sdk::Vehicle& v, const std::vector<double>& x,
                          const std::vector<double>& u0, const Derivatives& d) {
  const int nx = v.nx(), nu = v.nu();
  std::vector<double> u1(u0), f1(nx);
  for (int j = 0; j < nu; ++j) u1[j] += 0.1 * (1.0 + std::fabs(u0[j])) * (j % 2 ? -1.0 : 1.0);
  v.f(x.data(), u1.data(), f1.data());
  double residual = 0.0, scale = 1.0;
  for (int i = 0; i < nx; ++i) {
    double predicted = d.f0[i];
    for (int j = 0; j < nu; ++j) predicted += d.G[j * nx + i] * (u1[j] - u0[j]);
    residual = std::max(residual, std::fabs(f1[i] - predicted));
    scale = std::max(scale, std::fabs(f1[i]));
  }
  if (residual > 1e-9 * scale)
    throw std::invalid_argument(
        "fbl needs a vehicle whose dynamics are affine in the input (x' = f0(x) + G(x) u); this "
        "one is not, so sigma-double-dot = A(x) + B(x) u would not hold");
}

}  // namespace

VehicleStructure inspect_vehicle(const sdk::Vehicle& v, bool need_attitude_states) {
  if (v.ny() != kOutputs || v.nu() != kOutputs)
    throw std::invalid_argument("fbl needs 4 outputs and 4 inputs (a square decoupling matrix); "
                                "this vehicle has " + std::to_string(v.ny()) + " outputs and " +
                                std::to_string(v.nu()) + " inputs");
  VehicleStructure s;
  s.nx = v.nx();
  for (int i = 0; i < kOutputs; ++i) {
    s.output_state[i] = v.output_state(i);
    s.output_is_angle[i] = v.output_is_angle(i);
  }
  s.roll_state = find_state(v, "phi");
  s.pitch_state = find_state(v, "theta");
  if (need_attitude_states && (s.roll_state < 0 || s.pitch_state < 0))
    throw std::invalid_argument("the roll/pitch barriers need states named 'phi' and 'theta'; "
                                "this vehicle has none (set cbf: false to run plain FBL)");

  const std::vector<double> y0(kOutputs, 0.0);
  std::vector<double> x_rest(s.nx), u_rest(kOutputs);
  v.equilibrium(y0.data(), x_rest.data(), u_rest.data());
  // A small, deliberately asymmetric offset from rest: every velocity, rate and angle non-zero.
  std::vector<double> x_moving(x_rest);
  for (int i = 0; i < s.nx; ++i) x_moving[i] += 0.02 * (1 + i % 5) * (i % 2 ? -1.0 : 1.0);

  for (const auto* x : {&x_rest, &x_moving}) {
    const Derivatives d = derivatives_at(v, *x, u_rest);
    for (int i = 0; i < kOutputs; ++i) require_relative_degree_two(v, d, s.output_state[i], "output");
    if (need_attitude_states) {
      require_relative_degree_two(v, d, s.roll_state, "barrier state");
      require_relative_degree_two(v, d, s.pitch_state, "barrier state");
    }
    require_affine_input(v, *x, u_rest, d);
  }

  // B = C (df/dx) (df/du) at rest: singular means some output is not of relative degree 2.
  const Derivatives d = derivatives_at(v, x_rest, u_rest);
  Eigen::Matrix4d B = Eigen::Matrix4d::Zero();
  for (int i = 0; i < kOutputs; ++i)
    for (int k = 0; k < kOutputs; ++k)
      for (int j = 0; j < s.nx; ++j)
        B(i, k) += d.Jx[j * s.nx + s.output_state[i]] * d.G[k * s.nx + j];
  if (!(Eigen::PartialPivLU<Eigen::Matrix4d>(B).rcond() > 1e-10))
    throw std::invalid_argument("fbl needs an invertible decoupling matrix B(x) at the vehicle's "
                                "equilibrium; this vehicle's is singular, so its outputs do not "
                                "all have relative degree 2");
  return s;
}

}  // namespace nrtrack::fbl
