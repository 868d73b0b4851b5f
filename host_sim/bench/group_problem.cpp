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
  const auto c = [&](const JointVector<double>& x) { return poseConstraint(problem, x, nullptr); };
  return centralDifferences<6>(c, q, h);
}

}  // namespace coop::bench
