#include <gtest/gtest.h>

#include <random>

#include "coop/kinematics.hpp"

namespace coop {
namespace {

Transform<double> pose(const Vec3<double>& w, const Vec3<double>& p) {
  Transform<double> t;
  t.R = expSO3(w);
  t.p = p;
  return t;
}

TEST(PoseMean, OfTwoRotationsIsTheSlerpMidpoint) {
  std::mt19937 rng(9);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Transform<double> a = pose(Vec3<double>(n(rng), n(rng), n(rng)).normalized() * 1.2,
                                     Vec3<double>(n(rng), n(rng), n(rng)));
    const Transform<double> b = pose(Vec3<double>(n(rng), n(rng), n(rng)).normalized() * 0.8,
                                     Vec3<double>(n(rng), n(rng), n(rng)));
    PoseSet<double, 4> set;
    ASSERT_EQ(set.push(a), Status::kOk);
    ASSERT_EQ(set.push(b), Status::kOk);
    Transform<double> mean;
    ASSERT_EQ(poseMean(set, mean), Status::kOk);
    const Quat<double> qa(a.R);
    const Quat<double> qb(b.R);
    const Mat3<double> mid = qa.slerp(0.5, qb).toRotationMatrix();
    EXPECT_LT((mean.R - mid).norm(), 1e-9);
    EXPECT_LT((mean.p - 0.5 * (a.p + b.p)).norm(), 1e-15);
  }
}

TEST(PoseMean, DoesNotDependOnQuaternionSign) {
  // The same rotation given as q and -q must count as the same rotation:
  // build M directly from both signs through rotation matrices of q and -q.
  const Transform<double> a = pose(Vec3<double>(0.0, 0.0, 3.0), Vec3<double>::Zero());
  const Transform<double> b = pose(Vec3<double>(0.0, 0.0, -3.0), Vec3<double>::Zero());
  // a and b are 2*pi - 6 = 0.283 rad apart through the pi seam; the mean lies at pi.
  PoseSet<double, 2> set;
  ASSERT_EQ(set.push(a), Status::kOk);
  ASSERT_EQ(set.push(b), Status::kOk);
  Transform<double> mean;
  ASSERT_EQ(poseMean(set, mean), Status::kOk);
  const Vec3<double> w = logSO3(mean.R);
  EXPECT_NEAR(std::abs(w.z()), 3.14159265358979, 1e-9);
  // Swapping the order changes nothing.
  PoseSet<double, 2> swapped;
  ASSERT_EQ(swapped.push(b), Status::kOk);
  ASSERT_EQ(swapped.push(a), Status::kOk);
  Transform<double> mean2;
  ASSERT_EQ(poseMean(swapped, mean2), Status::kOk);
  EXPECT_LT((mean.R - mean2.R).norm(), 1e-12);
}

TEST(PoseMean, OfIdenticalPosesIsThatPose) {
  const Transform<double> a = pose(Vec3<double>(0.3, -0.7, 0.2), Vec3<double>(0.4, 0.0, 0.5));
  PoseSet<double, 8> set;
  for (int i = 0; i < 5; ++i) ASSERT_EQ(set.push(a, 0.5 + i), Status::kOk);
  Transform<double> mean;
  ASSERT_EQ(poseMean(set, mean), Status::kOk);
  EXPECT_LT((mean.R - a.R).norm(), 1e-12);
  EXPECT_LT((mean.p - a.p).norm(), 1e-15);
}

TEST(PoseMean, WeightsPullTheMean) {
  const Transform<double> a = pose(Vec3<double>::Zero(), Vec3<double>(0, 0, 0));
  const Transform<double> b = pose(Vec3<double>(0, 0, 0.6), Vec3<double>(1, 0, 0));
  PoseSet<double, 2> set;
  ASSERT_EQ(set.push(a, 3.0), Status::kOk);
  ASSERT_EQ(set.push(b, 1.0), Status::kOk);
  Transform<double> mean;
  ASSERT_EQ(poseMean(set, mean), Status::kOk);
  EXPECT_NEAR(mean.p.x(), 0.25, 1e-15);
  const double angle = logSO3(mean.R).z();
  EXPECT_GT(angle, 0.0);
  EXPECT_LT(angle, 0.3);  // closer to a
}

TEST(PoseMean, RejectsBadInputAndLeavesTheOutputAlone) {
  const Transform<double> a = pose(Vec3<double>::Zero(), Vec3<double>(1, 2, 3));
  Transform<double> mean = a;
  PoseSet<double, 2> empty;
  EXPECT_EQ(poseMean(empty, mean), Status::kInvalidArgument);
  PoseSet<double, 2> full;
  ASSERT_EQ(full.push(a), Status::kOk);
  ASSERT_EQ(full.push(a), Status::kOk);
  EXPECT_EQ(full.push(a), Status::kCapacityExceeded);
  PoseSet<double, 2> nan;
  Transform<double> bad = a;
  bad.p.x() = std::numeric_limits<double>::quiet_NaN();
  ASSERT_EQ(nan.push(bad), Status::kOk);
  EXPECT_EQ(poseMean(nan, mean), Status::kNonFinite);
  PoseSet<double, 2> zero_weight;
  ASSERT_EQ(zero_weight.push(a, 0.0), Status::kOk);
  EXPECT_EQ(poseMean(zero_weight, mean), Status::kInvalidArgument);
  // Two rotations half a turn apart have no unique mean.
  PoseSet<double, 2> antipodal;
  ASSERT_EQ(antipodal.push(pose(Vec3<double>::Zero(), Vec3<double>::Zero())), Status::kOk);
  ASSERT_EQ(antipodal.push(pose(Vec3<double>(3.14159265358979323846, 0, 0), Vec3<double>::Zero())),
            Status::kOk);
  EXPECT_EQ(poseMean(antipodal, mean), Status::kIllConditioned);
  EXPECT_EQ(mean.p, a.p);
  EXPECT_EQ(mean.R, a.R);
}

TEST(PoseMean, FloatAgreesWithDouble) {
  PoseSet<double, 3> d;
  PoseSet<float, 3> f;
  const Transform<double> poses[3] = {
      pose(Vec3<double>(0.1, 0.2, 0.3), Vec3<double>(0.4, 0.0, 0.5)),
      pose(Vec3<double>(0.2, 0.1, 0.3), Vec3<double>(0.5, 0.1, 0.5)),
      pose(Vec3<double>(0.1, 0.1, 0.4), Vec3<double>(0.45, -0.1, 0.45))};
  for (const auto& p : poses) {
    ASSERT_EQ(d.push(p), Status::kOk);
    ASSERT_EQ(f.push(p.cast<float>()), Status::kOk);
  }
  Transform<double> md;
  Transform<float> mf;
  ASSERT_EQ(poseMean(d, md), Status::kOk);
  ASSERT_EQ(poseMean(f, mf), Status::kOk);
  EXPECT_LT((md.R - mf.R.cast<double>()).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT((md.p - mf.p.cast<double>()).cwiseAbs().maxCoeff(), 1e-6);
}

}  // namespace
}  // namespace coop
