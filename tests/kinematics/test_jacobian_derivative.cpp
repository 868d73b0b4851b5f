// The Jacobian derivatives (jacobian_derivative.hpp) of every model and the log map's
// derivative (rightJacobianInverseSO3) against central differences.
#include <gtest/gtest.h>

#include <random>

#include "coop/kinematics.hpp"
#include "support/models.hpp"
#include "support/random_joints.hpp"
#include "support/test_grasp.hpp"

namespace coop {
namespace {

constexpr int kSamples = 200;
constexpr double kStep = 1e-6;

using test::testGrasp;

/// The full 6-row Jacobian of a POI (object: all joints, others their last joint).
template <typename Model>
Jacobian<double, Model> poiJacobian(const KinematicsData<double, Model>& data, Poi poi) {
  Jacobian<double, Model> J;
  pointJacobian(data, poiLastJoint<Model>(poi), poiPosition(data, testGrasp(), poi), J);
  return J;
}

/// d f / d q_i at q by central differences, f a function of the kinematics.
template <typename Model, typename F>
auto centralDifference(const JointVector<double, Model>& q, int i, F f) {
  JointVector<double, Model> qp = q;
  JointVector<double, Model> qm = q;
  qp(i) += kStep;
  qm(i) -= kStep;
  KinematicsData<double, Model> plus;
  KinematicsData<double, Model> minus;
  forwardKinematics(plus, qp);
  forwardKinematics(minus, qm);
  return ((f(plus) - f(minus)) / (2 * kStep)).eval();
}

template <typename Model>
class JacobianDerivative : public ::testing::Test {};
TYPED_TEST_SUITE(JacobianDerivative, test::AllModels, test::ModelName);

TYPED_TEST(JacobianDerivative, EveryPoiJacobianDerivativeMatchesCentralDifferences) {
  using Model = TypeParam;
  constexpr int kDof = Model::kDof;
  std::mt19937 rng(7);
  KinematicsData<double, Model> data;
  for (const Poi poi : kAllPois) {
    double worst = 0.0;
    for (int n = 0; n < kSamples; ++n) {
      const JointVector<double, Model> q = test::randomJoints<Model>(rng);
      forwardKinematics(data, q);
      const Vec3<double> p = poiPosition(data, testGrasp(), poi);
      for (int i = 0; i < kDof; ++i) {
        const Jacobian<double, Model> fd =
            centralDifference<Model>(q, i, [&](const auto& at) { return poiJacobian(at, poi); });
        Jacobian<double, Model> dJ;
        pointJacobianDerivative(data, poiLastJoint<Model>(poi), p, i, dJ);
        worst = std::max(worst, (fd - dJ).cwiseAbs().maxCoeff());
      }
    }
    EXPECT_LT(worst, 1e-8) << toString(poi);
  }
}

TYPED_TEST(JacobianDerivative, ContractionIsTheDerivativeOfJTransposeY) {
  using Model = TypeParam;
  constexpr int kDof = Model::kDof;
  std::mt19937 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  KinematicsData<double, Model> data;
  for (const Poi poi : kAllPois) {
    double worst = 0.0;
    for (int n = 0; n < kSamples; ++n) {
      const JointVector<double, Model> q = test::randomJoints<Model>(rng);
      const Vec3<double> yv(normal(rng), normal(rng), normal(rng));
      const Vec3<double> yw(normal(rng), normal(rng), normal(rng));
      Vec6<double> y;
      y << yv, yw;
      forwardKinematics(data, q);
      const Vec3<double> p = poiPosition(data, testGrasp(), poi);
      JointMatrix<double, Model> C;
      contractedJacobianDerivative(data, poiLastJoint<Model>(poi), p, yv, yw, C);
      for (int i = 0; i < kDof; ++i) {
        const Jacobian<double, Model> dJ =
            centralDifference<Model>(q, i, [&](const auto& at) { return poiJacobian(at, poi); });
        const JointVector<double, Model> fd = dJ.transpose() * y;
        worst = std::max(worst, (fd - C.col(i)).cwiseAbs().maxCoeff());
      }
    }
    EXPECT_LT(worst, 1e-8) << toString(poi);
  }
}

/// Jv(q)^T grad f(p(q)) for f(p) = y . p + 1/2 (p - p0)^T S (p - p0): the
/// gradient with respect to q of f at the POI's position.
template <typename Model>
JointVector<double, Model> gradientThroughPoi(const KinematicsData<double, Model>& data, Poi poi,
                                              const Vec3<double>& p0, const Mat3<double>& S,
                                              const Vec3<double>& y) {
  LinearJacobian<double, Model> Jv;
  poiLinearJacobian(data, testGrasp(), poi, Jv);
  return Jv.transpose() * (y + S * (poiPosition(data, testGrasp(), poi) - p0));
}

/// A symmetric N x N matrix of standard normal entries (the lower triangle
/// drawn row by row, mirrored).
template <int N>
Eigen::Matrix<double, N, N> randomSymmetric(std::normal_distribution<double>& normal,
                                            std::mt19937& rng) {
  Eigen::Matrix<double, N, N> m;
  for (int r = 0; r < N; ++r) {
    for (int c = 0; c <= r; ++c) m(r, c) = m(c, r) = normal(rng);
  }
  return m;
}

TYPED_TEST(JacobianDerivative, PointHessianIsTheHessianOfAFunctionOfThePoint) {
  using Model = TypeParam;
  constexpr int kDof = Model::kDof;
  std::mt19937 rng(13);
  std::normal_distribution<double> normal(0.0, 1.0);
  KinematicsData<double, Model> data;
  for (const Poi poi : kAllPois) {
    const int last = poiLastJoint<Model>(poi);
    double worst = 0.0;
    double asymmetry = 0.0;
    double unmoved = 0.0;  // rows and columns of the joints that do not move p
    for (int n = 0; n < kSamples; ++n) {
      const JointVector<double, Model> q = test::randomJoints<Model>(rng);
      const Vec3<double> y(normal(rng), normal(rng), normal(rng));
      const Mat3<double> S = randomSymmetric<3>(normal, rng);
      forwardKinematics(data, q);
      const Vec3<double> p0 = poiPosition(data, testGrasp(), poi);
      // H starts from a random symmetric matrix: addPointHessian adds to it.
      const JointMatrix<double, Model> start = randomSymmetric<kDof>(normal, rng);
      JointMatrix<double, Model> H = start;
      addPointHessian(data, last, p0, S, y, H);
      const JointMatrix<double, Model> added = H - start;
      for (int i = 0; i < kDof; ++i) {
        const JointVector<double, Model> fd = centralDifference<Model>(
            q, i, [&](const auto& at) { return gradientThroughPoi(at, poi, p0, S, y); });
        worst = std::max(worst, (fd - added.col(i)).cwiseAbs().maxCoeff());
      }
      asymmetry = std::max(asymmetry, (H - H.transpose()).cwiseAbs().maxCoeff());
      for (int i = last; i < kDof; ++i) {
        unmoved = std::max(unmoved, (H.row(i) - start.row(i)).cwiseAbs().maxCoeff());
        unmoved = std::max(unmoved, (H.col(i) - start.col(i)).cwiseAbs().maxCoeff());
      }
    }
    EXPECT_LT(worst, 1e-8) << toString(poi);
    EXPECT_EQ(asymmetry, 0.0) << toString(poi);
    EXPECT_EQ(unmoved, 0.0) << toString(poi);
  }
}

TYPED_TEST(JacobianDerivative, JointsAfterAPoisFrameDoNotMoveItsJacobian) {
  using Model = TypeParam;
  constexpr int kDof = Model::kDof;
  std::mt19937 rng(3);
  KinematicsData<double, Model> data;
  const JointVector<double, Model> q = test::randomJoints<Model>(rng);
  forwardKinematics(data, q);
  const int last = poiLastJoint<Model>(Poi::kElbow);
  Jacobian<double, Model> dJ;
  for (int i = last; i < kDof; ++i) {
    pointJacobianDerivative(data, last, poiPosition(data, testGrasp(), Poi::kElbow), i, dJ);
    EXPECT_EQ(dJ.cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(So3, RightJacobianInverseIsTheLogMapsDerivative) {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0.0, 1.0);
  // Angles from the series branch to close to pi.
  for (const double angle : {0.0, 1e-7, 5e-4, 2e-3, 0.1, 1.0, 2.0, 2.8}) {
    double worst = 0.0;
    for (int n = 0; n < 50; ++n) {
      Vec3<double> axis(normal(rng), normal(rng), normal(rng));
      axis.normalize();
      const Vec3<double> w = angle * axis;
      const Mat3<double> E = expSO3(w);
      const Mat3<double> Jinv = rightJacobianInverseSO3(w);
      for (int i = 0; i < 3; ++i) {
        const Vec3<double> d = 1e-6 * Vec3<double>::Unit(i);
        const Vec3<double> fd = (logSO3(Mat3<double>(E * expSO3(d))) -
                                 logSO3(Mat3<double>(E * expSO3(Vec3<double>(-d))))) /
                                2e-6;
        worst = std::max(worst, (fd - Jinv.col(i)).cwiseAbs().maxCoeff());
      }
    }
    EXPECT_LT(worst, 1e-7) << "angle " << angle;
  }
}

TEST(So3, RightJacobianInverseInFloatAgreesWithDouble) {
  for (const double angle : {0.0, 1e-3, 1.9e-2, 2.1e-2, 0.5, 2.0}) {
    const Vec3<double> w = angle * Vec3<double>(0.48, -0.6, 0.64);
    const Mat3<double> d = rightJacobianInverseSO3(w);
    const Mat3<float> f = rightJacobianInverseSO3(Vec3<float>(w.cast<float>()));
    EXPECT_LT((f.cast<double>() - d).cwiseAbs().maxCoeff(), 1e-6) << "angle " << angle;
  }
}

}  // namespace
}  // namespace coop
