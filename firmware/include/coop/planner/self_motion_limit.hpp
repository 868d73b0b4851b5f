#pragma once
// The self-motion rate limit between two coordinated references (beyond the
// paper). GroupOptim fixes only the object's pose; along the arm's self-motion
// (the null space of J_obj) its 5 s-horizon optimum can swing from one cycle
// to the next when an obstacle term switches off (measured in coop-sim: an
// iiwa's A3 at 25 rad/s per 10 ms reference when the stick left its elbow).
// The interpolator cannot follow such a step inside the joint speed limits, so
// it slows single joints, the joints stop moving together, and the set-point
// leaves the agreed object pose: the team squeezes the object.
//
// The limit first moves q_prev onto q_ref's object pose across the self-motion
// (Gauss-Newton steps along the rows of J_obj, restoreConstraint): q0, the
// object's motion, which is never slowed. The rest of the step, q_ref - q0,
// is self-motion; its null-space part n at q0 is scaled so that no joint
// moves faster along it than self_motion_rate * qdot_max per
// reference_period, and q0 + s n is projected back onto the object pose.
// Starting from q0 rather than splitting q_ref - q_prev at q_prev keeps the
// chord's curvature out of the correction (with a 0.3 rad swing, splitting at
// q_prev let the projection add up to 60 % to the allowed self-motion). A
// fixed amount of work: 2 x kSelfMotionProjections projections.
// If the projection does not land on q_ref's object pose within
// selfMotionTolerance(), q_ref is kept as it is (the unlimited reference).
// Every call with the limit on runs the same steps, limited or not.

#include <cmath>
#include <limits>

#include "coop/planner/fast_group_solver.hpp"

namespace coop {

/// Gauss-Newton projections back onto the object pose after the scaling.
inline constexpr int kSelfMotionProjections = 4;

/// The largest object-pose error (position [m] and rotation [rad] combined)
/// a limited reference may keep: a few hundred units in the last place.
template <typename Scalar>
constexpr Scalar selfMotionTolerance() {
  return Scalar(256) * std::numeric_limits<Scalar>::epsilon();
}

/// What the limit did to one reference.
template <typename Scalar>
struct SelfMotionLimit {
  Scalar scale = Scalar(1);  ///< factor applied to the null-space step (1: untouched)
  bool applied = false;      ///< true when the limited reference replaced q_ref
};

/// Limits q_ref's self-motion against the previous reference q_prev (both
/// inside the position limits). ws must be prepared for params (any planner
/// call does that); its kinematics are overwritten. Keeps q_ref when the limit
/// is off (self_motion_rate == 0) or the null-space step is within it.
template <typename Scalar, typename Model>
SelfMotionLimit<Scalar> limitSelfMotion(const RobotSetup<Scalar>& robot,
                                        const Params<Scalar, Model>& params,
                                        PlannerWorkspace<Scalar, Model>& ws,
                                        const JointVector<Scalar, Model>& q_prev,
                                        JointVector<Scalar, Model>& q_ref) {
  constexpr int kDof = Model::kDof;
  using Joints = JointVector<Scalar, Model>;
  SelfMotionLimit<Scalar> out;
  if (!(params.self_motion_rate > Scalar(0))) return out;
  detail::forgetKinematics(ws);  // the kinematics in ws may be another robot's

  // The target: q_ref's object pose. q0: q_prev moved onto it across the
  // self-motion (the object's motion, nothing else).
  detail::evaluateKinematics(robot, ws, q_ref);
  const Transform<Scalar> b_T_obj_ref = ws.b_T_obj;
  Joints q0 = q_prev;
  (void)detail::restoreConstraint(robot, ws, b_T_obj_ref, kSelfMotionProjections, q0);
  // The rest of the step, q_ref - q0, is self-motion: its part in the null
  // space of J_obj(q0) (the chord's curvature left out).
  detail::evaluateKinematics(robot, ws, q0);
  detail::factorObjectGram(ws.J_obj, ws.chol6);
  Eigen::Matrix<Scalar, 6, kDof> Y = ws.J_obj;  // Y = L^-1 J, Y^T Y the row-space projector
  ws.chol6.forwardSubstitute(Y);
  const Joints chord = q_ref - q0;
  const Joints null = chord - Y.transpose() * (Y * chord);

  for (int i = 0; i < kDof; ++i) {
    const Scalar allowed = params.self_motion_rate *
                           Scalar(Model::kQdotMax[static_cast<std::size_t>(i)]) *
                           params.reference_period;
    const Scalar moved = std::abs(null(i));
    if (moved > allowed) out.scale = std::min(out.scale, allowed / moved);
  }
  // The same work whether or not the step is limited (a constant-time cycle);
  // only the choice at the end depends on it.
  Joints q = q0 + out.scale * null;
  (void)detail::restoreConstraint(robot, ws, b_T_obj_ref, kSelfMotionProjections, q);
  detail::evaluateKinematics(robot, ws, q);
  const Scalar error = poseError(b_T_obj_ref, ws.b_T_obj).norm();
  if (out.scale < Scalar(1) && q.allFinite() && error <= selfMotionTolerance<Scalar>()) {
    q_ref = q;
    out.applied = true;
  }
  return out;
}

}  // namespace coop
