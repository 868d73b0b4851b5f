#pragma once
// GroupOptim's problem as a constrained NLP, for the peers that solve it
// directly (Ipopt, NLopt LD_SLSQP). Where Algorithm 2's Euler loop stops,
// qdot = Gamma^-1 (Theta + J^T lambda) = 0 with J qdot = K_trp x~ (Eq. 11-14),
// so x~ = 0 and Theta lies in the range of J^T: the KKT conditions of
//
//   min P_group(q)  subject to  c(q) = x~(T_obj_d, T_obj(q)) = 0  (6 rows),
//                               q_min <= q <= q_max,
//
// P_group the potential of potential.hpp without the transport term and
// without the object POI (Theta of Eq. 13 has the gripper, wrist and elbow
// obstacle terms, W3 qdot_mpb and the limit term; firmware fast_group_solver.hpp
// and groupResidual in fast_solver.hpp minimise the same). Undamped only: where
// sigma_min(J_obj) < damping_sigma the loop stops off the constraint, at
// x~ = mu^2 lambda / K_trp, which this NLP does not describe.

#include "potential.hpp"

namespace coop::bench {

/// The objective of GroupOptim's NLP under the agreed pose w_T_obj_d.
PotentialProblem makeGroupProblem(const RobotSetup<double>& robot, const Params<double>& params,
                                  const Transform<double>& w_T_obj_d,
                                  const ObstacleSet<double, kMaxObstacles>& w_obstacles);

/// c(q) = x~(T_obj_d, T_obj(q)) = [p_d - p(q); log(R_d R(q)^T)] and, when
/// jacobian is non-null, its exact derivative dc/dq = -[J_v; J_r^-1(phi) J_w]
/// (the rotation error's body-frame rate is -omega, and d log = J_r^-1).
Vec6<double> poseConstraint(const PotentialProblem& problem, const JointVector<double>& q,
                            Jacobian<double>* jacobian);

/// Central finite differences of poseConstraint (step h), to check the Jacobian.
Jacobian<double> poseConstraintFd(const PotentialProblem& problem, const JointVector<double>& q,
                                  double h = 1e-6);

}  // namespace coop::bench
