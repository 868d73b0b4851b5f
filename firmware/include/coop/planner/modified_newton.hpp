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

// The factorisation's code: one copy in modifiedNewtonSolve in the
// flash-constrained builds; out of line on the host, where inlined into the
// fast LocalOptim's loop its registers spilled (0.6 % more instructions).
// Its loops are unrolled in every build (COOP_UNROLL_ALWAYS), as
// FixedCholesky's: rolled, the images spent 2 % more of the M7's cycle on
// them, for 732 B less flash (measured 2026-12-25). The solves stay rolled
// there: unrolled they would not fit the 64 KiB.
#if defined(COOP_PLANNER_COMPACT)
#define COOP_LDL_FACTOR [[gnu::always_inline]]
#else
#define COOP_LDL_FACTOR [[gnu::noinline]]
#endif

namespace coop::detail {

/// The modified factorisation L |D| L^T of a symmetric H (only its lower
/// triangle is read) and solves with it; kept where a later right-hand side
/// is solved with the same H (the fast LocalOptim's chord exit).
template <typename Scalar, int N>
class ModifiedLdl {
 public:
  using Matrix = Eigen::Matrix<Scalar, N, N>;
  using Vector = Eigen::Matrix<Scalar, N, 1>;

  /// Factors H; returns whether some pivot was changed (H not safely
  /// positive definite).
  COOP_LDL_FACTOR bool factor(const Matrix& H) {
    // L unit lower triangular, d the kept pivots, and C(i, k) = L(i, k) d(k):
    // the numerator L(i, k) is divided from, kept, so that each update term
    // is one product instead of two.
    Matrix C;
    const Scalar delta = Scalar(1e-6) * std::max(H.diagonal().cwiseAbs().maxCoeff(),
                                                 std::numeric_limits<Scalar>::min());
    bool modified = false;
    COOP_UNROLL_ALWAYS
    for (int j = 0; j < N; ++j) {
      Scalar dj = H(j, j);
      COOP_UNROLL_ALWAYS
      for (int k = 0; k < j; ++k) dj -= L_(j, k) * C(j, k);
      const Scalar kept = std::max(std::abs(dj), delta);
      modified = modified || !(dj >= delta);
      d_(j) = kept;
      COOP_UNROLL_ALWAYS
      for (int i = j + 1; i < N; ++i) {
        Scalar s = H(i, j);
        COOP_UNROLL_ALWAYS
        for (int k = 0; k < j; ++k) s -= L_(i, k) * C(j, k);
        C(i, j) = s;
        L_(i, j) = s / kept;
      }
    }
    return modified;
  }

  /// The factorisation of the identity.
  void setIdentity() {
    L_.setIdentity();
    d_.setOnes();
  }

  /// x = (L |D| L^T)^-1 b.
  [[gnu::always_inline]] Vector solve(const Vector& b) const {
    Vector x = b;
    COOP_UNROLL
    for (int i = 0; i < N; ++i) {
      COOP_UNROLL
      for (int k = 0; k < i; ++k) x(i) -= L_(i, k) * x(k);
    }
    COOP_UNROLL
    for (int i = 0; i < N; ++i) x(i) /= d_(i);
    COOP_UNROLL
    for (int i = N - 1; i >= 0; --i) {
      COOP_UNROLL
      for (int k = i + 1; k < N; ++k) x(i) -= L_(k, i) * x(k);
    }
    return x;
  }

 private:
  Matrix L_;  ///< strictly lower part used (the unit diagonal is implied)
  Vector d_;
};

/// Solves (L |D| L^T) x = b for the modified factorisation of the symmetric H
/// (only its lower triangle is read). `modified` tells whether some pivot
/// was changed (H not safely positive definite).
template <typename Scalar, int N>
Eigen::Matrix<Scalar, N, 1> modifiedNewtonSolve(const Eigen::Matrix<Scalar, N, N>& H,
                                                const Eigen::Matrix<Scalar, N, 1>& b,
                                                bool& modified) {
  ModifiedLdl<Scalar, N> ldl;
  modified = ldl.factor(H);
  return ldl.solve(b);
}

}  // namespace coop::detail
