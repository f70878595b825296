// jacobian_inverse.cpp — see jacobian_inverse.hpp.
#include "jacobian_inverse.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <utility>

namespace nrtrack::nr {
namespace {

// Largest column sum of |a|: plain loops, n is at most 15.
double one_norm(const ChannelMatrix& a) {
  double best = 0.0;
  for (int j = 0; j < a.cols(); ++j) {
    double s = 0.0;
    for (int i = 0; i < a.rows(); ++i) s += std::fabs(a(i, j));
    best = std::max(best, s);
  }
  return best;
}

}  // namespace

bool JacobianInverse::apply(const ChannelMatrix& J, const ChannelVector& b, ChannelVector& phi) {
  a_ = J;
  if (s_.regularization != 0.0) a_.diagonal().array() += s_.regularization;
  rcond_ = 0.0;
  if (J.rows() == 4 && J.cols() == 4) {
    if (solve4(b, phi)) return false;
  } else if (J.rows() == J.cols()) {
    const ChannelMatrix regularized = a_;  // LU overwrites a_; the damped path needs it back
    if (solve_lu(static_cast<int>(J.rows()), b, phi)) return false;
    a_ = regularized;
  }
  damped_least_squares(b, phi);
  return true;
}

bool JacobianInverse::accept(double norm1, double inverse_norm1) {
  rcond_ = (norm1 > 0.0 && inverse_norm1 > 0.0) ? 1.0 / (norm1 * inverse_norm1) : 0.0;
  return std::isfinite(rcond_) && rcond_ >= s_.singular_threshold;
}

// Both vehicles have 4 inputs: Eigen's closed-form 4 x 4 inverse (cofactors, SIMD) in fixed
// size takes a fraction of the general LU's time. Its accuracy is of the order of cond(J) eps,
// like LU's, and anything near singular goes to the SVD path anyway.
bool JacobianInverse::solve4(const ChannelVector& b, ChannelVector& phi) {
  const Eigen::Matrix4d a = a_.topLeftCorner<4, 4>();
  const double det = a.determinant();
  if (det == 0.0 || !std::isfinite(det)) return false;
  const Eigen::Matrix4d inverse = a.inverse();
  if (!inverse.allFinite()) return false;
  if (!accept(a.cwiseAbs().colwise().sum().maxCoeff(),
              inverse.cwiseAbs().colwise().sum().maxCoeff()))
    return false;
  phi.resize(4);
  for (int i = 0; i < 4; ++i)
    phi(i) = inverse(i, 0) * b(0) + inverse(i, 1) * b(1) + inverse(i, 2) * b(2) + inverse(i, 3) * b(3);
  return true;
}

bool JacobianInverse::solve_lu(int n, const ChannelVector& b, ChannelVector& phi) {
  const double norm1 = one_norm(a_);
  if (!factor_and_invert(n) || !accept(norm1, one_norm(inverse_))) return false;
  phi.noalias() = inverse_ * b;
  return true;
}

bool JacobianInverse::factor_and_invert(int n) {
  pivot_.resize(n);
  inverse_pivot_.resize(n);
  for (int c = 0; c < n; ++c) {
    int p = c;
    for (int r = c + 1; r < n; ++r)
      if (std::fabs(a_(r, c)) > std::fabs(a_(p, c))) p = r;
    pivot_(c) = p;
    if (a_(p, c) == 0.0 || !std::isfinite(a_(p, c))) return false;
    if (p != c) a_.row(p).swap(a_.row(c));
    const double inv_pivot = 1.0 / a_(c, c);
    inverse_pivot_(c) = inv_pivot;
    for (int r = c + 1; r < n; ++r) {
      const double l = a_(r, c) * inv_pivot;
      a_(r, c) = l;
      for (int k = c + 1; k < n; ++k) a_(r, k) -= l * a_(c, k);
    }
  }
  // Columns of J^-1 = U^-1 L^-1 P e_j: apply the row swaps to the identity, then two
  // triangular solves per column.
  inverse_.setIdentity(n, n);
  for (int c = 0; c < n; ++c)
    if (pivot_(c) != c) inverse_.row(pivot_(c)).swap(inverse_.row(c));
  for (int j = 0; j < n; ++j) {
    for (int r = 1; r < n; ++r) {
      double s = inverse_(r, j);
      for (int k = 0; k < r; ++k) s -= a_(r, k) * inverse_(k, j);
      inverse_(r, j) = s;
    }
    for (int r = n - 1; r >= 0; --r) {
      double s = inverse_(r, j);
      for (int k = r + 1; k < n; ++k) s -= a_(r, k) * inverse_(k, j);
      inverse_(r, j) = s * inverse_pivot_(r);
    }
  }
  return true;
}

void JacobianInverse::damped_least_squares(const ChannelVector& b, ChannelVector& phi) const {
  const Eigen::JacobiSVD<ChannelMatrix> svd(a_, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const ChannelVector& sigma = svd.singularValues();
  phi.setZero(a_.cols());
  if (sigma.size() == 0 || !(sigma(0) > 0.0)) return;  // J = 0 (or NaN): no direction at all
  const double lambda = s_.pinv_damping * sigma(0);
  // numpy's pinv cut-off, so pinv_damping = 0 is the plain pseudo-inverse
  const double cutoff = 1e-15 * sigma(0);
  const ChannelMatrix& U = svd.matrixU();
  const ChannelMatrix& V = svd.matrixV();
  for (int i = 0; i < sigma.size(); ++i) {
    if (sigma(i) <= cutoff) continue;
    const double gain = sigma(i) / (sigma(i) * sigma(i) + lambda * lambda);
    const double along = U.col(i).dot(b);
    if (std::isfinite(gain)) phi += (gain * along) * V.col(i);
  }
}

}  // namespace nrtrack::nr
