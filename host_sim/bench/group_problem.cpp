#include "group_problem.hpp"

namespace coop::bench {

PotentialProblem makeGroupProblem(const RobotSetup<double>& robot, const Params<double>& params,
                                  const Transform<double>& w_T_obj_d,
                                  const ObstacleSet<double, kMaxObstacles>& w_obstacles) {
  PotentialProblem p = makePotentialProblem(robot, params, w_T_obj_d, w_obstacles);
  p.with_transport = false;
  p.first_poi = kGroupFirstPoi;
  return p;
}

Vec6<double> poseConstraint(const PotentialProblem& problem, const JointVector<double>& q,
                            Jacobian<double>* jacobian) {
  KinematicsData<double> kin;
  forwardKinematics(kin, q);
  const Vec6<double> c = poseError(problem.b_T_goal, objectPose(kin, problem.robot.ee_T_obj));
  if (jacobian != nullptr) {
    Jacobian<double> J;
    objectJacobian(kin, problem.robot.ee_T_obj, J);
    jacobian->topRows<3>() = -J.topRows<3>();
    jacobian->bottomRows<3>() =
        -rightJacobianInverseSO3(Vec3<double>(c.tail<3>())) * J.bottomRows<3>();
  }
  return c;
}

Jacobian<double> poseConstraintFd(const PotentialProblem& problem, const JointVector<double>& q,
                                  double h) {
  Jacobian<double> J;
  for (int i = 0; i < PandaModel::kDof; ++i) {
    JointVector<double> a = q;
    JointVector<double> b = q;
    a(i) += h;
    b(i) -= h;
    J.col(i) =
        (poseConstraint(problem, a, nullptr) - poseConstraint(problem, b, nullptr)) / (2 * h);
  }
  return J;
}

}  // namespace coop::bench
