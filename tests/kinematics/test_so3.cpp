#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coop/kinematics.hpp"

namespace coop {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3<double> randomAxis(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vec3<double>(n(rng), n(rng), n(rng)).normalized();
}

TEST(So3, LogInvertsExpFromTinyAnglesToAlmostPi) {
  std::mt19937 rng(1);
  double worst = 0.0;
  // Angles spread logarithmically from 1e-9 to pi - 1e-6, and linearly near pi.
  for (int k = 0; k <= 400; ++k) {
    const double angle =
        k < 300 ? 1e-9 * std::pow((kPi - 1e-6) / 1e-9, k / 299.0) : kPi - 1e-6 - (400 - k) * 1e-3;
    const Vec3<double> w = angle * randomAxis(rng);
    const Vec3<double> back = logSO3(expSO3(w));
    worst = std::max(worst, (back - w).norm() / std::max(angle, 1e-300) * angle);
    EXPECT_LT((back - w).norm(), 1e-9 * std::max(1.0, angle)) << "angle " << angle;
  }
  RecordProperty("worst_abs_error", std::to_string(worst));
}

TEST(So3, ExpIsARotation) {
  std::mt19937 rng(2);
  for (double angle : {0.0, 1e-12, 1e-4, 0.5, 2.0, kPi}) {
    const Mat3<double> R = expSO3<double>(angle * randomAxis(rng));
    EXPECT_LT((R * R.transpose() - Mat3<double>::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  }
}

TEST(So3, LogAtExactlyPiGivesAngleAndAxis) {
  const Vec3<double> axis = Vec3<double>(1, 2, 3).normalized();
  const Mat3<double> R = 2.0 * axis * axis.transpose() - Mat3<double>::Identity();  // pi turn
  const Vec3<double> w = logSO3(R);
  EXPECT_NEAR(w.norm(), kPi, 1e-12);
  EXPECT_NEAR(std::abs(w.normalized().dot(axis)), 1.0, 1e-12);
}

TEST(So3, LogMatchesEigenAngleAxis) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, kPi);
  for (int n = 0; n < 1000; ++n) {
    const Eigen::AngleAxisd aa(u(rng), randomAxis(rng));
    const Vec3<double> w = logSO3(aa.toRotationMatrix());
    EXPECT_LT((w - aa.angle() * aa.axis()).norm(), 1e-9);
  }
}

TEST(So3, QuaternionRoundTripKeepsWNonNegative) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, kPi);
  for (int n = 0; n < 500; ++n) {
    const Mat3<double> R = expSO3<double>(u(rng) * randomAxis(rng));
    const Quat<double> q = quaternionFromRotation(R);
    EXPECT_GE(q.w(), 0.0);
    EXPECT_NEAR(q.norm(), 1.0, 1e-14);
    EXPECT_LT((rotationFromQuaternion(q) - R).norm(), 1e-12);
  }
}

TEST(PoseError, IsZeroForEqualPoses) {
  Transform<double> T;
  T.R = expSO3(Vec3<double>(0.4, -1.0, 0.2));
  T.p = Vec3<double>(0.3, 0.1, 0.5);
  EXPECT_LT(poseError(T, T).norm(), 1e-15);
}

TEST(PoseError, SignPointsFromActualToDesired) {
  Transform<double> actual;
  actual.R = expSO3(Vec3<double>(0.1, 0.2, 0.3));
  actual.p = Vec3<double>(0.3, 0.1, 0.5);
  const Vec3<double> dp(0.01, -0.02, 0.03);
  const Vec3<double> dw(0.02, 0.01, -0.03);  // base-frame rotation increment
  Transform<double> desired;
  desired.R = expSO3(dw) * actual.R;
  desired.p = actual.p + dp;
  const Vec6<double> e = poseError(desired, actual);
  EXPECT_LT((e.head<3>() - dp).norm(), 1e-15);
  EXPECT_LT((e.tail<3>() - dw).norm(), 1e-12);
  // Swapping the poses flips the sign.
  EXPECT_LT((poseError(actual, desired) + e).norm(), 1e-12);
}

}  // namespace
}  // namespace coop
