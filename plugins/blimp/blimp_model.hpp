// blimp_model.hpp — the miniature blimp of the paper, written once (blimp_spec.md §1).
//
// State  x = [vx vy vz wx wy wz x y z phi theta psi]: body velocity and rate at the centre of
//        buoyancy (CB), NED position, ZYX Euler angles (psi continuous).
// Input  u = [fx fy fz tau_z]: body forces (N) and yaw torque (N m).
// Dynamics (Fossen form at the CB): p' = R(Theta) v, Theta' = T(phi, theta) w,
//        nu' = M^-1 (tau(u) - C(nu) nu - D nu - g(Theta)).
// No translational gravity or buoyancy: the blimp is neutrally buoyant; weight enters only as
// the pendulum restoring moment of the CG hanging r_z below the CB.
//
// f() is a template on the scalar so the same lines give the simulation (double), exact
// Jacobians (Dual<K>) and generated C (the code-generation tracer). Keep it branch-free in S.
#pragma once

#include <nrtrack/dual.hpp>

#include <array>
#include <cmath>

namespace nrtrack::vehicles {

struct BlimpParams {
  double m_rb = 0.1249;        // rigid-body mass, kg
  double i_rb = 0.005821;      // rigid-body inertia about the CG, same on all axes, kg m^2
  std::array<double, 6> added_mass{0.0466, 0.0466, 0.0545, 0.0, 0.0, 0.0};  // kg, kg m^2
  std::array<double, 6> damping{0.0125, 0.0125, 0.0480, 0.000862, 0.000862, 0.000862};
  double r_z = 0.05;           // CB -> CG along body +z, m
  double thrust_lever = 0.245; // lever arm of fx, fy about the CB as the authors use it, m (§10.12)
  double g = 9.8;              // m/s^2
};

class BlimpModel {
 public:
  static constexpr int nx = 12, nu = 4, ny = 4;

  explicit BlimpModel(const BlimpParams& p = {}) : p_(p) {
    // M = M_RB + M_A at the CB (blimp_spec §1.3), inverted once: it is constant.
    double M[6][6] = {};
    const double m = p.m_rb, rz = p.r_z;
    for (int i = 0; i < 3; ++i) M[i][i] = m;
    M[0][4] = m * rz;   // m S(r)^T
    M[1][3] = -m * rz;
    M[3][1] = -m * rz;  // m S(r)
    M[4][0] = m * rz;
    M[3][3] = p.i_rb + m * rz * rz;
    M[4][4] = p.i_rb + m * rz * rz;
    M[5][5] = p.i_rb;
    for (int i = 0; i < 6; ++i) M[i][i] += p.added_mass[i];
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) m_[i][j] = M[i][j];
    invert6(M, minv_);
    restoring_ = p.m_rb * p.g * p.r_z;
  }

  const BlimpParams& params() const { return p_; }
  const double (&mass_matrix_inverse() const)[6][6] { return minv_; }

  template <class S>
  void f(const S* x, const S* u, S* xdot) const {
    using std::cos;
    using std::sin;
    using std::tan;
    const S vx = x[0], vy = x[1], vz = x[2], wx = x[3], wy = x[4], wz = x[5];
    S sphi, cphi, sth, cth, spsi, cpsi;
    sincos(x[9], sphi, cphi);
    sincos(x[10], sth, cth);
    sincos(x[11], spsi, cpsi);

    // Kinematics: p' = R v with R = Rz(psi) Ry(theta) Rx(phi), Theta' = T(phi, theta) w.
    xdot[6] = cpsi * cth * vx + (cpsi * sth * sphi - spsi * cphi) * vy +
              (cpsi * sth * cphi + spsi * sphi) * vz;
    xdot[7] = spsi * cth * vx + (spsi * sth * sphi + cpsi * cphi) * vy +
              (spsi * sth * cphi - cpsi * sphi) * vz;
    xdot[8] = -sth * vx + cth * sphi * vy + cth * cphi * vz;
    const S inv_cth = 1.0 / cth;
    const S tth = sth * inv_cth;
    xdot[9] = wx + sphi * tth * wy + cphi * tth * wz;
    xdot[10] = cphi * wy - sphi * wz;
    xdot[11] = (sphi * wy + cphi * wz) * inv_cth;

    // Kinetics. a = M nu splits into a1 (linear) and a2 (angular); C(nu) nu = [w x a1;
    // v x a1 + w x a2] (Fossen, built from the full M).
    const S nu[6] = {vx, vy, vz, wx, wy, wz};
    S a[6];
    for (int i = 0; i < 6; ++i) a[i] = sparse_row(m_[i], nu);
    S rhs[6];
    // tau(u) - C(nu) nu - D nu - g(Theta)
    rhs[0] = u[0] - (wy * a[2] - wz * a[1]) - p_.damping[0] * vx;
    rhs[1] = u[1] - (wz * a[0] - wx * a[2]) - p_.damping[1] * vy;
    rhs[2] = u[2] - (wx * a[1] - wy * a[0]) - p_.damping[2] * vz;
    rhs[3] = -p_.thrust_lever * u[1] - ((vy * a[2] - vz * a[1]) + (wy * a[5] - wz * a[4])) -
             p_.damping[3] * wx - restoring_ * cth * sphi;
    rhs[4] = p_.thrust_lever * u[0] - ((vz * a[0] - vx * a[2]) + (wz * a[3] - wx * a[5])) -
             p_.damping[4] * wy - restoring_ * sth;
    rhs[5] = u[3] - ((vx * a[1] - vy * a[0]) + (wx * a[4] - wy * a[3])) - p_.damping[5] * wz;
    for (int i = 0; i < 6; ++i) xdot[i] = sparse_row(minv_[i], rhs);
  }

  // f with an external world-frame force at the CB (wind): rotated into the body frame and
  // added to the generalised force, without a moment.
  void f_ext(const double* x, const double* u, const double* fw, double* xdot) const {
    f<double>(x, u, xdot);
    double sphi, cphi, sth, cth, spsi, cpsi;
    sincos(x[9], sphi, cphi);
    sincos(x[10], sth, cth);
    sincos(x[11], spsi, cpsi);
    // R^T fw, with R = Rz Ry Rx.
    const double fb[6] = {
        cpsi * cth * fw[0] + spsi * cth * fw[1] - sth * fw[2],
        (cpsi * sth * sphi - spsi * cphi) * fw[0] + (spsi * sth * sphi + cpsi * cphi) * fw[1] +
            cth * sphi * fw[2],
        (cpsi * sth * cphi + spsi * sphi) * fw[0] + (spsi * sth * cphi - cpsi * sphi) * fw[1] +
            cth * cphi * fw[2],
        0.0, 0.0, 0.0};
    for (int i = 0; i < 6; ++i) xdot[i] += sparse_row(minv_[i], fb);
  }

  // At rest at position y[0..2] with heading y[3]; no input is needed (neutral buoyancy).
  void equilibrium(const double* y, double* x, double* u) const {
    for (int i = 0; i < nx; ++i) x[i] = 0.0;
    x[6] = y[0];
    x[7] = y[1];
    x[8] = y[2];
    x[11] = y[3];
    for (int i = 0; i < nu; ++i) u[i] = 0.0;
  }

 private:
  // Row of a constant matrix times a vector, skipping the structural zeros: M and M^-1 have
  // 10 non-zeros out of 36, which matters when S carries 16 tangent lanes.
  template <class S>
  static S sparse_row(const double (&row)[6], const S (&v)[6]) {
    S acc(0.0);
    for (int j = 0; j < 6; ++j)
      if (row[j] != 0.0) acc += row[j] * v[j];
    return acc;
  }

  // Gauss-Jordan with partial pivoting; M is symmetric positive definite, so this is safe.
  static void invert6(double (&a)[6][6], double (&inv)[6][6]) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) inv[i][j] = i == j ? 1.0 : 0.0;
    for (int c = 0; c < 6; ++c) {
      int piv = c;
      for (int r = c + 1; r < 6; ++r)
        if (std::fabs(a[r][c]) > std::fabs(a[piv][c])) piv = r;
      for (int j = 0; j < 6; ++j) {
        std::swap(a[c][j], a[piv][j]);
        std::swap(inv[c][j], inv[piv][j]);
      }
      const double d = 1.0 / a[c][c];
      for (int j = 0; j < 6; ++j) {
        a[c][j] *= d;
        inv[c][j] *= d;
      }
      for (int r = 0; r < 6; ++r) {
        if (r == c || a[r][c] == 0.0) continue;
        const double k = a[r][c];
        for (int j = 0; j < 6; ++j) {
          a[r][j] -= k * a[c][j];
          inv[r][j] -= k * inv[c][j];
        }
      }
    }
    // Exact structural zeros keep sparse_row's skipping effective.
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        if (std::fabs(inv[i][j]) < 1e-12) inv[i][j] = 0.0;
  }

  BlimpParams p_;
  double m_[6][6];
  double minv_[6][6];
  double restoring_;
};

}  // namespace nrtrack::vehicles
