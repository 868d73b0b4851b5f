#pragma once
// In-place LU factorisation with partial pivoting and the solve, for the
// polish's kDof-square Schur complement (fast_group_solver.hpp's
// kktNewtonStep), which is neither symmetric nor definite. Fixed work: every
// row swap is carried out, a row with itself where the pivot is already on
// the diagonal, so the instruction count does not depend on the matrix; in
// place, so no second copy on the stack (Eigen's PartialPivLU holds one).

#include <cmath>
#include <limits>
#include <utility>

#include "coop/kinematics/types.hpp"

namespace coop::detail {

/// Solves K x = b; K is overwritten by its LU factors. A zero pivot is
/// replaced by the smallest normal number, so x stays finite where K is
/// singular only if the solve's divisions do (the caller checks x).
template <typename Scalar, int N>
Eigen::Matrix<Scalar, N, 1> luSolveInPlace(Eigen::Matrix<Scalar, N, N>& K,
                                           Eigen::Matrix<Scalar, N, 1> b) {
  for (int j = 0; j < N; ++j) {
    int pivot = j;
    for (int i = j + 1; i < N; ++i) {
      pivot = std::abs(K(i, j)) > std::abs(K(pivot, j)) ? i : pivot;
    }
    for (int c = 0; c < N; ++c) std::swap(K(j, c), K(pivot, c));
    std::swap(b(j), b(pivot));
    const Scalar d = K(j, j);
    const Scalar kept = d == Scalar(0) ? std::numeric_limits<Scalar>::min() : d;
    K(j, j) = kept;
    for (int i = j + 1; i < N; ++i) {
      const Scalar l = K(i, j) / kept;
      K(i, j) = l;
      for (int c = j + 1; c < N; ++c) K(i, c) -= l * K(j, c);
      b(i) -= l * b(j);
    }
  }
  for (int i = N - 1; i >= 0; --i) {
    Scalar s = b(i);
    for (int c = i + 1; c < N; ++c) s -= K(i, c) * b(c);
    b(i) = s / K(i, i);
  }
  return b;
}

}  // namespace coop::detail
