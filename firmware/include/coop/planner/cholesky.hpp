#pragma once
// Fixed-size Cholesky factorisation and triangular solves for the planner's
// 6x6 and 7x7 systems. Sizes are compile-time, there are no blocking paths or
// pivoting decisions, so each call runs the same instructions, and every loop
// is unrolled (the bounds are compile-time: 11-20 % fewer instructions per
// planner call than GCC's own choice); Eigen's LLT
// routes matrix right-hand sides through its blocked solvers, which is several
// times slower at these sizes.

#include <algorithm>
#include <cmath>
#include <limits>

#include "coop/kinematics/types.hpp"

// Full unrolling of the fixed-size loops (fewer instructions, more code).
// Flash-constrained builds define COOP_PLANNER_COMPACT to keep GCC's choice,
// except in the factorisation (COOP_UNROLL_ALWAYS): rolled, its triangular
// loops took 4x the instructions (787 against 193 per 7x7 factorisation on
// the M7, -O2), and unrolled they cost about 1 KB of flash.
#define COOP_UNROLL_ALWAYS _Pragma("GCC unroll 8")
#if defined(COOP_PLANNER_COMPACT)
#define COOP_UNROLL
#else
#define COOP_UNROLL COOP_UNROLL_ALWAYS
#endif

// The triangular solves' loops over the rows are unrolled in every build;
// in the flash-constrained ones each solve is out of line, one copy per size
// (their right-hand-side columns stay a loop): inlined and rolled, as
// before, the M7's cycle took 6 % more instructions in 120 B more flash
// (measured 2026-12-25).
#if defined(COOP_PLANNER_COMPACT)
#define COOP_SUBSTITUTION_LINKAGE __attribute__((noinline))
#else
#define COOP_SUBSTITUTION_LINKAGE
#endif

namespace coop {

/// A = L L^T for a symmetric positive definite N x N matrix (only its lower
/// triangle is read). A pivot that rounding makes non-positive is floored at
/// the smallest normal number, so the factor stays finite.
template <typename Scalar, int N>
class FixedCholesky {
 public:
  using Matrix = Eigen::Matrix<Scalar, N, N>;
  using Vector = Eigen::Matrix<Scalar, N, 1>;

  void compute(const Matrix& A) {
    COOP_UNROLL_ALWAYS
    for (int j = 0; j < N; ++j) {
      Scalar d = A(j, j);
      COOP_UNROLL_ALWAYS
      for (int k = 0; k < j; ++k) d -= L_(j, k) * L_(j, k);
      d = std::sqrt(std::max(d, std::numeric_limits<Scalar>::min()));
      L_(j, j) = d;
      inv_diag_(j) = Scalar(1) / d;
      COOP_UNROLL_ALWAYS
      for (int i = j + 1; i < N; ++i) {
        Scalar s = A(i, j);
        COOP_UNROLL_ALWAYS
        for (int k = 0; k < j; ++k) s -= L_(i, k) * L_(j, k);
        L_(i, j) = s * inv_diag_(j);
      }
    }
  }

  /// x := L^-1 x, for each column of x.
  template <int Cols>
  COOP_SUBSTITUTION_LINKAGE void forwardSubstitute(Eigen::Matrix<Scalar, N, Cols>& x) const {
    static_assert(Cols > 0, "a fixed number of right-hand sides");
    COOP_UNROLL
    for (int c = 0; c < Cols; ++c) {
      COOP_UNROLL_ALWAYS
      for (int i = 0; i < N; ++i) {
        Scalar s = x(i, c);
        COOP_UNROLL_ALWAYS
        for (int k = 0; k < i; ++k) s -= L_(i, k) * x(k, c);
        x(i, c) = s * inv_diag_(i);
      }
    }
  }

  /// x := L^-T x.
  COOP_SUBSTITUTION_LINKAGE void backSubstitute(Vector& x) const {
    COOP_UNROLL_ALWAYS
    for (int i = N - 1; i >= 0; --i) {
      Scalar s = x(i);
      COOP_UNROLL_ALWAYS
      for (int k = i + 1; k < N; ++k) s -= L_(k, i) * x(k);
      x(i) = s * inv_diag_(i);
    }
  }

  /// Solves A x = b.
  Vector solve(const Vector& b) const {
    Vector x = b;
    forwardSubstitute(x);
    backSubstitute(x);
    return x;
  }

  const Matrix& matrixL() const { return L_; }  ///< lower triangle holds L

 private:
  Matrix L_ = Matrix::Zero();
  Vector inv_diag_ = Vector::Zero();
};

#if defined(COOP_PLANNER_COMPACT)
namespace detail {
/// Column r of A dotted with column c of B (K rows each) in Eigen's order with
/// its unrolling off (the first product, then each next one added: the same
/// bits), unrolled: the flash-constrained images' form of the small products
/// below, where Eigen's own loop spent 4 of its 7 instructions per product
/// on the loop (measured 2026-12-25).
template <int K, typename ADerived, typename BDerived>
[[gnu::always_inline]] inline typename ADerived::Scalar columnDot(const ADerived& A, int r,
                                                                  const BDerived& B, int c) {
  typename ADerived::Scalar g = A(0, r) * B(0, c);
  COOP_UNROLL_ALWAYS
  for (int k = 1; k < K; ++k) g += A(k, r) * B(k, c);
  return g;
}
}  // namespace detail
#endif

/// lower(H.topLeft(N, N)) += R^T R (kAdd) or = R^T R, for an M x N block R
/// (the upper triangle is not touched).
template <typename Scalar, int M, int N, bool kAdd, typename RDerived, typename HDerived>
void gramLower(const Eigen::MatrixBase<RDerived>& R, Eigen::MatrixBase<HDerived>& H) {
  static_assert(RDerived::RowsAtCompileTime == M && RDerived::ColsAtCompileTime == N, "block size");
#if defined(COOP_PLANNER_COMPACT)
  // Scalar FPUs (the Cortex-M builds): R is read in place, a copy would only
  // add loads and stores.
  const RDerived& B = R.derived();
#else
  // A contiguous copy, coefficient by coefficient, so that the dot products
  // vectorise (also when R is a transpose); coefficient-wise because Eigen's
  // debug-build aliasing check on a copy from a transpose trips GCC 12's
  // -Wmaybe-uninitialized (a false positive).
  Eigen::Matrix<Scalar, M, N> B;
  COOP_UNROLL
  for (int c = 0; c < N; ++c) {
    COOP_UNROLL
    for (int r = 0; r < M; ++r) B(r, c) = R(r, c);
  }
#endif
  COOP_UNROLL
  for (int c = 0; c < N; ++c) {
    COOP_UNROLL
    for (int r = c; r < N; ++r) {
#if defined(COOP_PLANNER_COMPACT)
      const Scalar g = detail::columnDot<M>(B, r, B, c);
#else
      const Scalar g = B.col(r).dot(B.col(c));
#endif
      if constexpr (kAdd) {
        H(r, c) += g;
      } else {
        H(r, c) = g;
      }
    }
  }
}

/// H += A^T B for K x N matrices A and B (H N x N, every entry): in the
/// flash-constrained images an unrolled columnDot per entry (Eigen's lazy
/// product, never unrolled there, spent most of its instructions on its
/// loops); the host keeps Eigen's product.
template <typename Scalar, int K, int N>
void addTransposedProduct(const Eigen::Matrix<Scalar, K, N>& A,
                          const Eigen::Matrix<Scalar, K, N>& B, Eigen::Matrix<Scalar, N, N>& H) {
#if defined(COOP_PLANNER_COMPACT)
  for (int c = 0; c < N; ++c) {
    for (int r = 0; r < N; ++r) H(r, c) += detail::columnDot<K>(A, r, B, c);
  }
#else
  H.noalias() += A.transpose() * B;
#endif
}

/// lower(H.topLeft(N, N)) += R^T R for an M x N block R.
template <typename Scalar, int M, int N, typename RDerived, typename HDerived>
void addGramLower(const Eigen::MatrixBase<RDerived>& R, Eigen::MatrixBase<HDerived>& H) {
  gramLower<Scalar, M, N, true>(R, H);
}

/// lower(H.topLeft(N, N)) = R^T R for an M x N block R (no zeroing first).
template <typename Scalar, int M, int N, typename RDerived, typename HDerived>
void setGramLower(const Eigen::MatrixBase<RDerived>& R, Eigen::MatrixBase<HDerived>& H) {
  gramLower<Scalar, M, N, false>(R, H);
}

/// L := the Cholesky factor of A - shift I (A's lower triangle read, L's
/// lower triangle written), or false at the first pivot that is not
/// positive: whether A - shift I is positive definite. Not FixedCholesky,
/// which floors its pivots to keep the factor finite, nor Eigen::LLT, a
/// large instantiation per size in every planner instance file.
template <typename Scalar, int N>
bool checkedCholesky(const Eigen::Matrix<Scalar, N, N>& A, Scalar shift,
                     Eigen::Matrix<Scalar, N, N>& L) {
  for (int j = 0; j < N; ++j) {
    Scalar pivot = A(j, j) - shift;
    for (int k = 0; k < j; ++k) pivot -= L(j, k) * L(j, k);
    if (!(pivot > Scalar(0))) return false;
    L(j, j) = std::sqrt(pivot);
    for (int i = j + 1; i < N; ++i) {
      Scalar v = A(i, j);
      for (int k = 0; k < j; ++k) v -= L(i, k) * L(j, k);
      L(i, j) = v / L(j, j);
    }
  }
  return true;
}

}  // namespace coop
