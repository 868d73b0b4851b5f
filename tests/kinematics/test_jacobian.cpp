// Every Jacobian against central finite differences of the forward kinematics.
#include <gtest/gtest.h>

#include <random>

#include "coop/kinematics.hpp"
#include "support/random_joints.hpp"

namespace coop {
namespace {

constexpr int kSamples = 1000;
constexpr double kStep = 1e-6;

Transform<double> testGrasp() {
  Transform<double> ee_T_obj;
  ee_T_obj.R = expSO3(Vec3<double>(0.3, -0.2, 0.5));
  ee_T_obj.p = Vec3<double>(0.17, 0.02, -0.05);
  return ee_T_obj;
}

TEST(Jacobian, PoiLinearJacobiansMatchFiniteDifferences) {
  std::mt19937 rng(42);
  const Transform<double> ee_T_obj = testGrasp();
  KinematicsData<double> data;
  KinematicsData<double> plus;
  KinematicsData<double> minus;
  double worst = 0.0;
  for (int n = 0; n < kSamples; ++n) {
    const JointVector<double> q = test::randomJoints(rng);
    forwardKinematics(data, q);
    for (const Poi poi : kAllPois) {
      LinearJacobian<double> Jv;
      poiLinearJacobian(data, ee_T_obj, poi, Jv);
      for (int i = 0; i < PandaModel::kDof; ++i) {
        JointVector<double> qp = q;
        JointVector<double> qm = q;
        qp(i) += kStep;
        qm(i) -= kStep;
        forwardKinematics(plus, qp);
        forwardKinematics(minus, qm);
        const Vec3<double> fd =
            (poiPosition(plus, ee_T_obj, poi) - poiPosition(minus, ee_T_obj, poi)) / (2 * kStep);
        worst = std::max(worst, (fd - Jv.col(i)).cwiseAbs().maxCoeff());
      }
    }
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(Jacobian, ObjectJacobianMatchesFiniteDifferencesOfPoseError) {
  std::mt19937 rng(43);
  const Transform<double> ee_T_obj = testGrasp();
  KinematicsData<double> data;
  KinematicsData<double> plus;
  KinematicsData<double> minus;
  double worst = 0.0;
  for (int n = 0; n < kSamples; ++n) {
    const JointVector<double> q = test::randomJoints(rng);
    forwardKinematics(data, q);
    Jacobian<double> J;
    objectJacobian(data, ee_T_obj, J);
    for (int i = 0; i < PandaModel::kDof; ++i) {
      JointVector<double> qp = q;
      JointVector<double> qm = q;
      qp(i) += kStep;
      qm(i) -= kStep;
      forwardKinematics(plus, qp);
      forwardKinematics(minus, qm);
      // The pose error of the + pose relative to the - pose is [dp; dtheta] in the base.
      const Vec6<double> fd =
          poseError(objectPose(plus, ee_T_obj), objectPose(minus, ee_T_obj)) / (2 * kStep);
      worst = std::max(worst, (fd - J.col(i)).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(Jacobian, JointsAfterAPoisFrameDoNotMoveIt) {
  std::mt19937 rng(44);
  KinematicsData<double> data;
  forwardKinematics(data, test::randomJoints(rng));
  LinearJacobian<double> Jv;
  poiLinearJacobian(data, Transform<double>{}, Poi::kElbow, Jv);
  EXPECT_EQ(Jv.rightCols<3>().norm(), 0.0);
  EXPECT_GT(Jv.leftCols<3>().norm(), 0.1);
}

TEST(Jacobian, FloatAgreesWithDouble) {
  std::mt19937 rng(45);
  const Transform<double> grasp = testGrasp();
  const Transform<float> grasp_f = grasp.cast<float>();
  KinematicsData<double> d;
  KinematicsData<float> f;
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const JointVector<double> q = test::randomJoints(rng);
    forwardKinematics(d, q);
    forwardKinematics(f, JointVector<float>(q.cast<float>()));
    Jacobian<double> Jd;
    Jacobian<float> Jf;
    objectJacobian(d, grasp, Jd);
    objectJacobian(f, grasp_f, Jf);
    worst = std::max(worst, (Jd - Jf.cast<double>()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-5);
}

}  // namespace
}  // namespace coop
