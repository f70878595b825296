// SPDX-License-Identifier: BSD-3-Clause
// model_derivatives.hpp — one vehicle `jacobian` call at (x, u = 0), viewed as the pieces of the
// affine split x' = f0(x) + G(x) u that the decoupling and the barriers are built from.
#pragma once

namespace nrtrack::fbl {

struct ModelDerivatives {
  int nx = 0;
  const double* x = nullptr;   // state (nx)
  const double* f0 = nullptr;  // f(x, 0): the drift (nx)
  const double* jx = nullptr;  // df/dx at (x, 0), nx by nx, column-major
  const double* g = nullptr;   // df/du = G(x), nx by nu, column-major

  double dfdx(int row, int col) const { return jx[col * nx + row]; }
  double dfdu(int row, int input) const { return g[input * nx + row]; }
  // (df_row/dx) . v for a state-space vector v: the derivative of f_row along v.
  double row_along(int row, const double* v) const {
    double s = 0.0;
    for (int j = 0; j < nx; ++j) s += jx[j * nx + row] * v[j];
    return s;
  }
};

}  // namespace nrtrack::fbl
