#pragma once
// The gains and weights of Params are full matrices, but the paper's (and
// most deployments') are diagonal. Products and factorisations of diagonal
// ones are element-wise: the same entries (the off-diagonal terms add exact
// zeros), at a fraction of the per-call cost of validation and prepare.

#include <cmath>

#include <Eigen/Cholesky>

#include "coop/kinematics/types.hpp"
#include "coop/planner/params.hpp"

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

/// Which of the parameters' gains and weights are diagonal: worked out once
/// per planner call (gainShape, in validation) and handed on to
/// gainWeightedParams and prepare(), instead of each testing the same
/// matrices again (each test reads every entry).
struct GainShape {
  bool W1 = false;
  bool K_trp = false;
  bool W_obs = false;
  bool W3 = false;
  bool K_mpb = false;
};

/// The shape of p (finite entries: validated).
template <typename Scalar, typename Model>
GainShape gainShape(const Params<Scalar, Model>& p) {
  GainShape s;
  s.W1 = isDiagonal(p.W1);
  s.K_trp = isDiagonal(p.K_trp);
  s.W_obs = isDiagonal(p.W_obs);
  s.W3 = isDiagonal(p.W3);
  s.K_mpb = isDiagonal(p.K_mpb);
  return s;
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
