#pragma once
// One iterate of each loop, shared by the default Euler loops (local_optim.hpp,
// group_optim.hpp) and the fast solver (fast_solver.hpp, fast_group_solver.hpp),
// so that every caller evaluates exactly the same terms in the same order.

#include "coop/planner/damping.hpp"
#include "coop/planner/planner_terms.hpp"

namespace coop::detail {

/// A and b of Eq. (10) at q (LocalOptim: the transport rows and all four
/// POIs) with the parameters `p`; b alone where `with_a` is false (then
/// assembleGram forms A). Returns true when a joint-limit weight is non-zero.
template <typename Scalar, typename Model>
bool localSystem(const RobotSetup<Scalar>& robot, const Params<Scalar, Model>& p,
                 PlannerWorkspace<Scalar, Model>& ws, const JointVector<Scalar, Model>& q,
                 const Transform<Scalar>& b_T_goal, int& switches, bool with_a = true) {
  evaluateKinematics(robot, ws, q);
  ws.pose_error = poseErrorAtPose(ws, b_T_goal);
  ws.xdot.noalias() = p.K_trp * ws.pose_error;
  writeTransportRows(ws);
  for (int j = 0; j < kPoiCount; ++j) evaluatePoi(p, ws, j, switches);
  const bool limit_active = evaluateLimits(p, ws, q);
  assembleSystem<Scalar, Model, 0>(p, ws, q, with_a);
  return limit_active;
}

/// Gamma (in ws.A), Theta (in ws.b) of Eq. (13), J_obj and the desired object
/// twist xdot = K_trp x~(T_obj_d, T_obj(q)) at q, with the parameters `p` for
/// the terms and `params` for K_trp. Returns true when a joint-limit weight
/// is non-zero. `with_gamma` false: ws.A is left alone (Theta only).
template <typename Scalar, typename Model>
bool groupSystem(const RobotSetup<Scalar>& robot, const Params<Scalar, Model>& p,
                 const Params<Scalar, Model>& params, PlannerWorkspace<Scalar, Model>& ws,
                 const JointVector<Scalar, Model>& q, const Transform<Scalar>& b_T_obj_d,
                 int& switches, bool with_gamma = true) {
  evaluateKinematics(robot, ws, q);
  for (int j = kGroupFirstPoi; j < kPoiCount; ++j) evaluatePoi(p, ws, j, switches);
  const bool limit_active = evaluateLimits(p, ws, q);
  // A = Gamma, b = Theta: the POI rows only, no transport rows.
  assembleSystem<Scalar, Model, kTransportRows + 3 * kGroupFirstPoi>(p, ws, q, with_gamma);
  ws.xdot.noalias() = params.K_trp * poseError(b_T_obj_d, ws.b_T_obj);
  return limit_active;
}

/// mu^2 of the damping rule at the current J_obj: sigma_min^2 = lambda_min(J J^T)
/// by inverse iteration (damping.hpp), from a cold start or the previous vector.
/// Where the work need not be fixed (ws.fixed_work), a Cholesky test first
/// shows most steps undamped without the iteration (the same mu^2 = 0); the
/// vector is then cleared, and the next iteration starts cold. The test is
/// skipped on a warm step after a damped one (one is damped, near a
/// singularity, after another).
template <typename Scalar, typename Model>
Scalar objectDamping(const Params<Scalar, Model>& params, PlannerWorkspace<Scalar, Model>& ws,
                     bool cold) {
  Mat6<Scalar> G;  // only its lower triangle is written and read
  setGramLower<Scalar, Model::kDof, 6>(ws.J_obj.transpose(), G);
  const Scalar sigma0_squared = params.damping_sigma * params.damping_sigma;
  const Scalar rounding = Scalar(16) * std::numeric_limits<Scalar>::epsilon() * G.trace();
  const bool after_damped = !cold && ws.sigma_vector.squaredNorm() > Scalar(0);
  if (!ws.fixed_work && !after_damped && eigenvaluesExceed(G, sigma0_squared + rounding)) {
    ws.sigma_vector.setZero();
    return Scalar(0);
  }
  G.template triangularView<Eigen::StrictlyUpper>() = G.transpose();
  return dampingMuSquared(smallestEigenvalue(G, ws.sigma_vector, cold), params.damping_sigma);
}

/// What one coordinated step reports besides ws.qdot.
template <typename Scalar>
struct CoordinatedStepInfo {
  Scalar mu2 = Scalar(0);                      ///< the damping of the 6x6 inverse (0: exact)
  bool limit_active = false;                   ///< a joint-limit weight was non-zero
  Vec6<Scalar> lambda = Vec6<Scalar>::Zero();  ///< the multiplier of Eq. (14)
};

/// One step of Alg. 2's loop at q: ws.qdot = Gamma^-1 (Theta + J^T lambda)
/// (Eq. 12) with lambda of Eq. (14), the 6x6 inverse damped by the rule.
/// `cold`: start sigma_min's inverse iteration afresh (the first step).
template <typename Scalar, typename Model>
CoordinatedStepInfo<Scalar> coordinatedStep(const RobotSetup<Scalar>& robot,
                                            const Params<Scalar, Model>& params,
                                            PlannerWorkspace<Scalar, Model>& ws,
                                            const JointVector<Scalar, Model>& q,
                                            const Transform<Scalar>& b_T_obj_d, bool cold,
                                            int& switches) {
  constexpr int kDof = Model::kDof;
  CoordinatedStepInfo<Scalar> info;
  info.limit_active = groupSystem(robot, params, params, ws, q, b_T_obj_d, switches);
  // Gamma = L L^T. With Y = L^-1 J^T and z = L^-1 Theta:
  // M = J Gamma^-1 J^T = Y^T Y, J Gamma^-1 Theta = Y^T z, qdot = L^-T (z + Y lambda).
  ws.chol.compute(ws.A);
  ws.Y = ws.J_obj.transpose();
  ws.chol.forwardSubstitute(ws.Y);
  JointVector<Scalar, Model> z = ws.b;
  ws.chol.forwardSubstitute(z);
  Mat6<Scalar> M;  // only its lower triangle is written and read
  setGramLower<Scalar, kDof, 6>(ws.Y, M);
  const Vec6<Scalar> r = ws.xdot - ws.Y.transpose() * z;
  info.mu2 = objectDamping(params, ws, cold);
  M.diagonal().array() += info.mu2;
  ws.chol6.compute(M);
  info.lambda = ws.chol6.solve(r);
  ws.qdot = z + ws.Y * info.lambda;
  ws.chol.backSubstitute(ws.qdot);
  return info;
}

}  // namespace coop::detail
