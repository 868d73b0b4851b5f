// Every Jacobian of every model against central finite differences of the
// forward kinematics.
#include <gtest/gtest.h>

#include <random>

#include "coop/kinematics.hpp"
#include "support/models.hpp"
#include "support/random_joints.hpp"
#include "support/test_grasp.hpp"

namespace coop {
namespace {

constexpr int kSamples = 1000;
constexpr double kStep = 1e-6;

using test::testGrasp;

// The largest |central difference - analytic column| over kSamples random
// configurations and every joint: `jacobian(data)` gives the analytic
// Jacobian at data's configuration, `difference(plus, minus)` the change of
// the quantity between the configurations one step above and below a joint.
template <typename Model, typename AnalyticJacobian, typename Difference>
double worstCentralDifferenceError(unsigned seed, AnalyticJacobian jacobian,
                                   Difference difference) {
  std::mt19937 rng(seed);
  KinematicsData<double, Model> data;
  KinematicsData<double, Model> plus;
  KinematicsData<double, Model> minus;
  double worst = 0.0;
  for (int n = 0; n < kSamples; ++n) {
    const JointVector<double, Model> q = test::randomJoints<Model>(rng);
    forwardKinematics(data, q);
    const auto J = jacobian(data);
    for (int i = 0; i < Model::kDof; ++i) {
      JointVector<double, Model> qp = q;
      JointVector<double, Model> qm = q;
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

template <typename Model>
class Jacobians : public ::testing::Test {};
TYPED_TEST_SUITE(Jacobians, test::AllModels, test::ModelName);

TYPED_TEST(Jacobians, PoiLinearJacobiansMatchFiniteDifferences) {
  using Model = TypeParam;
  using Data = KinematicsData<double, Model>;
  const Transform<double> ee_T_obj = testGrasp();
  for (const Poi poi : kAllPois) {
    const double worst = worstCentralDifferenceError<Model>(
        42,
        [&](const Data& data) {
          LinearJacobian<double, Model> Jv;
          poiLinearJacobian(data, ee_T_obj, poi, Jv);
          return Jv;
        },
        [&](const Data& plus, const Data& minus) {
          return Vec3<double>(poiPosition(plus, ee_T_obj, poi) - poiPosition(minus, ee_T_obj, poi));
        });
    EXPECT_LT(worst, 1e-6) << toString(poi);
  }
}

TYPED_TEST(Jacobians, ObjectJacobianMatchesFiniteDifferencesOfPoseError) {
  using Model = TypeParam;
  using Data = KinematicsData<double, Model>;
  const Transform<double> ee_T_obj = testGrasp();
  const double worst = worstCentralDifferenceError<Model>(
      43,
      [&](const Data& data) {
        Jacobian<double, Model> J;
        objectJacobian(data, ee_T_obj, J);
        return J;
      },
      // The pose error of the + pose relative to the - pose is [dp; dtheta] in the base.
      [&](const Data& plus, const Data& minus) {
        return poseError(objectPose(plus, ee_T_obj), objectPose(minus, ee_T_obj));
      });
  EXPECT_LT(worst, 1e-6);
}

TYPED_TEST(Jacobians, JointsAfterAPoisFrameDoNotMoveIt) {
  using Model = TypeParam;
  constexpr int kAfterElbow = Model::kDof - Model::kElbowFrame;
  std::mt19937 rng(44);
  KinematicsData<double, Model> data;
  forwardKinematics(data, test::randomJoints<Model>(rng));
  LinearJacobian<double, Model> Jv;
  poiLinearJacobian(data, Transform<double>{}, Poi::kElbow, Jv);
  EXPECT_EQ(Jv.template rightCols<kAfterElbow>().norm(), 0.0);
  EXPECT_GT(Jv.template leftCols<Model::kElbowFrame>().norm(), 0.1);
}

TYPED_TEST(Jacobians, FloatAgreesWithDouble) {
  using Model = TypeParam;
  std::mt19937 rng(45);
  const Transform<double> grasp = testGrasp();
  const Transform<float> grasp_f = grasp.cast<float>();
  KinematicsData<double, Model> d;
  KinematicsData<float, Model> f;
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const JointVector<double, Model> q = test::randomJoints<Model>(rng);
    forwardKinematics(d, q);
    forwardKinematics(f, JointVector<float, Model>(q.template cast<float>()));
    Jacobian<double, Model> Jd;
    Jacobian<float, Model> Jf;
    objectJacobian(d, grasp, Jd);
    objectJacobian(f, grasp_f, Jf);
    worst = std::max(worst, (Jd - Jf.template cast<double>()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-5);
}

}  // namespace
}  // namespace coop
