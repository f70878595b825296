// SPDX-License-Identifier: BSD-3-Clause
// The Newton direction phi = J^-1 b: exact for well-conditioned J of any size, the damped
// least-squares path (and its counter flag) for near-singular or non-square J.
#include "jacobian_inverse.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>

#include <gtest/gtest.h>

#include <random>

namespace nrtrack::nr {
namespace {

ChannelMatrix random_matrix(std::mt19937& g, int rows, int cols) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ChannelMatrix m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = u(g) + (i == j ? 3.0 : 0.0);
  return m;
}

TEST(JacobianInverse, SolvesWellConditionedSystemsOfEverySize) {
  std::mt19937 g(2);
  for (int n = 1; n <= kMaxChannels; ++n) {
    for (int trial = 0; trial < 20; ++trial) {
      const ChannelMatrix J = random_matrix(g, n, n);
      const ChannelVector b = random_matrix(g, n, 1);
      JacobianInverse inverse({});
      ChannelVector phi;
      EXPECT_FALSE(inverse.apply(J, b, phi)) << n;
      const Eigen::MatrixXd reference = Eigen::MatrixXd(J).fullPivLu().solve(Eigen::MatrixXd(b));
      EXPECT_LT((Eigen::MatrixXd(phi) - reference).norm(), 1e-12 * (1 + reference.norm())) << n;
      EXPECT_GT(inverse.last_reciprocal_condition(), 1e-3);
    }
  }
}

TEST(JacobianInverse, ReciprocalConditionIsTheOneNormOne) {
  ChannelMatrix J = ChannelMatrix::Zero(4, 4);
  J.diagonal() << 2.0, 1.0, 0.5, 1e-3;
  JacobianInverse inverse({});
  ChannelVector phi, b = ChannelVector::Ones(4);
  inverse.apply(J, b, phi);
  EXPECT_NEAR(inverse.last_reciprocal_condition(), 1e-3 / 2.0, 1e-15);
  J(1, 1) = 0.0;  // exactly singular: damped
  EXPECT_TRUE(inverse.apply(J, b, phi));
  EXPECT_TRUE(phi.allFinite());
}

TEST(JacobianInverse, NearSingularUsesTheDampedPseudoInverse) {
  // Rank 3 up to 1e-9: the plain inverse would return gains ~1e9 along the weak direction.
  std::mt19937 g(4);
  ChannelMatrix J = random_matrix(g, 4, 4);
  J.row(3) = J.row(0) + 1e-9 * J.row(1);
  const ChannelVector b = random_matrix(g, 4, 1);
  JacobianInverseSettings s;
  s.singular_threshold = 1e-6;
  s.pinv_damping = 1e-3;
  JacobianInverse inverse(s);
  ChannelVector phi;
  EXPECT_TRUE(inverse.apply(J, b, phi));
  // The damped solution: V diag(sigma / (sigma^2 + lambda^2)) U^T b.
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(J), Eigen::ComputeFullU | Eigen::ComputeFullV);
  const double lambda = 1e-3 * svd.singularValues()(0);
  Eigen::VectorXd expected = Eigen::VectorXd::Zero(4);
  for (int i = 0; i < 4; ++i) {
    const double sv = svd.singularValues()(i);
    expected += sv / (sv * sv + lambda * lambda) * svd.matrixU().col(i).dot(Eigen::VectorXd(b)) *
                svd.matrixV().col(i);
  }
  EXPECT_LT((Eigen::VectorXd(phi) - expected).norm(), 1e-9 * expected.norm());
  EXPECT_LT(phi.norm(), 1.0 / (2.0 * lambda) * b.norm());
}

TEST(JacobianInverse, NonSquareGoesThroughTheSvd) {
  std::mt19937 g(6);
  const ChannelMatrix J = random_matrix(g, 3, 4);
  const ChannelVector b = random_matrix(g, 3, 1);
  JacobianInverseSettings s;
  s.pinv_damping = 0.0;  // plain minimum-norm least squares
  JacobianInverse inverse(s);
  ChannelVector phi;
  EXPECT_TRUE(inverse.apply(J, b, phi));
  ASSERT_EQ(phi.size(), 4);
  EXPECT_LT((J * phi - b).norm(), 1e-12);  // full row rank: solved exactly
}

TEST(JacobianInverse, RegularizationAddsToTheDiagonal) {
  std::mt19937 g(8);
  const ChannelMatrix J = random_matrix(g, 4, 4);
  const ChannelVector b = random_matrix(g, 4, 1);
  JacobianInverseSettings s;
  s.regularization = 0.1;
  JacobianInverse inverse(s);
  ChannelVector phi;
  inverse.apply(J, b, phi);
  const Eigen::Matrix4d shifted = Eigen::Matrix4d(J) + 0.1 * Eigen::Matrix4d::Identity();
  EXPECT_LT((shifted * Eigen::Vector4d(phi) - Eigen::Vector4d(b)).norm(), 1e-12);
}

}  // namespace
}  // namespace nrtrack::nr
