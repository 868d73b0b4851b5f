#pragma once
// Test-side references for the self-motion limit: the null-space part of a
// joint step and the projection of q onto an object pose, with Eigen's LDLT
// (not the planner's fixed Cholesky) so the tests check the planner against
// an independent computation.

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "coop/kinematics/jacobian.hpp"
#include "coop/kinematics/pose_error.hpp"
#include "coop/planner/robot_setup.hpp"

namespace coop::test {

/// The object frame's pose in the robot's base frame at q.
template <typename Model>
Transform<double> baseObjectPose(const RobotSetup<double>& robot,
                                 const JointVector<double, Model>& q) {
  KinematicsData<double, Model> kin;
  forwardKinematics(kin, q);
  return objectPose(kin, robot.ee_T_obj);
}

/// The part of the joint step d in the null space of J_obj(q).
template <typename Model>
JointVector<double, Model> nullSpacePart(const RobotSetup<double>& robot,
                                         const JointVector<double, Model>& q,
                                         const JointVector<double, Model>& d) {
  KinematicsData<double, Model> kin;
  forwardKinematics(kin, q);
  Jacobian<double, Model> J;
  objectJacobian(kin, robot.ee_T_obj, J);
  const Mat6<double> G = J * J.transpose();
  return d - J.transpose() * G.ldlt().solve(J * d);
}

/// The smallest singular value of J_obj(q).
template <typename Model>
double sigmaMin(const RobotSetup<double>& robot, const JointVector<double, Model>& q) {
  KinematicsData<double, Model> kin;
  forwardKinematics(kin, q);
  Jacobian<double, Model> J;
  objectJacobian(kin, robot.ee_T_obj, J);
  const Eigen::SelfAdjointEigenSolver<Mat6<double>> eig(J * J.transpose());
  return std::sqrt(std::max(eig.eigenvalues().minCoeff(), 0.0));
}

/// q moved onto the base-frame object pose `target` by Gauss-Newton steps.
template <typename Model>
JointVector<double, Model> projectedOnto(const RobotSetup<double>& robot,
                                         const Transform<double>& target,
                                         JointVector<double, Model> q) {
  for (int it = 0; it < 20; ++it) {
    KinematicsData<double, Model> kin;
    forwardKinematics(kin, q);
    Jacobian<double, Model> J;
    objectJacobian(kin, robot.ee_T_obj, J);
    const Vec6<double> e = poseError(target, objectPose(kin, robot.ee_T_obj));
    const Mat6<double> G = J * J.transpose();
    q += J.transpose() * G.ldlt().solve(e);
  }
  return q;
}

}  // namespace coop::test
