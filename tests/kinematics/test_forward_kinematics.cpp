#include <gtest/gtest.h>

#include <random>

#include "coop/kinematics.hpp"
#include "support/models.hpp"
#include "support/random_joints.hpp"

namespace coop {
namespace {

TEST(ForwardKinematics, TcpAtReadyPoseMatchesFrankaReference) {
  KinematicsData<double> data;
  forwardKinematics(data, test::readyPose());
  EXPECT_NEAR(data.tcp.p.x(), 0.306891, 1e-6);
  EXPECT_NEAR(data.tcp.p.y(), 0.0, 1e-6);
  EXPECT_NEAR(data.tcp.p.z(), 0.486882, 1e-6);
  const Mat3<double> expected = Vec3<double>(1, -1, -1).asDiagonal();
  EXPECT_LT((data.tcp.R - expected).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(ForwardKinematics, FlangeAtZeroIsAboveTheBase) {
  KinematicsData<double> data;
  forwardKinematics(data, JointVector<double>::Zero().eval());
  EXPECT_NEAR(data.flange.p.x(), 0.088, 1e-12);
  EXPECT_NEAR(data.flange.p.y(), 0.0, 1e-12);
  EXPECT_NEAR(data.flange.p.z(), 0.926, 1e-12);
  // TCP = flange * TransZ(0.1034) * RotZ(-pi/4): 0.1034 further along the flange z.
  EXPECT_LT((data.tcp.p - (data.flange.p + 0.1034 * data.flange.R.col(2))).norm(), 1e-12);
}

// q = 0 stretches the iiwa upright: every axis on the base's z, the flange
// 0.360 + 0.420 + 0.400 + 0.126 m above the base (KUKA's data sheet).
TEST(ForwardKinematics, Iiwa14FlangeAtZeroIsAboveTheBase) {
  KinematicsData<double, Iiwa14Model> data;
  forwardKinematics(data, JointVector<double, Iiwa14Model>::Zero().eval());
  EXPECT_LT((data.flange.p - Vec3<double>(0.0, 0.0, 1.306)).norm(), 1e-12);
  EXPECT_LT((data.flange.R - Mat3<double>::Identity()).norm(), 1e-12);
  EXPECT_LT((data.tcp.p - Vec3<double>(0.0, 0.0, 1.456)).norm(), 1e-12);
  EXPECT_LT((data.frames[4].p - Vec3<double>(0.0, 0.0, 0.780)).norm(), 1e-12);  // elbow
  EXPECT_LT((data.frames[6].p - Vec3<double>(0.0, 0.0, 1.180)).norm(), 1e-12);  // wrist
}

// A2 = +90 deg lays the arm forward along the base's x (KUKA's positive A2).
TEST(ForwardKinematics, Iiwa14ShoulderTurnsTheArmForward) {
  KinematicsData<double, Iiwa14Model> data;
  JointVector<double, Iiwa14Model> q = JointVector<double, Iiwa14Model>::Zero();
  q(1) = Iiwa14Model::kPi / 2;
  forwardKinematics(data, q);
  EXPECT_LT((data.flange.p - Vec3<double>(0.946, 0.0, 0.360)).norm(), 1e-12);
}

// The iiwa's q_mpb holds the gripper straight down at the Panda's ready-pose
// height, so that the two can hold one object level (Iiwa14Model::kQReady).
TEST(ForwardKinematics, Iiwa14ReadyPosePointsTheGripperDown) {
  KinematicsData<double, Iiwa14Model> data;
  forwardKinematics(data, test::readyPose<Iiwa14Model>());
  EXPECT_NEAR(data.tcp.R(2, 2), -1.0, 1e-12);
  EXPECT_NEAR(data.tcp.p.y(), 0.0, 1e-12);
  EXPECT_NEAR(data.tcp.p.z(), 0.487, 2e-3);
}

template <typename Model>
class ForwardKinematicsOf : public ::testing::Test {};
TYPED_TEST_SUITE(ForwardKinematicsOf, test::AllModels, test::ModelName);

TYPED_TEST(ForwardKinematicsOf, FramesAreRigidRotations) {
  using Model = TypeParam;
  std::mt19937 rng(7);
  KinematicsData<double, Model> data;
  for (int n = 0; n < 200; ++n) {
    forwardKinematics(data, test::randomJoints<Model>(rng));
    for (const auto& f : data.frames) {
      EXPECT_LT((f.R * f.R.transpose() - Mat3<double>::Identity()).norm(), 1e-12);
      EXPECT_NEAR(f.R.determinant(), 1.0, 1e-12);
    }
  }
}

TYPED_TEST(ForwardKinematicsOf, FloatAgreesWithDouble) {
  using Model = TypeParam;
  std::mt19937 rng(11);
  KinematicsData<double, Model> d;
  KinematicsData<float, Model> f;
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const JointVector<double, Model> q = test::randomJoints<Model>(rng);
    forwardKinematics(d, q);
    forwardKinematics(f, JointVector<float, Model>(q.template cast<float>()));
    worst = std::max(worst, (d.tcp.p - f.tcp.p.template cast<double>()).cwiseAbs().maxCoeff());
    worst = std::max(worst, (d.tcp.R - f.tcp.R.template cast<double>()).cwiseAbs().maxCoeff());
  }
  this->RecordProperty("max_float_double_difference", ::testing::PrintToString(worst));
  EXPECT_LT(worst, 1e-5);
}

TYPED_TEST(ForwardKinematicsOf, PointsOfInterestSitOnTheModelsFrames) {
  using Model = TypeParam;
  KinematicsData<double, Model> data;
  forwardKinematics(data, test::readyPose<Model>());
  Transform<double> ee_T_obj;
  ee_T_obj.p = Vec3<double>(0.17, 0.0, 0.0);
  EXPECT_EQ(poiPosition(data, ee_T_obj, Poi::kGripper), data.tcp.p);
  EXPECT_EQ(poiPosition(data, ee_T_obj, Poi::kWrist), data.frames[Model::kWristFrame].p);
  EXPECT_EQ(poiPosition(data, ee_T_obj, Poi::kElbow), data.frames[Model::kElbowFrame].p);
  EXPECT_LT((poiPosition(data, ee_T_obj, Poi::kObject) - data.tcp.act(ee_T_obj.p)).norm(), 1e-15);
}

TEST(Transform, InverseComposesToIdentity) {
  std::mt19937 rng(3);
  KinematicsData<double> data;
  for (int n = 0; n < 100; ++n) {
    forwardKinematics(data, test::randomJoints(rng));
    const Transform<double> I = data.tcp * data.tcp.inverse();
    EXPECT_LT((I.R - Mat3<double>::Identity()).norm(), 1e-12);
    EXPECT_LT(I.p.norm(), 1e-12);
    const Vec3<double> x(0.1, -0.2, 0.3);
    EXPECT_LT((data.tcp.inverse().act(data.tcp.act(x)) - x).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace coop
