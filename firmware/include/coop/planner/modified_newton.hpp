#pragma once
// The Newton step of the fast LocalOptim where the Hessian H of P is not
// positive definite: H = L D L^T factored without pivoting, every pivot d
// replaced by max(|d|, delta) (delta = 1e-6 max |H_jj|). Where H is positive
// definite with pivots above delta this is exactly the Newton step; elsewhere
// it solves with a positive definite modification of H (the simplest form of
// Gill and Murray's modified Cholesky), so the step always descends on P and
// turns away from directions of negative curvature instead of towards a
// saddle. Fixed size and fixed work: no pivoting decisions, every loop runs.

#include <algorithm>
#include <cmath>
#include <limits>

#include "coop/kinematics/types.hpp"
#include "coop/planner/cholesky.hpp"  // COOP_UNROLL

namespace coop::detail {

/// Solves (L |D| L^T) x = b for the modified factorisation of the symmetric H
/// (only its lower triangle is read). `modified` tells whether some pivot
/// was changed (H not safely positive definite).
template <typename Scalar, int N>
Eigen::Matrix<Scalar, N, 1> modifiedNewtonSolve(const Eigen::Matrix<Scalar, N, N>& H,
                                                const Eigen::Matrix<Scalar, N, 1>& b,
                                                bool& modified) {
  // L unit lower triangular, d the kept pivots, and C(i, k) = L(i, k) d(k):
  // the numerator L(i, k) is divided from, kept, so that each update term is
  // one product instead of two.
  Eigen::Matrix<Scalar, N, N> L = Eigen::Matrix<Scalar, N, N>::Identity();
  Eigen::Matrix<Scalar, N, N> C;
  Eigen::Matrix<Scalar, N, 1> d;
  const Scalar delta = Scalar(1e-6) * std::max(H.diagonal().cwiseAbs().maxCoeff(),
                                               std::numeric_limits<Scalar>::min());
  modified = false;
  COOP_UNROLL
  for (int j = 0; j < N; ++j) {
    Scalar dj = H(j, j);
    COOP_UNROLL
    for (int k = 0; k < j; ++k) dj -= L(j, k) * C(j, k);
    const Scalar kept = std::max(std::abs(dj), delta);
    modified = modified || !(dj >= delta);
    d(j) = kept;
    COOP_UNROLL
    for (int i = j + 1; i < N; ++i) {
      Scalar s = H(i, j);
      COOP_UNROLL
      for (int k = 0; k < j; ++k) s -= L(i, k) * C(j, k);
      C(i, j) = s;
      L(i, j) = s / kept;
    }
  }
  Eigen::Matrix<Scalar, N, 1> x = b;
  COOP_UNROLL
  for (int i = 0; i < N; ++i) {
    COOP_UNROLL
    for (int k = 0; k < i; ++k) x(i) -= L(i, k) * x(k);
  }
  COOP_UNROLL
  for (int i = 0; i < N; ++i) x(i) /= d(i);
  COOP_UNROLL
  for (int i = N - 1; i >= 0; --i) {
    COOP_UNROLL
    for (int k = i + 1; k < N; ++k) x(i) -= L(k, i) * x(k);
  }
  return x;
}

}  // namespace coop::detail
