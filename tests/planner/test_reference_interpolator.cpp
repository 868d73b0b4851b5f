#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "coop/planner.hpp"
#include "support/random_joints.hpp"

namespace coop {
namespace {

constexpr double kDt = 0.001;

TEST(ReferenceInterpolator, RandomReferencesRespectVelocityAccelerationAndPositionLimits) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ReferenceInterpolator<double> interp(kDt);
  ASSERT_EQ(interp.reset(test::readyPose()), Status::kOk);
  JointVector<double> prev = interp.position();
  JointVector<double> prev_v = JointVector<double>::Zero();
  double worst_v = 0.0;
  double worst_a = 0.0;
  for (int segment = 0; segment < 60; ++segment) {
    // Near and far targets, jumps and reversals, some right on the limits.
    JointVector<double> target =
        u(rng) < 0.3 ? JointVector<double>(interp.position() + 0.02 * JointVector<double>::Random())
                     : test::randomJoints(rng);
    if (u(rng) < 0.2) target(3) = PandaModel::kQMax[3];
    target = target
                 .cwiseMax(JointVector<double>(
                     Eigen::Map<const JointVector<double>>(PandaModel::kQMin.data())))
                 .cwiseMin(JointVector<double>(
                     Eigen::Map<const JointVector<double>>(PandaModel::kQMax.data())));
    ASSERT_EQ(interp.setTarget(target), Status::kOk);
    const int ticks = 50 + static_cast<int>(u(rng) * 400);  // the planner updates every 50-450 ms
    for (int t = 0; t < ticks; ++t) {
      const JointVector<double> q = interp.step();
      const JointVector<double> v = (q - prev) / kDt;
      const JointVector<double> a = (v - prev_v) / kDt;
      for (int i = 0; i < 7; ++i) {
        const auto k = std::size_t(i);
        worst_v = std::max(worst_v, std::abs(v(i)) / PandaModel::kQdotMax[k]);
        worst_a = std::max(worst_a, std::abs(a(i)) / PandaModel::kQddotMax[k]);
        ASSERT_GE(q(i), PandaModel::kQMin[k]);
        ASSERT_LE(q(i), PandaModel::kQMax[k]);
      }
      prev = q;
      prev_v = v;
    }
  }
  std::printf("interpolator: peak |v|/v_max = %.4f, peak |a|/a_max = %.4f\n", worst_v, worst_a);
  EXPECT_LE(worst_v, 1.0);
  EXPECT_LE(worst_a, 1.0 + 1e-9);
}

TEST(ReferenceInterpolator, ReachesTheReferenceAndStops) {
  ReferenceInterpolator<double> interp(kDt);
  ASSERT_EQ(interp.reset(test::readyPose()), Status::kOk);
  JointVector<double> target = test::readyPose();
  target(0) += 1.0;
  target(6) -= 0.7;
  ASSERT_EQ(interp.setTarget(target), Status::kOk);
  for (int t = 0; t < 3000; ++t) (void)interp.step();
  EXPECT_LT((interp.position() - target).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(interp.velocity().cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ReferenceInterpolator, RejectsNonFiniteAndOutOfLimitReferences) {
  ReferenceInterpolator<double> interp(kDt);
  ASSERT_EQ(interp.reset(test::readyPose()), Status::kOk);
  JointVector<double> bad = test::readyPose();
  bad(2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(interp.setTarget(bad), Status::kNonFinite);
  bad(2) = 10.0;
  EXPECT_EQ(interp.setTarget(bad), Status::kOutOfRange);
  EXPECT_EQ(interp.target(), test::readyPose());
}

TEST(ReferenceInterpolator, TimedTargetsOfTwoRobotsArriveTogetherOnStraightLines) {
  // Two arms given references of different sizes with the same duration reach
  // them on the same tick: what keeps a team's references consistent.
  ReferenceInterpolator<double> a(kDt);
  ReferenceInterpolator<double> b(kDt);
  ASSERT_EQ(a.reset(test::readyPose()), Status::kOk);
  ASSERT_EQ(b.reset(test::readyPose()), Status::kOk);
  JointVector<double> step_a = JointVector<double>::Zero();
  JointVector<double> step_b = JointVector<double>::Zero();
  step_a << 0.004, -0.002, 0.001, 0.003, 0.0, -0.001, 0.002;
  step_b << -0.001, 0.006, 0.0, -0.002, 0.004, 0.0, -0.003;
  const JointVector<double> start = test::readyPose();
  ASSERT_EQ(a.setTarget(JointVector<double>(start + step_a), 0.100), Status::kOk);
  ASSERT_EQ(b.setTarget(JointVector<double>(start + step_b), 0.100), Status::kOk);
  for (int t = 1; t <= 100; ++t) {
    const JointVector<double> qa = a.step();
    const JointVector<double> qb = b.step();
    // From rest: on the straight line, both at the same fraction of the way.
    const double fa = (qa - start).dot(step_a) / step_a.squaredNorm();
    const double fb = (qb - start).dot(step_b) / step_b.squaredNorm();
    EXPECT_LT((qa - start - fa * step_a).norm(), 1e-12) << t;
    EXPECT_LT((qb - start - fb * step_b).norm(), 1e-12) << t;
    EXPECT_NEAR(fa, fb, 1e-12) << t;
    if (t < 100) {
      EXPECT_LT(fa, 1.0) << t;
    }
  }
  EXPECT_EQ(a.position(), a.target());
  EXPECT_EQ(b.position(), b.target());
}

TEST(ReferenceInterpolator, TimedSegmentsKeepTheVelocityContinuous) {
  // A reference moving at constant speed, re-targeted every 10 ms with a
  // 100 ms duration (the simulator's team smoothing): the set-point settles
  // on that speed, lagging by about speed x duration, with no velocity jumps
  // between segments.
  ReferenceInterpolator<double> interp(kDt);
  ASSERT_EQ(interp.reset(test::readyPose()), Status::kOk);
  JointVector<double> rate = JointVector<double>::Zero();
  rate << 0.2, -0.1, 0.05, 0.1, 0.0, 0.3, -0.2;  // [rad/s]
  JointVector<double> prev_v = interp.velocity();
  double worst_jump_late = 0.0;
  JointVector<double> ref = test::readyPose();
  for (int cycle = 1; cycle <= 100; ++cycle) {
    ref = test::readyPose() + rate * (0.01 * cycle);
    ASSERT_EQ(interp.setTarget(ref, 0.100), Status::kOk);
    for (int t = 0; t < 10; ++t) {
      interp.step();
      if (cycle > 50)
        worst_jump_late =
            std::max(worst_jump_late, (interp.velocity() - prev_v).cwiseAbs().maxCoeff());
      prev_v = interp.velocity();
    }
  }
  EXPECT_LT((interp.velocity() - rate).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_LT(worst_jump_late, 1e-3);
  const JointVector<double> lag = ref - interp.position();
  EXPECT_LT((lag - rate * 0.1).cwiseAbs().maxCoeff(), 0.5 * 0.1 * rate.cwiseAbs().maxCoeff());
}

TEST(ReferenceInterpolator, TimedTargetTooFarForItsDurationKeepsTheVelocityLimits) {
  ReferenceInterpolator<double> interp(kDt);
  ASSERT_EQ(interp.reset(test::readyPose()), Status::kOk);
  JointVector<double> far = test::readyPose();
  far(0) += 1.0;  // 1 rad in 10 ms would be 100 rad/s
  ASSERT_EQ(interp.setTarget(far, 0.010), Status::kOk);
  int ticks = 0;
  while (interp.position() != far && ticks < 10000) {
    interp.step();
    EXPECT_LE(std::abs(interp.velocity()(0)), interp.velocityLimit()(0) + 1e-12);
    ++ticks;
  }
  EXPECT_EQ(interp.position(), far);
  EXPECT_GE(ticks, static_cast<int>(1.0 / interp.velocityLimit()(0) / kDt));
}

TEST(ReferenceInterpolator, TimedTargetRejectsBadDurationsAndKeepsTheOldTarget) {
  ReferenceInterpolator<double> interp(kDt);
  ASSERT_EQ(interp.reset(test::readyPose()), Status::kOk);
  const JointVector<double> q = test::readyPose();
  EXPECT_EQ(interp.setTarget(q, 0.0), Status::kInvalidArgument);
  EXPECT_EQ(interp.setTarget(q, std::numeric_limits<double>::quiet_NaN()),
            Status::kInvalidArgument);
  JointVector<double> outside = q;
  outside(3) = 0.5;  // joint 4's upper limit is -0.0698
  EXPECT_EQ(interp.setTarget(outside, 0.01), Status::kOutOfRange);
  EXPECT_EQ(interp.target(), q);
}

}  // namespace
}  // namespace coop
