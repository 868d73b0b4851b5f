#pragma once
// The damping rule of DESIGN.md for the 6x6 inverse of M = J Gamma^-1 J^T:
// exact while sigma_min(J_obj) >= sigma0, else (M + mu^2 I)^-1 with
// mu^2 = (1 - (sigma_min / sigma0)^2) sigma0^2 = sigma0^2 - sigma_min^2.
// sigma_min^2 = lambda_min(J J^T) comes from shifted inverse iteration, warm-
// started from the previous step's vector: a fixed amount of work per step
// (no eigen-solver whose iteration count depends on the input), and most
// accurate exactly where it matters, near singularities (the convergence
// ratio is lambda_min / lambda_2).

#include <algorithm>
#include <limits>

#include "coop/planner/cholesky.hpp"

namespace coop::detail {

inline constexpr int kSigmaColdIterations = 8;
inline constexpr int kSigmaWarmIterations = 2;

/// Estimates lambda_min(G) for the symmetric positive semi-definite 6x6 G = J J^T.
/// `v` is the iteration vector: on a cold start it is initialised from the
/// inverse's dominant column, and it is updated in place for the next step.
template <typename Scalar>
Scalar smallestEigenvalue(const Mat6<Scalar>& G, Vec6<Scalar>& v, bool cold) {
  // The shift keeps G + shift I positive definite when J is exactly singular.
  const Scalar shift = Scalar(16) * std::numeric_limits<Scalar>::epsilon() * G.trace();
  Mat6<Scalar> S = G;
  S.diagonal().array() += shift;
  FixedCholesky<Scalar, 6> chol;
  chol.compute(S);
  int iterations = kSigmaWarmIterations;
  if (cold || v.squaredNorm() == Scalar(0)) {  // 0: no previous vector (objectDamping)
    // The inverse's largest diagonal entry marks a column close to the
    // smallest eigenvector: (G^-1)_kk = sum_i v_ik^2 / lambda_i.
    Mat6<Scalar> inv = Mat6<Scalar>::Identity();
    chol.forwardSubstitute(inv);
    const Vec6<Scalar> diag = inv.colwise().squaredNorm().transpose();  // (L^-T L^-1)_kk
    int k = 0;
    diag.maxCoeff(&k);
    v = Vec6<Scalar>::Unit(k);
    iterations = kSigmaColdIterations;
  }
  for (int i = 0; i < iterations; ++i) {
    v = chol.solve(v);
    v /= std::max(v.norm(), std::numeric_limits<Scalar>::min());
  }
  return std::max(v.dot(G * v), Scalar(0));
}

/// True where lambda_min(G) > floor for the symmetric 6x6 G (its lower
/// triangle): G - floor I has a Cholesky factor with positive pivots. Cheaper
/// than smallestEigenvalue, whose Rayleigh quotient is never below
/// lambda_min, so where this holds for floor >= sigma0^2 the rule's mu^2 is 0
/// either way.
template <typename Scalar>
bool eigenvaluesExceed(const Mat6<Scalar>& G, Scalar floor) {
  Mat6<Scalar> L;
  return checkedCholesky(G, floor, L);
}

/// mu^2 of the damping rule for a given sigma_min^2.
template <typename Scalar>
Scalar dampingMuSquared(Scalar sigma_min_squared, Scalar sigma0) {
  return std::max(sigma0 * sigma0 - sigma_min_squared, Scalar(0));
}

}  // namespace coop::detail
