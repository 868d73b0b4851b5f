#pragma once
// LocalOptim, the paper's Algorithm 1: from q_now, N = T_itr / dt_itr steps of
// q += A^-1 b dt_itr with A, b of Eq. (10) and xdot_trp = K_trp x~(T_goal, T_obj(q))
// (Eq. 3), all four POIs (object, gripper, wrist, elbow), solved by Cholesky.

#include "coop/planner/fast_solver.hpp"
#include "coop/planner/planner_step.hpp"
#include "coop/planner/validation.hpp"

namespace coop {

/// Plans the robot's own optimum. Inputs in the world frame: w_T_goal is the
/// desired object pose, w_obstacles the obstacles. Preconditions: none (all
/// inputs are validated); `ws` needs no initialisation.
/// Returns kOk and fills `out`, or an error status and leaves `out` untouched
/// (non-finite input, q_now outside the limits by more than q_tolerance, an
/// invalid rotation, a weight that is not SPD, dt_itr <= 0, ...).
template <typename Scalar, typename Model>
Status localOptim(const RobotSetup<Scalar>& robot, const Params<Scalar, Model>& params,
                  PlannerWorkspace<Scalar, Model>& ws, const JointVector<Scalar, Model>& q_now,
                  const Transform<Scalar>& w_T_goal,
                  const ObstacleSet<Scalar, kMaxObstacles>& w_obstacles,
                  LocalResult<Scalar, Model>& out) {
  GainShape shape;
  const Status input = validatePlannerCall(robot, params, q_now, w_T_goal, w_obstacles, shape);
  if (input != Status::kOk) return input;
  if (params.solver == Solver::kFast) {
#if defined(COOP_PLANNER_NO_FAST_SOLVER)
    return Status::kInvalidArgument;  // left out of this build (flash-constrained images)
#else
    return detail::fastLocalOptim(robot, params, ws, q_now, w_T_goal, w_obstacles, shape, out);
#endif
  }

#if defined(COOP_PLANNER_NO_EULER_SOLVER)
  return Status::kInvalidArgument;  // Solver::kEuler left out of this build (flash-constrained)
#else
  detail::prepare(params, shape, robot, w_obstacles, ws);
  const Transform<Scalar> b_T_goal = robot.w_T_b.inverse() * w_T_goal;
  const Scalar dt = params.dt_itr;
  const int steps = params.steps();
  LocalResult<Scalar, Model> result;
  JointVector<Scalar, Model> q = q_now.cwiseMax(ws.q_lo).cwiseMin(ws.q_hi);
  int step = 0;
  for (; step < steps; ++step) {
    result.limit_active =
        detail::localSystem(robot, params, ws, q, b_T_goal, result.convergence.switches) ||
        result.limit_active;
    ws.chol.compute(ws.A);
    ws.qdot = ws.chol.solve(ws.b);

    const Vec6<Scalar> e_trp =
        ws.R.template topRows<kTransportRows>() * ws.qdot - ws.t.template head<kTransportRows>();
    result.cost.trp += Scalar(0.5) * e_trp.squaredNorm() * dt;
    detail::addJointCosts(params, ws, 0, dt, result.cost);
    result.clamped = detail::integrateClamped(ws, dt, q) || result.clamped;
    if (params.early_exit_qdot > Scalar(0) && ws.qdot.norm() < params.early_exit_qdot) {
      ++step;
      break;
    }
  }
  if (!q.allFinite() || !ws.qdot.allFinite()) return Status::kNonFinite;
  detail::evaluatePose(robot, ws, q);
  result.q_d0 = q;
  result.w_T_obj_d0 = robot.w_T_b * ws.b_T_obj;
  result.convergence.last_qdot = ws.qdot.norm();
  result.convergence.steps = step;
  result.limit_active = result.limit_active || result.clamped;
  out = result;
  return Status::kOk;
#endif
}

}  // namespace coop
