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

// The largest |central difference - analytic column| over kSamples random
// configurations and every joint: `jacobian(data)` gives the analytic
// Jacobian at data's configuration, `difference(plus, minus)` the change of
// the quantity between the configurations one step above and below a joint.
template <typename AnalyticJacobian, typename Difference>
double worstCentralDifferenceError(unsigned seed, AnalyticJacobian jacobian,
                                   Difference difference) {
  std::mt19937 rng(seed);
  KinematicsData<double> data;
  KinematicsData<double> plus;
  KinematicsData<double> minus;
  double worst = 0.0;
  for (int n = 0; n < kSamples; ++n) {
    const JointVector<double> q = test::randomJoints(rng);
    forwardKinematics(data, q);
    const auto J = jacobian(data);
    for (int i = 0; i < PandaModel::kDof; ++i) {
      JointVector<double> qp = q;
      JointVector<double> qm = q;
      qp(i) += kStep;
      qm(i) -= kStep;
      forwardKinematics(plus, qp);
      forwardKinematics(minus, qm);
      const auto fd = (difference(plus, minus) / (2 * kStep)).eval();
      worst = std::max(worst, (fd - J.col(i)).cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

TEST(Jacobian, PoiLinearJacobiansMatchFiniteDifferences) {
  const Transform<double> ee_T_obj = testGrasp();
  for (const Poi poi : kAllPois) {
    const double worst = worstCentralDifferenceError(
        42,
        [&](const KinematicsData<double>& data) {
          LinearJacobian<double> Jv;
          poiLinearJacobian(data, ee_T_obj, poi, Jv);
          return Jv;
        },
        [&](const KinematicsData<double>& plus, const KinematicsData<double>& minus) {
          return Vec3<double>(poiPosition(plus, ee_T_obj, poi) - poiPosition(minus, ee_T_obj, poi));
        });
    EXPECT_LT(worst, 1e-6) << toString(poi);
  }
}

TEST(Jacobian, ObjectJacobianMatchesFiniteDifferencesOfPoseError) {
  const Transform<double> ee_T_obj = testGrasp();
  const double worst = worstCentralDifferenceError(
      43,
      [&](const KinematicsData<double>& data) {
        Jacobian<double> J;
        objectJacobian(data, ee_T_obj, J);
        return J;
      },
      // The pose error of the + pose relative to the - pose is [dp; dtheta] in the base.
      [&](const KinematicsData<double>& plus, const KinematicsData<double>& minus) {
        return poseError(objectPose(plus, ee_T_obj), objectPose(minus, ee_T_obj));
      });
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
