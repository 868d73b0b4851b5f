// LocalOptim's flow trial (fast_solver.hpp, flowTrialStep): one implicit
// Euler step d = (H + A / t)^-1 b of the flow A d' = b - H d of P's quadratic
// model, accepted only where H + A / t is safely positive definite and d
// inside the trust region; and the modified Newton factorisation it solves
// with (modified_newton.hpp).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <random>

#include "coop/planner/fast_solver.hpp"

namespace coop::detail {
namespace {

using Mat7 = Eigen::Matrix<double, 7, 7>;
using Vec7 = Eigen::Matrix<double, 7, 1>;

Mat7 randomSymmetric(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat7 m;
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) m(i, j) = u(rng);
  }
  return 0.5 * (m + m.transpose());
}

// A well-conditioned SPD matrix, as A_e is.
Mat7 randomSpd(std::mt19937& rng) {
  const Mat7 r = randomSymmetric(rng);
  return r * r.transpose() + Mat7::Identity();
}

Vec7 randomVector(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec7 v;
  for (int i = 0; i < 7; ++i) v(i) = u(rng);
  return v;
}

TEST(ModifiedNewtonSolve, IsTheNewtonStepWhereHIsPositiveDefinite) {
  std::mt19937 rng(7);
  for (int n = 0; n < 50; ++n) {
    const Mat7 H = randomSpd(rng);
    const Vec7 b = randomVector(rng);
    bool modified = true;
    const Vec7 x = modifiedNewtonSolve<double, 7>(H, b, modified);
    EXPECT_FALSE(modified);
    EXPECT_LT((H * x - b).norm(), 1e-12 * b.norm() * H.norm());
  }
}

TEST(ModifiedNewtonSolve, DescendsWhereHIsIndefinite) {
  std::mt19937 rng(11);
  for (int n = 0; n < 50; ++n) {
    const Mat7 H = randomSymmetric(rng) - 0.5 * Mat7::Identity();
    const Vec7 b = randomVector(rng);  // b = -grad P: a descent step has b . x > 0
    bool modified = false;
    const Vec7 x = modifiedNewtonSolve<double, 7>(H, b, modified);
    Eigen::SelfAdjointEigenSolver<Mat7> eig(H);
    if (eig.eigenvalues().minCoeff() < 0.0) {
      EXPECT_TRUE(modified);
    }
    EXPECT_GT(b.dot(x), 0.0);
  }
}

TEST(FlowTrialStep, SolvesTheImplicitEulerStepOfTheModelFlow) {
  std::mt19937 rng(3);
  int accepted = 0;
  for (int n = 0; n < 100; ++n) {
    const Mat7 A = randomSpd(rng);
    // |R|_2 <= 7 for entries in [-1, 1]: H is SPD, and so is H + A / t.
    const Mat7 H = randomSymmetric(rng) + 8.0 * Mat7::Identity();
    const Vec7 b = randomVector(rng);
    const double t = 0.05 + 0.01 * n;
    Vec7 d;
    const bool ok = flowTrialStep<double, 7>(H, A, b, t, 1e6, d);
    const Mat7 M = H + A / t;
    EXPECT_TRUE(ok) << "case " << n;
    EXPECT_LT((M * d - b).norm(), 1e-12 * b.norm() * M.norm()) << "case " << n;
    accepted += ok ? 1 : 0;
  }
  EXPECT_EQ(accepted, 100);
}

TEST(FlowTrialStep, IsTheGaussNewtonStepsFractionForShortTimes) {
  std::mt19937 rng(5);
  for (int n = 0; n < 20; ++n) {
    const Mat7 A = randomSpd(rng);
    const Mat7 H = randomSymmetric(rng);
    const Vec7 b = randomVector(rng);
    const Vec7 gauss = A.ldlt().solve(b);
    for (const double t : {1e-3, 1e-5}) {
      Vec7 d;
      ASSERT_TRUE((flowTrialStep<double, 7>(H, A, b, t, 1e6, d)));
      // d = sum_k (-t A^-1 H)^k t A^-1 b: the first two terms, and the
      // third bounds the rest (t |A^-1 H| <= 1/2 here: A >= I, |H| <= 7).
      const Vec7 first = t * gauss;
      const Vec7 second = -t * A.ldlt().solve(Vec7(H * first));
      const Vec7 third = -t * A.ldlt().solve(Vec7(H * second));
      EXPECT_LT((d - first - second).norm(), 2.0 * third.norm() + 1e-14 * first.norm())
          << "case " << n << ", t " << t;
      EXPECT_LT((d - first).norm(), 2.0 * second.norm() + 1e-14 * first.norm());
    }
  }
}

TEST(FlowTrialStep, RefusesAModelThatIsNotPositiveDefinite) {
  // H = diag(-3, 1, ..., 1), A = I: H + A / t has the pivot 1 / t - 3,
  // negative for t > 1/3 and positive below.
  Mat7 H = Mat7::Identity();
  H(0, 0) = -3.0;
  const Mat7 A = Mat7::Identity();
  const Vec7 b = Vec7::Ones();
  Vec7 d;
  EXPECT_FALSE((flowTrialStep<double, 7>(H, A, b, 0.5, 1e6, d)));
  EXPECT_FALSE((flowTrialStep<double, 7>(H, A, b, 1.0 / 3.0, 1e6, d)));
  ASSERT_TRUE((flowTrialStep<double, 7>(H, A, b, 0.25, 1e6, d)));
  // Diagonal: d_i = b_i / (h_i + 1 / t) exactly as the model flow's implicit step.
  EXPECT_NEAR(d(0), 1.0 / (-3.0 + 4.0), 1e-15);
  EXPECT_NEAR(d(1), 1.0 / (1.0 + 4.0), 1e-15);
}

TEST(FlowTrialStep, RefusesAStepOutsideTheTrustRegion) {
  const Mat7 H = Mat7::Identity();
  const Mat7 A = Mat7::Identity();
  Vec7 b = Vec7::Zero();
  b(3) = 1.0;
  Vec7 d;
  // d = b / (1 + 1 / t) = 0.5 b at t = 1.
  EXPECT_TRUE((flowTrialStep<double, 7>(H, A, b, 1.0, 0.5, d)));
  EXPECT_DOUBLE_EQ(d(3), 0.5);
  EXPECT_FALSE((flowTrialStep<double, 7>(H, A, b, 1.0, 0.49, d)));
}

TEST(FlowTrialStep, RefusesNonFiniteInput) {
  Mat7 H = Mat7::Identity();
  const Mat7 A = Mat7::Identity();
  Vec7 b = Vec7::Ones();
  b(2) = std::numeric_limits<double>::quiet_NaN();
  Vec7 d;
  EXPECT_FALSE((flowTrialStep<double, 7>(H, A, b, 1.0, 1e6, d)));
  b(2) = 1.0;
  H(4, 2) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE((flowTrialStep<double, 7>(H, A, b, 1.0, 1e6, d)));
}

}  // namespace
}  // namespace coop::detail
