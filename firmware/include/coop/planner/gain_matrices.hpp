#pragma once
// The gains and weights of Params are full matrices, but the paper's (and
// most deployments') are diagonal. Products and factorisations of diagonal
// ones are element-wise: the same entries (the off-diagonal terms add exact
// zeros), at a fraction of the per-call cost of validation and prepare.

#include <cmath>

#include <Eigen/Cholesky>

#include "coop/kinematics/types.hpp"

namespace coop {

/// Every off-diagonal entry is exactly zero (finite entries: validated). One
/// vectorised expression: cheaper than a loop over the entries.
template <typename Scalar, int N>
bool isDiagonal(const Eigen::Matrix<Scalar, N, N>& M) {
  using Matrix = Eigen::Matrix<Scalar, N, N>;
  return (M - Matrix(M.diagonal().asDiagonal())).cwiseAbs().maxCoeff() == Scalar(0);
}

/// W K, element-wise where both are diagonal (`diagonal`: known already).
template <typename Scalar, int N>
Eigen::Matrix<Scalar, N, N> gainProduct(const Eigen::Matrix<Scalar, N, N>& W,
                                        const Eigen::Matrix<Scalar, N, N>& K, bool diagonal) {
  if (diagonal) return W.diagonal().cwiseProduct(K.diagonal()).asDiagonal();
  return W * K;
}

/// W K, element-wise where both are diagonal (finite entries: validated).
template <typename Scalar, int N>
Eigen::Matrix<Scalar, N, N> gainProduct(const Eigen::Matrix<Scalar, N, N>& W,
                                        const Eigen::Matrix<Scalar, N, N>& K) {
  return gainProduct(W, K, isDiagonal(W) && isDiagonal(K));
}

/// U with U^T U = W for a positive definite W (validated): the square roots
/// of the diagonal where `diagonal` (isDiagonal(W)), else Eigen's LLT.
template <typename Scalar, int N>
Eigen::Matrix<Scalar, N, N> upperCholeskyFactor(const Eigen::Matrix<Scalar, N, N>& W,
                                                bool diagonal) {
  if (diagonal) return W.diagonal().cwiseSqrt().asDiagonal();
  return W.llt().matrixU();
}

}  // namespace coop
