#include <gtest/gtest.h>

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

}  // namespace
}  // namespace coop
