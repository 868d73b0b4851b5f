// The motion of points along a joint direction (directional_motion.hpp), for
// every model and POI: the velocity against the Jacobian, the second
// derivative against the contracted Jacobian derivative and against central
// differences of the position along the path q + s dq.
#include <gtest/gtest.h>

#include <random>

#include "coop/kinematics.hpp"
#include "support/models.hpp"
#include "support/random_joints.hpp"
#include "support/test_grasp.hpp"

namespace coop {
namespace {

constexpr int kSamples = 200;

using test::testGrasp;

template <typename Model>
JointVector<double, Model> randomDirection(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  JointVector<double, Model> dq;
  for (int i = 0; i < Model::kDof; ++i) dq(i) = normal(rng);
  return dq;
}

/// The base-frame position, at q, of the point rigidly attached to frame
/// `last_joint` that is at p_local in that frame.
template <typename Model>
Vec3<double> attachedPoint(const JointVector<double, Model>& q, int last_joint,
                           const Vec3<double>& p_local) {
  KinematicsData<double, Model> data;
  forwardKinematics(data, q);
  return data.frames[static_cast<std::size_t>(last_joint)].act(p_local);
}

/// A random configuration's kinematics and the sums of a random direction.
template <typename Model>
struct Sample {
  KinematicsData<double, Model> data;
  JointVector<double, Model> q;
  JointVector<double, Model> dq;
  DirectionalMotion<double, Model> m;

  explicit Sample(std::mt19937& rng, bool unit_direction = false)
      : q(test::randomJoints<Model>(rng)), dq(randomDirection<Model>(rng)) {
    if (unit_direction) dq.normalize();
    forwardKinematics(data, q);
    directionalMotion(data, dq, m);
  }
};

template <typename Model>
class DirectionalMotionTest : public ::testing::Test {};
TYPED_TEST_SUITE(DirectionalMotionTest, test::AllModels, test::ModelName);

TYPED_TEST(DirectionalMotionTest, VelocityIsTheJacobianTimesTheDirection) {
  using Model = TypeParam;
  std::mt19937 rng(3);
  for (const Poi poi : kAllPois) {
    double worst = 0.0;
    for (int n = 0; n < kSamples; ++n) {
      const Sample<Model> s(rng);
      const auto& m = s.m;
      const int last = poiLastJoint<Model>(poi);
      const Vec3<double> p = poiPosition(s.data, testGrasp(), poi);
      Jacobian<double, Model> J;
      pointJacobian(s.data, last, p, J);
      const Vec6<double> twist = J * s.dq;
      const std::size_t k = static_cast<std::size_t>(last - 1);
      worst = std::max(
          worst, (pointMotion(m, last, p).v - twist.template head<3>()).cwiseAbs().maxCoeff());
      worst = std::max(worst, (m.w[k] - twist.template tail<3>()).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, 1e-13) << toString(poi);
  }
}

TYPED_TEST(DirectionalMotionTest, SecondDerivativeIsTheContractedJacobianDerivative) {
  using Model = TypeParam;
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (const Poi poi : kAllPois) {
    double worst = 0.0;
    for (int n = 0; n < kSamples; ++n) {
      const Sample<Model> s(rng);
      const int last = poiLastJoint<Model>(poi);
      const Vec3<double> p = poiPosition(s.data, testGrasp(), poi);
      const Vec3<double> y_v(normal(rng), normal(rng), normal(rng));
      const Vec3<double> y_w(normal(rng), normal(rng), normal(rng));
      JointMatrix<double, Model> C;
      contractedJacobianDerivative(s.data, last, p, y_v, y_w, C);
      const double expected = s.dq.dot(C * s.dq);
      const double got = y_v.dot(pointMotion(s.m, last, p).a) +
                         y_w.dot(s.m.alpha[static_cast<std::size_t>(last - 1)]);
      worst = std::max(worst, std::abs(got - expected) / (1.0 + std::abs(expected)));
    }
    EXPECT_LT(worst, 1e-12) << toString(poi);
  }
}

TYPED_TEST(DirectionalMotionTest, SecondDerivativeMatchesCentralDifferencesAlongThePath) {
  using Model = TypeParam;
  constexpr double h = 1e-4;
  std::mt19937 rng(9);
  KinematicsData<double, Model> plus;
  KinematicsData<double, Model> minus;
  for (const Poi poi : kAllPois) {
    double worst_a = 0.0;
    double worst_alpha = 0.0;
    for (int n = 0; n < kSamples; ++n) {
      // A unit direction: the differences' truncation error scales with |dq|^4.
      const Sample<Model> s(rng, true);
      const JointVector<double, Model>& q = s.q;
      const JointVector<double, Model>& dq = s.dq;
      const KinematicsData<double, Model>& data = s.data;
      const DirectionalMotion<double, Model>& m = s.m;
      const int last = poiLastJoint<Model>(poi);
      const Vec3<double> p = poiPosition(data, testGrasp(), poi);
      const Vec3<double> p_local = data.frames[static_cast<std::size_t>(last)].inverse().act(p);
      const Vec3<double> fd_a = (attachedPoint<Model>(q + h * dq, last, p_local) - 2.0 * p +
                                 attachedPoint<Model>(q - h * dq, last, p_local)) /
                                (h * h);
      worst_a = std::max(
          worst_a, (pointMotion(m, last, p).a - fd_a).cwiseAbs().maxCoeff() / (1.0 + fd_a.norm()));
      // alpha: the rate of J_w dq along the path.
      forwardKinematics(plus, JointVector<double, Model>(q + h * dq));
      forwardKinematics(minus, JointVector<double, Model>(q - h * dq));
      Jacobian<double, Model> Jp;
      Jacobian<double, Model> Jm;
      pointJacobian(plus, last, p, Jp);
      pointJacobian(minus, last, p, Jm);
      const Vec3<double> fd_alpha = ((Jp - Jm).template bottomRows<3>() * dq) / (2.0 * h);
      worst_alpha =
          std::max(worst_alpha,
                   (m.alpha[static_cast<std::size_t>(last - 1)] - fd_alpha).cwiseAbs().maxCoeff() /
                       (1.0 + fd_alpha.norm()));
    }
    EXPECT_LT(worst_a, 1e-6) << toString(poi);
    EXPECT_LT(worst_alpha, 1e-7) << toString(poi);
  }
}

}  // namespace
}  // namespace coop
