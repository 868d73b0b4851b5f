// Forward kinematics and Jacobians against orocos KDL built from the same
// modified-DH table with KDL::Frame::DH_Craig1989.
#include <gtest/gtest.h>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <random>

#include "coop/kinematics.hpp"
#include "support/kdl_panda.hpp"
#include "support/random_joints.hpp"

namespace coop {
namespace {

using test::pandaChain;

double frameDifference(const KDL::Frame& k, const Transform<double>& t) {
  double worst = 0.0;
  for (int r = 0; r < 3; ++r) {
    worst = std::max(worst, std::abs(k.p(r) - t.p(r)));
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(k.M(r, c) - t.R(r, c)));
  }
  return worst;
}

TEST(KdlAgreement, FramesAndJacobiansMatchKdl) {
  Transform<double> ee_T_obj;
  ee_T_obj.R = expSO3(Vec3<double>(0.1, 0.2, -0.3));
  ee_T_obj.p = Vec3<double>(0.171109, 0.01, 0.02);
  const KDL::Chain chain = pandaChain(ee_T_obj);
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  KDL::JntArray qk(PandaModel::kDof);
  KDL::Jacobian Jk(PandaModel::kDof);
  std::mt19937 rng(5);
  KinematicsData<double> data;
  double worst_frame = 0.0;
  double worst_jac = 0.0;
  for (int n = 0; n < 500; ++n) {
    const JointVector<double> q = test::randomJoints(rng);
    for (int i = 0; i < PandaModel::kDof; ++i) qk(static_cast<unsigned>(i)) = q(i);
    forwardKinematics(data, q);
    KDL::Frame f;
    for (int seg = 1; seg <= PandaModel::kDof; ++seg) {
      ASSERT_GE(fk.JntToCart(qk, f, seg), 0);
      worst_frame = std::max(worst_frame, frameDifference(f, data.frames[std::size_t(seg)]));
    }
    ASSERT_GE(fk.JntToCart(qk, f, PandaModel::kDof + 1), 0);
    worst_frame = std::max(worst_frame, frameDifference(f, data.tcp));
    ASSERT_GE(fk.JntToCart(qk, f), 0);
    worst_frame = std::max(worst_frame, frameDifference(f, objectPose(data, ee_T_obj)));

    Jacobian<double> J;
    objectJacobian(data, ee_T_obj, J);
    ASSERT_GE(jac.JntToJac(qk, Jk), 0);
    worst_jac = std::max(worst_jac, (Jk.data - J).cwiseAbs().maxCoeff());
    // The elbow (frame 4) and the wrist (frame 7) as chain tips of shorter chains.
    for (const Poi poi : {Poi::kElbow, Poi::kWrist, Poi::kGripper}) {
      const int seg = poi == Poi::kGripper ? PandaModel::kDof + 1 : poiLastJoint(poi);
      ASSERT_GE(jac.JntToJac(qk, Jk, seg), 0);
      LinearJacobian<double> Jv;
      poiLinearJacobian(data, ee_T_obj, poi, Jv);
      worst_jac = std::max(worst_jac, (Jk.data.topRows(3) - Jv).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst_frame, 1e-9);
  EXPECT_LT(worst_jac, 1e-9);
}

}  // namespace
}  // namespace coop
