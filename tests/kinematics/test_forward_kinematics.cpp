#include <gtest/gtest.h>

#include <random>

#include "coop/kinematics.hpp"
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

TEST(ForwardKinematics, FramesAreRigidRotations) {
  std::mt19937 rng(7);
  KinematicsData<double> data;
  for (int n = 0; n < 200; ++n) {
    forwardKinematics(data, test::randomJoints(rng));
    for (const auto& f : data.frames) {
      EXPECT_LT((f.R * f.R.transpose() - Mat3<double>::Identity()).norm(), 1e-12);
      EXPECT_NEAR(f.R.determinant(), 1.0, 1e-12);
    }
  }
}

TEST(ForwardKinematics, FloatAgreesWithDouble) {
  std::mt19937 rng(11);
  KinematicsData<double> d;
  KinematicsData<float> f;
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const JointVector<double> q = test::randomJoints(rng);
    forwardKinematics(d, q);
    forwardKinematics(f, JointVector<float>(q.cast<float>()));
    worst = std::max(worst, (d.tcp.p - f.tcp.p.cast<double>()).cwiseAbs().maxCoeff());
    worst = std::max(worst, (d.tcp.R - f.tcp.R.cast<double>()).cwiseAbs().maxCoeff());
  }
  RecordProperty("max_float_double_difference", std::to_string(worst));
  EXPECT_LT(worst, 1e-5);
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

TEST(PointsOfInterest, SitOnTheirFrames) {
  KinematicsData<double> data;
  forwardKinematics(data, test::readyPose());
  Transform<double> ee_T_obj;
  ee_T_obj.p = Vec3<double>(0.17, 0.0, 0.0);
  EXPECT_EQ(poiPosition(data, ee_T_obj, Poi::kGripper), data.tcp.p);
  EXPECT_EQ(poiPosition(data, ee_T_obj, Poi::kWrist), data.frames[7].p);
  EXPECT_EQ(poiPosition(data, ee_T_obj, Poi::kElbow), data.frames[4].p);
  EXPECT_LT((poiPosition(data, ee_T_obj, Poi::kObject) - data.tcp.act(ee_T_obj.p)).norm(), 1e-15);
}

}  // namespace
}  // namespace coop
