#pragma once
// GroupOptim, the paper's Algorithm 2 (lines 6-17): under the agreed object
// pose T_obj_d, N steps of q += qdot dt with the equality-constrained solution
// of Eq. (11): qdot = Gamma^-1 (Theta + J^T lambda) (12), Gamma and Theta of
// Eq. (13) with Theta = sum J^T W2 v_obs + W3 qdot_mpb (the paper prints W3 qdot_d:
// a typo), lambda of (14) with the damped 6x6 inverse (damping.hpp), and
// xdot_d = K_trp x~(T_obj_d, T_obj(q)). POIs: gripper, wrist, elbow (the object
// is left out: its motion is fixed by the agreement).

#include "coop/planner/fast_group_solver.hpp"
#include "coop/planner/planner_step.hpp"
#include "coop/planner/validation.hpp"

namespace coop {

/// Plans the reference under the agreement w_T_obj_d (world frame), starting
/// from q_now. Returns kOk and fills `out`, or an error status and leaves
/// `out` untouched; the input checks are those of localOptim.
template <typename Scalar, typename Model>
Status groupOptim(const RobotSetup<Scalar>& robot, const Params<Scalar, Model>& params,
                  PlannerWorkspace<Scalar, Model>& ws, const JointVector<Scalar, Model>& q_now,
                  const Transform<Scalar>& w_T_obj_d,
                  const ObstacleSet<Scalar, kMaxObstacles>& w_obstacles,
                  GroupResult<Scalar, Model>& out) {
  constexpr int kDof = Model::kDof;
  static_assert(kDof > 0, "a model has joints");
  GainShape shape;
  const Status input = validatePlannerCall(robot, params, q_now, w_T_obj_d, w_obstacles, shape);
  if (input != Status::kOk) return input;
  if (params.solver == Solver::kFast) {
#if defined(COOP_PLANNER_NO_FAST_SOLVER)
    return Status::kInvalidArgument;  // left out of this build (flash-constrained images)
#else
    return detail::fastGroupOptim(robot, params, ws, q_now, w_T_obj_d, w_obstacles, shape, out);
#endif
  }

#if defined(COOP_PLANNER_NO_EULER_SOLVER)
  return Status::kInvalidArgument;  // Solver::kEuler left out of this build (flash-constrained)
#else
  detail::prepare(params, shape, robot, w_obstacles, ws);
  const Transform<Scalar> b_T_obj_d = robot.w_T_b.inverse() * w_T_obj_d;
  const Scalar dt = params.dt_itr;
  const int steps = params.steps();
  GroupResult<Scalar, Model> result;
  JointVector<Scalar, Model> q = q_now.cwiseMax(ws.q_lo).cwiseMin(ws.q_hi);
  int step = 0;
  for (; step < steps; ++step) {
    const detail::CoordinatedStepInfo<Scalar> info = detail::coordinatedStep(
        robot, params, ws, q, b_T_obj_d, step == 0, result.convergence.switches);
    result.limit_active = result.limit_active || info.limit_active;
    result.damped = result.damped || (info.mu2 > Scalar(0));

    detail::addJointCosts(params, ws, kGroupFirstPoi, dt, result.cost);
    result.clamped = detail::integrateClamped(ws, dt, q) || result.clamped;
    if (params.early_exit_qdot > Scalar(0) && ws.qdot.norm() < params.early_exit_qdot) {
      ++step;
      break;
    }
  }
  if (!q.allFinite() || !ws.qdot.allFinite()) return Status::kNonFinite;
  detail::evaluatePose(robot, ws, q);
  result.q_d = q;
  result.w_T_obj = robot.w_T_b * ws.b_T_obj;
  result.convergence.last_qdot = ws.qdot.norm();
  result.convergence.steps = step;
  result.limit_active = result.limit_active || result.clamped;
  out = result;
  return Status::kOk;
#endif
}

}  // namespace coop
