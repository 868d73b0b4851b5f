#pragma once
// The gains and weights of Params are full matrices, but the paper's (and
// most deployments') are diagonal. Products and factorisations of diagonal
// ones are element-wise: the same entries (the off-diagonal terms add exact
// zeros), at a fraction of the per-call cost of validation and prepare.

#include <cmath>

#include "coop/kinematics/types.hpp"

namespace coop {

/// Every off-diagonal entry is exactly zero.
template <typename Scalar, int N>
bool isDiagonal(const Eigen::Matrix<Scalar, N, N>& M) {
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < N; ++i) {
      if (i != j && M(i, j) != Scalar(0)) return false;
    }
  }
  return true;
}

/// W K, element-wise where both are diagonal (finite entries: validated).
template <typename Scalar, int N>
Eigen::Matrix<Scalar, N, N> gainProduct(const Eigen::Matrix<Scalar, N, N>& W,
                                        const Eigen::Matrix<Scalar, N, N>& K) {
  if (isDiagonal(W) && isDiagonal(K)) {
    return W.diagonal().cwiseProduct(K.diagonal()).asDiagonal();
  }
  return W * K;
}

}  // namespace coop
