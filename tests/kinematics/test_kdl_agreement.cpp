// Forward kinematics and Jacobians of every model against orocos KDL built
// from the same modified-DH table with KDL::Frame::DH_Craig1989.
#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <random>

#include "coop/kinematics.hpp"
#include "support/kdl_chain.hpp"
#include "support/models.hpp"
#include "support/random_joints.hpp"

namespace coop {
namespace {

double frameDifference(const KDL::Frame& k, const Transform<double>& t) {
  double worst = 0.0;
  for (int r = 0; r < 3; ++r) {
    worst = std::max(worst, std::abs(k.p(r) - t.p(r)));
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(k.M(r, c) - t.R(r, c)));
  }
  return worst;
}

template <typename Model>
class KdlAgreement : public ::testing::Test {};
TYPED_TEST_SUITE(KdlAgreement, test::AllModels, test::ModelName);

TYPED_TEST(KdlAgreement, FramesAndJacobiansMatchKdl) {
  using Model = TypeParam;
  constexpr int kDof = Model::kDof;
  Transform<double> ee_T_obj;
  ee_T_obj.R = expSO3(Vec3<double>(0.1, 0.2, -0.3));
  ee_T_obj.p = Vec3<double>(0.171109, 0.01, 0.02);
  const KDL::Chain chain = test::modelChain<Model>(ee_T_obj);
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  KDL::JntArray qk(kDof);
  KDL::Jacobian Jk(kDof);
  std::mt19937 rng(5);
  KinematicsData<double, Model> data;
  double worst_frame = 0.0;
  double worst_jac = 0.0;
  for (int n = 0; n < 500; ++n) {
    const JointVector<double, Model> q = test::randomJoints<Model>(rng);
    for (int i = 0; i < kDof; ++i) qk(static_cast<unsigned>(i)) = q(i);
    forwardKinematics(data, q);
    KDL::Frame f;
    for (int seg = 1; seg <= kDof; ++seg) {
      ASSERT_GE(fk.JntToCart(qk, f, seg), 0);
      worst_frame = std::max(worst_frame, frameDifference(f, data.frames[std::size_t(seg)]));
    }
    ASSERT_GE(fk.JntToCart(qk, f, test::kKdlTcpSegment<Model>), 0);
    worst_frame = std::max(worst_frame, frameDifference(f, data.tcp));
    ASSERT_GE(fk.JntToCart(qk, f), 0);
    worst_frame = std::max(worst_frame, frameDifference(f, objectPose(data, ee_T_obj)));

    Jacobian<double, Model> J;
    objectJacobian(data, ee_T_obj, J);
    ASSERT_GE(jac.JntToJac(qk, Jk), 0);
    worst_jac = std::max(worst_jac, (Jk.data - J).cwiseAbs().maxCoeff());
    // The elbow and the wrist frames as chain tips of shorter chains.
    for (const Poi poi : {Poi::kElbow, Poi::kWrist, Poi::kGripper}) {
      const int seg = poi == Poi::kGripper ? test::kKdlTcpSegment<Model> : poiLastJoint<Model>(poi);
      ASSERT_GE(jac.JntToJac(qk, Jk, seg), 0);
      LinearJacobian<double, Model> Jv;
      poiLinearJacobian(data, ee_T_obj, poi, Jv);
      worst_jac = std::max(worst_jac, (Jk.data.topRows(3) - Jv).cwiseAbs().maxCoeff());
    }
  }
  this->RecordProperty("max_frame_difference", ::testing::PrintToString(worst_frame));
  this->RecordProperty("max_jacobian_difference", ::testing::PrintToString(worst_jac));
  EXPECT_LT(worst_frame, 1e-9);
  EXPECT_LT(worst_jac, 1e-9);
}

}  // namespace
}  // namespace coop
