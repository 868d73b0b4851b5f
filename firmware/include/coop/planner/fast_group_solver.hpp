#pragma once
// The fast GroupOptim (params.solver = kFast): the point where the constrained
// Euler loop of Alg. 2 stops, found by Newton steps along the constraint.
//
// Where that loop stops. qdot = Gamma^-1 (Theta + J^T lambda) = 0 with J qdot =
// K_trp x~ means x~(T_obj_d, T_obj(q)) = 0 and Theta in the range of J^T: the
// KKT conditions of Eq. (11) at zero velocity, i.e. of
//   min P(q)  subject to  x~(T_obj_d, T_obj(q)) = 0,
// P the smooth law's potential of the gripper, wrist and elbow terms, the
// manipulability and the joint-limit terms (Theta = -grad P, fast_solver.hpp).
// For a 7-joint arm the constraint leaves a curve, the arm's self-motion at the
// agreed object pose. On the curve the Euler flow is a descent of P in the
// metric Gamma (dP/dt = -qdot^T Gamma qdot): it slides downhill along the curve
// from where it reaches it and stops at the first local minimum of P it meets.
//
// The solver does the same in a few long steps:
//  0. Approach: where the flow reaches the curve decides on which side of a
//     hump of P it slides down, and on the way there it also drifts along the
//     curve. So the solver first runs kFastGroupApproachSteps coarse Euler steps
//     of Alg. 2 itself (kFastGroupApproachDt each: 1 s of the flow, in which x~
//     shrinks to 4 % for K_trp = 3). Without them, 7 of 1200 random robots
//     (CONVERGENCE.md; none of the paper cases) projected onto the far side
//     of a hump and found the neighbouring minimum; with them, none.
//  1. Restoration: Gauss-Newton steps q += J^T (J J^T)^-1 x~ (minimum norm)
//     put q on the curve (kFastGroupProjections after the approach, then
//     kFastGroupRestorations after every trial step).
//  2. Per iteration, at q on the curve: the least-squares multiplier
//     lambda = -(J J^T)^-1 J Theta, the curve's unit tangent z (null vector of
//     J), the slope g = dP/ds = -z^T Theta and the curvature c = z^T W z of
//     the Lagrangian along z (W = -d(Theta + J^T lambda)/dq at fixed lambda,
//     exactly, contracted with z as it is computed rather than formed:
//     groupCurvature in potential_hessian.hpp, from each point's second
//     derivative along z, kinematics/directional_motion.hpp). The
//     step s z is the 1-D Newton step -g / c, or a full trust-region step
//     downhill where c <= 0, at most kFastGroupTrustRegion rad per joint.
//  3. Line search: trial points at fractions fastGroupFraction of the step,
//     each restored onto the curve and its P evaluated; the longest trial that
//     decreases P enough (Armijo) is taken, but only while P has been falling
//     along the trials seen so far: a rise between two trials marks a hump of
//     P on the curve, beyond which the Euler flow would not go. A Newton
//     step inside the trust region on positive curvature (the minimum of P's
//     quadratic model) is taken in full wherever that decreases P enough.
//     Where the predicted decrease is below P's rounding (|g s| < 100 x 16 eps |P|),
//     the full Newton step is taken instead (it is then far too short to
//     pass a hump), so the last digits come from the slope, not from P.
// So every accepted iterate is on the curve and P only decreases along them
// (to rounding);
// the result is the local minimum the Euler flow reaches from the same side.
//  4. Polish: kFastGroupPolishIterations Newton steps on the fixed point of
//     the loop itself, F(q, lambda) = 0 of groupResidual (where Alg. 2's
//     coordinated step qdot vanishes: damping included, the original
//     parameters), on F's exact Jacobian (groupResidualJacobian: the
//     Hessian, the object Jacobian's derivative and that of the damping's
//     sigma_min); each takes the longest of a fixed set of fractions that
//     reduces |F|, or, where none does (a kink of the damping rule), one
//     Euler step of the loop. From an undamped point on the curve it moves
//     nothing measurable (F = 0 there already) unless the point came out
//     damped.
// The damped path. Where the 6x6 inverse is damped (sigma_min(J_obj) <
// damping_sigma) the loop stops off the curve, at x~ = mu^2 lambda / K_trp,
// where steps 1-3 would not go (restored onto the curve of a nearly stretched
// arm, q jumps by up to 2.9 rad). So when the approach ends damped, the polish
// starts from the approach's end instead (result.damped tells that the result
// is damped). Steps 1-3 still run, and their result is dropped (q goes back
// to the approach's end):
// both paths do the same work, so the cycle costs the same near a singularity
// as anywhere else. Measured on the 16 near-stretched starts of
// test_fast_solver: all reach the 50 s Euler run's damped fixed point to
// 6e-14 rad.
//
// Cost, the same for every input: the approach steps, min(params.fast_iterations,
// kFastGroupIterations) iterations that each evaluate the same terms (the
// system and its exact curvature along the curve at q, every trial with its
// restoration), and
// the polish steps with every fraction and the Euler step evaluated. Only
// early_exit_qdot > 0 shortens it (the approach takes the same time in
// kFastGroupShortApproachSteps longer steps where that ends undamped, the
// projections and restorations stop once settled (projectionSettled), a
// Cholesky test spares the damping rule's inverse iteration where a step is
// undamped (objectDamping), the iterations stop at a minimum below it, and
// the polish is skipped where they stopped there and that point is undamped).
// fast_solver_instructions.cmake counts both paths.
// Results: convergence.steps = iterations whose start was not stationary (KKT
// residual above fastTolerance (1 + |Theta|)), last_qdot = |qdot| of Alg. 2's
// step at the result with the original parameters; on the damped path steps
// = the polish iterations.

#include "coop/planner/fast_solver.hpp"
#include "coop/planner/fixed_lu.hpp"
#include "coop/planner/planner_step.hpp"

namespace coop::detail {

/// Coarse Euler steps of Alg. 2 from q_now before the Newton phase, and their
/// length [s] (the coarse preset's dt_itr: stable for the paper's gains).
inline constexpr int kFastGroupApproachSteps = 20;
template <typename Scalar>
inline constexpr Scalar kFastGroupApproachDt = Scalar(0.05);
/// With early exit, the approach first takes the same 1 s of the flow in
/// kFastGroupShortApproachSteps steps (K_trp dt = 0.6 for the paper's gains:
/// x~ shrinks to 1 %). Measured: on 3,200 random robots (seeds 1, 11-13) the
/// early exit then lands within 1e-6 rad of the Euler point wherever the
/// default lands within 1e-8 (CONVERGENCE.md (k)). Where it ends damped the
/// full approach runs instead: the polish needs its finer end to reach the
/// damped fixed point in kFastGroupPolishIterations (10 steps of 0.1 s miss
/// one of test_fast_solver's damped starts by 1.4e-6 rad, section (i)).
inline constexpr int kFastGroupShortApproachSteps = 5;
template <typename Scalar>
inline constexpr Scalar kFastGroupShortApproachDt = Scalar(0.2);
/// Newton iterations along the constraint: at most this many (and at most
/// params.fast_iterations). Measured: at most 8 until stationary on 200
/// random robots and 6 on the 12 paper cases (CONVERGENCE.md (c)); with the
/// polish after them, 6 land every one of 3,200 random robots where the
/// default lands (4 miss 3 of them: CONVERGENCE.md (j)). 8 covers both.
inline constexpr int kFastGroupIterations = 8;
/// Gauss-Newton steps from there onto the constraint before the first iteration.
inline constexpr int kFastGroupProjections = 6;
/// Gauss-Newton steps that put every trial point back onto the constraint
/// (their error squares with each). Measured on 3,200 random robots: 1, 2, 3
/// and 4 land every one where the others do (CONVERGENCE.md (j)); 2 keeps a
/// step of margin.
inline constexpr int kFastGroupRestorations = 2;
/// Trial step fractions of the line search, increasing.
inline constexpr int kFastGroupTrials = 4;
template <typename Scalar>
constexpr Scalar fastGroupFraction(int k) {
  return k == 0 ? Scalar(0.1) : k == 1 ? Scalar(0.25) : k == 2 ? Scalar(0.5) : Scalar(1);
}
/// Longest joint move of one step along the constraint [rad].
template <typename Scalar>
inline constexpr Scalar kFastGroupTrustRegion = Scalar(0.25);

/// Newton steps on the Euler loop's fixed point F(q, lambda) = 0, on either
/// path. Measured (exact Jacobian, 2026-12-18): 3 reach the 50 s Euler run's
/// damped fixed point to 1.7e-9 rad on the 16 near-stretched starts of
/// test_fast_solver, 4 to 5.8e-14; 2 miss one by 4.1e-5.
inline constexpr int kFastGroupPolishIterations = 4;
/// The Euler step [s] the polish takes where no Newton fraction reduces |qdot|.
template <typename Scalar>
inline constexpr Scalar kFastGroupFallbackDt = Scalar(0.05);
/// Trial fractions of a polish step, decreasing.
inline constexpr int kFastGroupPolishTrials = 3;
template <typename Scalar>
constexpr Scalar fastPolishFraction(int k) {
  return k == 0 ? Scalar(1) : k == 1 ? Scalar(0.5) : Scalar(0.25);
}

/// chol := the Cholesky factor of J J^T + (mu2 + 16 eps tr(J J^T)) I, J = J_obj
/// (the shift keeps it positive definite where J is exactly singular; mu2 the
/// damping, for the polish's Newton step).
template <typename Scalar, int kDof>
void factorObjectGram(const Eigen::Matrix<Scalar, 6, kDof>& J, FixedCholesky<Scalar, 6>& chol,
                      Scalar mu2 = Scalar(0)) {
  Mat6<Scalar> G;  // only its lower triangle is written and read
  setGramLower<Scalar, kDof, 6>(J.transpose(), G);
  G.diagonal().array() += mu2 + Scalar(16) * std::numeric_limits<Scalar>::epsilon() * G.trace();
  chol.compute(G);
}

/// `iterations` Gauss-Newton steps q += J^T (J J^T)^-1 x~(T_obj_d, T_obj(q)),
/// clamped to the position limits; fewer where a step moves no joint by more
/// than `settled` [rad] (0: never). Returns true when a clamp engaged.
/// Overwrites ws.kin, ws.b_T_obj, ws.J_obj and ws.chol6.
template <typename Scalar, typename Model>
bool restoreConstraint(const RobotSetup<Scalar>& robot, PlannerWorkspace<Scalar, Model>& ws,
                       const Transform<Scalar>& b_T_obj_d, int iterations,
                       JointVector<Scalar, Model>& q, Scalar settled = Scalar(0)) {
  bool clamped = false;
  for (int i = 0; i < iterations; ++i) {
    evaluateKinematics(robot, ws, q);
    const Vec6<Scalar> x = poseError(b_T_obj_d, ws.b_T_obj);
    factorObjectGram(ws.J_obj, ws.chol6);
    const JointVector<Scalar, Model> step = ws.J_obj.transpose() * ws.chol6.solve(x);
    const JointVector<Scalar, Model> free = q + step;
    q = free.cwiseMax(ws.q_lo).cwiseMin(ws.q_hi);
    clamped = clamped || (q - free).cwiseAbs().maxCoeff() > Scalar(0);
    if (settled > Scalar(0) && step.cwiseAbs().maxCoeff() < settled) break;
  }
  return clamped;
}

/// Where the work need not be fixed (early exit), the projections after the
/// approach and the restorations of the trials stop after a step below
/// sqrt(eps) rad: Gauss-Newton converges quadratically, so the next would
/// move q by about eps.
template <typename Scalar, typename Model>
Scalar projectionSettled(const PlannerWorkspace<Scalar, Model>& ws) {
  return ws.fixed_work ? Scalar(0) : std::sqrt(std::numeric_limits<Scalar>::epsilon());
}

/// groupResidualJacobian's terms besides H: A := C(lambda) - A (A = H on
/// entry) and B (see there). Out of line with COOP_PLANNER_NOINLINE: its
/// locals are on the stack only while it runs.
template <typename Scalar, typename Model>
COOP_PLANNER_NOINLINE void groupResidualJacobianTerms(const Params<Scalar, Model>& params,
                                                      const PlannerWorkspace<Scalar, Model>& ws,
                                                      const Vec6<Scalar>& lambda, Scalar mu2,
                                                      const Transform<Scalar>& b_T_obj_d,
                                                      JointMatrix<Scalar, Model>& A,
                                                      Jacobian<Scalar, Model>& B) {
  constexpr int kDof = Model::kDof;
  const Vec3<Scalar> p_obj = ws.b_T_obj.p;
  const Vec6<Scalar> u = ws.sigma_vector;
  JointMatrix<Scalar, Model> C;  // C(lambda), then C(u)
  contractedJacobianDerivative(ws.kin, kDof, p_obj, Vec3<Scalar>(lambda.template head<3>()),
                               Vec3<Scalar>(lambda.template tail<3>()), C);
  A = C - A;
  const Vec6<Scalar> x = poseError(b_T_obj_d, ws.b_T_obj);
  const Mat3<Scalar> Jr_inv = rightJacobianInverseSO3(Vec3<Scalar>(x.template tail<3>()));
  for (int c = 0; c < kDof; ++c) {  // a column at a time: no 6 x kDof temporary
    Vec6<Scalar> dx;
    dx.template head<3>() = ws.J_obj.col(c).template head<3>();
    dx.template tail<3>().noalias() = Jr_inv * ws.J_obj.col(c).template tail<3>();
    B.col(c).noalias() = -params.K_trp * dx;
  }
  contractedJacobianDerivative(ws.kin, kDof, p_obj, Vec3<Scalar>(u.template head<3>()),
                               Vec3<Scalar>(u.template tail<3>()), C);
  const JointVector<Scalar, Model> Jtu = ws.J_obj.transpose() * u;
  const Scalar damped = mu2 > Scalar(0) ? Scalar(1) : Scalar(0);
  const JointVector<Scalar, Model> g = (-Scalar(2) * damped) * (C.transpose() * Jtu);
  B.noalias() -= lambda * g.transpose();
}

/// The blocks of the exact Jacobian of groupResidual's F with respect to
/// (q, lambda) that depend on q, at the point groupResidual last evaluated
/// (ws: its kinematics, J_obj and sigma_min's vector; mu2 its damping):
///   dF/d(q, lambda) = [ A  J^T    ],  A = d(Theta + J^T lambda)/dq = C(lambda) - H,
///                     [ B  -mu^2 I ]  B = K_trp dx~/dq - lambda g^T,
/// dx~/dq = -[J_v; Jr^-1(phi) J_w], H = -dTheta/dq (potential_hessian.hpp,
/// with the gain-weighted `pe`), C(y) = d(J^T y)/dq (jacobian_derivative.hpp),
/// g = dmu^2/dq = -d sigma_min^2/dq = -2 C(u)^T J^T u where damped (u the unit
/// vector of lambda_min(J J^T)), 0 where not; evaluated either way (fixed
/// work). H is computed here, the rest in groupResidualJacobianTerms: the two
/// call chains under the polish are then on the stack one after the other
/// (the M7 image's high-water mark is under the polish).
template <typename Scalar, typename Model>
void groupResidualJacobian(const Params<Scalar, Model>& pe, const Params<Scalar, Model>& params,
                           PlannerWorkspace<Scalar, Model>& ws, const JointVector<Scalar, Model>& q,
                           const Vec6<Scalar>& lambda, Scalar mu2,
                           const Transform<Scalar>& b_T_obj_d, JointMatrix<Scalar, Model>& A,
                           Jacobian<Scalar, Model>& B) {
  groupHessian(pe, ws, q, A);
  groupResidualJacobianTerms(params, ws, lambda, mu2, b_T_obj_d, A, B);
}

/// The Newton step (dq, dlambda) = -[A J^T; B -mu^2 I]^-1 F of the polish,
/// without forming the (kDof + 6)-square matrix (1.3 KiB of stack on the
/// M7): with N = J J^T + mu^2 I (SPD where J has full rank or mu^2 > 0),
/// eliminating the multiplier rows gives the kDof-square Schur complement
///   S = A + J^T N^-1 (B - J A),  S dq = -F1 - J^T N^-1 (F2 - J F1),
///   dlambda = N^-1 ((B - J A) dq + F2 - J F1),
/// and det [A J^T; B -mu^2 I] = +-det N det S, so S is singular exactly where
/// the full matrix is. A is overwritten.
template <typename Scalar, typename Model>
COOP_PLANNER_NOINLINE Eigen::Matrix<Scalar, Model::kDof + 6, 1> kktNewtonStep(
    JointMatrix<Scalar, Model>& A, const Jacobian<Scalar, Model>& B,
    const Jacobian<Scalar, Model>& J, Scalar mu2,
    const Eigen::Matrix<Scalar, Model::kDof + 6, 1>& F) {
  constexpr int kDof = Model::kDof;
  using Joints = JointVector<Scalar, Model>;
  FixedCholesky<Scalar, 6> chol;  // of N
  factorObjectGram(J, chol, mu2);
  const Joints F1 = F.template head<kDof>();
  const Vec6<Scalar> y = chol.solve(Vec6<Scalar>(F.template tail<6>() - J * F1));
  Jacobian<Scalar, Model> X = B;  // B - J A, then N^-1 (B - J A)
  X.noalias() -= J * A;
  for (int c = 0; c < kDof; ++c) X.col(c) = chol.solve(Vec6<Scalar>(X.col(c)));
  addTransposedProduct<Scalar, 6, kDof>(J, X, A);
  const Joints dq = luSolveInPlace<Scalar, kDof>(A, Joints(-F1 - J.transpose() * y));
  Eigen::Matrix<Scalar, kDof + 6, 1> delta;
  delta.template head<kDof>() = dq;
  delta.template tail<6>() = X * dq + y;
  return delta;
}

/// The polish's Newton step at (q, lambda), where groupResidual left F and
/// mu2. Out of line with COOP_PLANNER_NOINLINE: A and B are on the stack only
/// while it runs, not under the polish's coordinated steps (the M7 image's
/// high-water mark).
template <typename Scalar, typename Model>
COOP_PLANNER_NOINLINE Eigen::Matrix<Scalar, Model::kDof + 6, 1> polishNewtonStep(
    const Params<Scalar, Model>& pe, const Params<Scalar, Model>& params,
    PlannerWorkspace<Scalar, Model>& ws, const JointVector<Scalar, Model>& q,
    const Vec6<Scalar>& lambda, Scalar mu2, const Transform<Scalar>& b_T_obj_d,
    const Eigen::Matrix<Scalar, Model::kDof + 6, 1>& F) {
  JointMatrix<Scalar, Model> A;
  Jacobian<Scalar, Model> B;
  groupResidualJacobian(pe, params, ws, q, lambda, mu2, b_T_obj_d, A, B);
  return kktNewtonStep<Scalar, Model>(A, B, ws.J_obj, mu2, F);
}

/// Step 4 of the header comment: Newton steps on the loop's fixed point,
/// F(q, lambda) = 0 of groupResidual (damping included, the original
/// parameters `params`; `pe` the gain-weighted ones for the Hessian), with
/// F's exact Jacobian (groupResidualJacobian, kktNewtonStep). lambda starts
/// as Eq. (14)'s multiplier at q. ws must be prepared with params. Overwrites
/// the workspace's kinematics and terms. Returns true when a clamp engaged.
/// Each iterate's coordinated step serves three uses: F (its Theta, J_obj,
/// x~ and mu^2 are groupResidual's), the Jacobian (its kinematics and
/// sigma_min's vector) and the Euler fallback (its qdot).
template <typename Scalar, typename Model>
COOP_PLANNER_NOINLINE bool polishFixedPoint(const RobotSetup<Scalar>& robot,
                                            const Params<Scalar, Model>& pe,
                                            const Params<Scalar, Model>& params,
                                            PlannerWorkspace<Scalar, Model>& ws,
                                            const Transform<Scalar>& b_T_obj_d, int iterations,
                                            JointVector<Scalar, Model>& q) {
  constexpr int kDof = Model::kDof;
  using Joints = JointVector<Scalar, Model>;
  using Residual = Eigen::Matrix<Scalar, kDof + 6, 1>;
  int scratch = 0;
  CoordinatedStepInfo<Scalar> at_q =
      coordinatedStep(robot, params, ws, q, b_T_obj_d, true, scratch);
  Vec6<Scalar> lambda = at_q.lambda;
  bool clamped = false;
  for (int it = 0; it < iterations; ++it) {
    // ws holds the coordinated step at q.
    const Scalar mu2 = at_q.mu2;
    const Joints v = ws.qdot;
    Residual F;
    assembleGroupResidual(ws, lambda, mu2, F);
    const Residual delta = polishNewtonStep(pe, params, ws, q, lambda, mu2, b_T_obj_d, F);
    const Scalar merit = F.norm();
    Joints next_q = q;
    Vec6<Scalar> next_lambda = lambda;
    bool next_clamped = false;
    bool taken = false;
    for (int k = 0; k < kFastGroupPolishTrials; ++k) {
      const Scalar alpha = fastPolishFraction<Scalar>(k);
      const Joints free = q + alpha * delta.template head<kDof>();
      const Joints trial = free.cwiseMax(ws.q_lo).cwiseMin(ws.q_hi);
      const Vec6<Scalar> trial_lambda = lambda + alpha * delta.template tail<6>();
      Residual Ft;
      (void)groupResidual(robot, params, params, ws, trial, trial_lambda, b_T_obj_d, scratch, Ft);
      const bool ok = !taken && delta.allFinite() && Ft.allFinite() && Ft.norm() < merit;
      next_q = ok ? trial : next_q;
      next_lambda = ok ? trial_lambda : next_lambda;
      next_clamped = ok ? (trial - free).cwiseAbs().maxCoeff() > Scalar(0) : next_clamped;
      taken = taken || ok;
    }
    // Where no fraction reduced |F| (a kink of the damping or a limit ramp):
    // one Euler step of the loop itself, which always heads for its fixed
    // point, with Eq. (14)'s multiplier there. Evaluated either way, so that
    // every iteration costs the same.
    const Joints free = q + kFastGroupFallbackDt<Scalar> * v;
    const Joints euler = free.cwiseMax(ws.q_lo).cwiseMin(ws.q_hi);
    const Vec6<Scalar> euler_lambda =
        coordinatedStep(robot, params, ws, euler, b_T_obj_d, true, scratch).lambda;
    next_q = taken ? next_q : euler;
    next_lambda = taken ? next_lambda : euler_lambda;
    next_clamped = taken ? next_clamped : (euler - free).cwiseAbs().maxCoeff() > Scalar(0);
    q = next_q;
    lambda = next_lambda;
    clamped = clamped || next_clamped;
    // The next iterate's coordinated step (also where the last one ends).
    at_q = coordinatedStep(robot, params, ws, q, b_T_obj_d, true, scratch);
  }
  return clamped;
}

/// Step 3's direction at q, from the terms groupResidual left in ws (Theta,
/// J_obj, xdot): lambda, the tangent z of the constraint's curve and the
/// slope -z^T Theta of P along it; counts a non-stationary iterate in
/// result.convergence.steps. Returns the KKT residual. Out of line with
/// COOP_PLANNER_NOINLINE (its 7x7 and 6x7 locals are then on the stack only
/// while it runs).
template <typename Scalar, typename Model>
COOP_PLANNER_NOINLINE Scalar fastGroupTangent(PlannerWorkspace<Scalar, Model>& ws,
                                              GroupResult<Scalar, Model>& result,
                                              JointVector<Scalar, Model>& z, Vec6<Scalar>& lambda,
                                              Scalar& slope) {
  constexpr int kDof = Model::kDof;
  using Joints = JointVector<Scalar, Model>;
  const Joints theta = ws.b;
  const Jacobian<Scalar, Model> J = ws.J_obj;
  const Vec6<Scalar> xdot = ws.xdot;
  // J J^T = L L^T, Y = L^-1 J: lambda = -(J J^T)^-1 J Theta, and the
  // projector onto the null space of J is I - Y^T Y.
  factorObjectGram(J, ws.chol6);
  Eigen::Matrix<Scalar, 6, kDof> Y = J;
  ws.chol6.forwardSubstitute(Y);
  // One refinement step against J J^T itself takes out the shift's bias.
  const Vec6<Scalar> J_theta = J * theta;
  lambda = -ws.chol6.solve(J_theta);
  lambda -= ws.chol6.solve(J_theta + J * (J.transpose() * lambda));
  const Joints force = theta + J.transpose() * lambda;  // -(grad P) along the curve
  const Scalar residual = std::sqrt(force.squaredNorm() + xdot.squaredNorm());
  // Stationary to rounding: relative to the size of the forces.
  const Scalar tolerance = fastTolerance<Scalar>() * (Scalar(1) + theta.norm());
  result.convergence.steps += residual > tolerance ? 1 : 0;

  // The tangent: the projector's column with the largest diagonal entry
  // (1 - |Y e_k|^2); only that column is formed.
  int k_max = 0;
  (Scalar(1) - Y.colwise().squaredNorm().array()).maxCoeff(&k_max);
  z.noalias() = -(Y.transpose() * Y.col(k_max));
  z(k_max) += Scalar(1);
  z /= std::max(z.norm(), std::numeric_limits<Scalar>::min());

  // Slope of P along the curve.
  slope = -z.dot(theta);
  return residual;
}

/// One Newton iteration of fastGroupOptim along the constraint (its step 3):
/// moves q and P to the accepted trial. Returns false where the early exit
/// stops. A function of its own so that its locals leave the stack before the
/// polish; COOP_PLANNER_NOINLINE (the images) keeps it out of line.
template <typename Scalar, typename Model>
COOP_PLANNER_NOINLINE bool fastGroupIteration(const RobotSetup<Scalar>& robot,
                                              const Params<Scalar, Model>& pe,
                                              const Params<Scalar, Model>& params,
                                              PlannerWorkspace<Scalar, Model>& ws,
                                              const Transform<Scalar>& b_T_obj_d,
                                              GroupResult<Scalar, Model>& result,
                                              JointVector<Scalar, Model>& q, Scalar& P) {
  using Joints = JointVector<Scalar, Model>;
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  Joints z;
  Vec6<Scalar> lambda;
  Scalar slope = Scalar(0);
  // The terms at q: Theta in ws.b, J_obj, xdot = K_trp x~ (not Gamma or the
  // damping: the curve's steps use neither).
  (void)groupSystem(robot, pe, params, ws, q, b_T_obj_d, result.convergence.switches, false);
  const Scalar residual = fastGroupTangent(ws, result, z, lambda, slope);
  // Step 3's curvature z^T W z along the curve, W the Lagrangian's Hessian
  // at fixed lambda, exactly (groupCurvature).
  const Scalar curvature = groupCurvature(pe, ws, q, lambda, z);
  // The early exit stops only at a minimum along the curve: at a maximum
  // (curvature <= 0) the residual is as small, but the Euler flow leaves it
  // (measured: the paper's set-up, elbow obstacle at +(0.10, 0, 0.15), robot
  // 1 starts exactly on one, 0.66 rad from where the flow settles).
  if (params.early_exit_qdot > Scalar(0) && residual < params.early_exit_qdot &&
      curvature > Scalar(0)) {
    return false;
  }

  const Scalar s_max = kFastGroupTrustRegion<Scalar> /
                       std::max(z.cwiseAbs().maxCoeff(), std::numeric_limits<Scalar>::min());
  const Scalar slack = Scalar(16) * eps * std::max(Scalar(1), std::abs(P));
  // On a maximum whose slope is below P's rounding over a full step (a
  // mirror-symmetric set-up: the start and the hump on the symmetry plane,
  // two mirror minima of equal P) the slope's sign is rounding noise, and so
  // is the side the Euler flow falls to. The solver then always goes towards
  // +z (z's largest entry is positive), in both modes alike, rather than
  // where the noise of the last projection points (measured: the paper's
  // set-up, elbow obstacle at +(0.10, 0, 0.15), robot 1: slope 6e-17 at
  // P = 0.64, minima 1.3 rad apart with P equal to 14 digits).
  const bool flat = std::abs(slope) * s_max <= Scalar(100) * slack;
  const Scalar downhill = slope > Scalar(0) && !flat ? -s_max : s_max;
  const Scalar newton = -slope / std::max(curvature, std::numeric_limits<Scalar>::min());
  const Scalar s = curvature > Scalar(0) ? std::min(std::max(newton, -s_max), s_max) : downhill;

  const bool resolved = std::abs(slope * s) > Scalar(100) * slack;
  // The trial at `alpha` of the step, restored onto the curve, and its P.
  const auto evaluateTrial = [&](Scalar alpha, Joints& trial, bool& clamped) {
    const Joints free = q + (alpha * s) * z;
    trial = free.cwiseMax(ws.q_lo).cwiseMin(ws.q_hi);
    clamped = (trial - free).cwiseAbs().maxCoeff() > Scalar(0);
    clamped = restoreConstraint(robot, ws, b_T_obj_d, kFastGroupRestorations, trial,
                                projectionSettled(ws)) ||
              clamped;
    return potential(robot, pe, ws, trial, b_T_obj_d, kGroupFirstPoi, false);
  };
  const auto armijo = [&](Scalar alpha, Scalar Pt) {
    return Pt <= P + Scalar(1e-4) * alpha * s * slope + slack;
  };
  // A Newton step inside the trust region on positive curvature is the
  // minimum of P's quadratic model along the curve: where the full step
  // decreases P enough, it is taken whatever the shorter trials show.
  // Measured: on 3,200 random robots (seeds 1, 11-13) the same landings as
  // with the walk alone (CONVERGENCE.md (k)). Near the minimum the decrease
  // s * slope / 2 drowns in P's rounding: there the full Newton step is taken
  // (it is too short to pass a hump). fullStepTaken says both, whatever the
  // shorter trials showed: the early exit evaluates the full step first and
  // the others only where it fails; the fixed work evaluates them all in
  // order; both take the same trial.
  const bool model_step = curvature > Scalar(0) && std::abs(newton) <= s_max;
  const auto fullStepTaken = [&](const Joints& trial, Scalar Pt) {
    return trial.allFinite() && ((curvature > Scalar(0) && !resolved) ||
                                 (model_step && std::isfinite(Pt) && armijo(Scalar(1), Pt)));
  };
  Joints next = q;
  Scalar next_P = P;
  bool next_clamped = false;
  bool decided = false;
  if (model_step && !ws.fixed_work) {
    Joints trial;
    bool clamped = false;
    const Scalar Pt = evaluateTrial(Scalar(1), trial, clamped);
    decided = fullStepTaken(trial, Pt);
    next = decided ? trial : next;
    next_P = decided ? Pt : next_P;
    next_clamped = decided ? clamped : next_clamped;
  }
  Scalar previous = P;
  bool falling = true;
  for (int k = 0; k < kFastGroupTrials && !decided; ++k) {
    const Scalar alpha = fastGroupFraction<Scalar>(k);
    Joints trial;
    bool clamped = false;
    const Scalar Pt = evaluateTrial(alpha, trial, clamped);
    falling = falling && std::isfinite(Pt) && Pt <= previous + slack;
    const bool last = k + 1 == kFastGroupTrials;
    const bool ok =
        (trial.allFinite() && falling && armijo(alpha, Pt)) || (last && fullStepTaken(trial, Pt));
    next = ok ? trial : next;
    next_P = ok ? Pt : next_P;
    next_clamped = ok ? clamped : next_clamped;
    previous = Pt;
  }
  q = next;
  P = next_P;
  result.clamped = result.clamped || next_clamped;
  return true;
}

/// The fast GroupOptim (see the header comment). Inputs validated by the caller.
template <typename Scalar, typename Model>
Status fastGroupOptim(const RobotSetup<Scalar>& robot, const Params<Scalar, Model>& params,
                      PlannerWorkspace<Scalar, Model>& ws, const JointVector<Scalar, Model>& q_now,
                      const Transform<Scalar>& w_T_obj_d,
                      const ObstacleSet<Scalar, kMaxObstacles>& w_obstacles, const GainShape& shape,
                      GroupResult<Scalar, Model>& out) {
  using Joints = JointVector<Scalar, Model>;
  const Params<Scalar, Model> pe = gainWeightedParams(params, shape);
  const GainShape pe_shape = gainWeightedShape(pe, shape);
  const Transform<Scalar> b_T_obj_d = robot.w_T_b.inverse() * w_T_obj_d;
  GroupResult<Scalar, Model> result;
  int scratch_switches = 0;

  // The approach: Alg. 2's own flow, in coarse steps, until it is close to the
  // constraint (x~ shrinks by (1 - K_trp dt)^n: to 4 % for the paper's gains).
  prepare(params, shape, robot, w_obstacles, ws);
  Joints q;
  // From q_now (clamped), with the approach's tallies (clamps, weight
  // switches) anew.
  const auto approach = [&](int steps, Scalar dt) {
    q = q_now.cwiseMax(ws.q_lo).cwiseMin(ws.q_hi);
    result.clamped = false;
    result.convergence.switches = 0;
    Scalar mu2 = Scalar(0);
    for (int k = 0; k < steps; ++k) {
      mu2 =
          coordinatedStep(robot, params, ws, q, b_T_obj_d, k == 0, result.convergence.switches).mu2;
      result.clamped = integrateClamped(ws, dt, q) || result.clamped;
    }
    return mu2;
  };
  const bool short_approach = params.early_exit_qdot > Scalar(0);
  Scalar approach_mu2 =
      short_approach ? approach(kFastGroupShortApproachSteps, kFastGroupShortApproachDt<Scalar>)
                     : approach(kFastGroupApproachSteps, kFastGroupApproachDt<Scalar>);
  if (short_approach && approach_mu2 > Scalar(0)) {  // damped: the full approach after all
    approach_mu2 = approach(kFastGroupApproachSteps, kFastGroupApproachDt<Scalar>);
  }
  // Damped where the approach ends: the fixed point is off the curve, where
  // steps 1-3 do not go, so the polish starts from the approach's end instead.
  // Steps 1-3 run either way, so that both paths cost the same.
  const bool damped_path = approach_mu2 > Scalar(0);
  const Joints q_approach = q;
  const bool approach_clamped = result.clamped;
  switchParams(pe, pe_shape, ws);
  const int newton_iterations = std::min(params.fast_iterations, kFastGroupIterations);
  result.clamped =
      restoreConstraint(robot, ws, b_T_obj_d, kFastGroupProjections, q, projectionSettled(ws)) ||
      result.clamped;
  Scalar P = potential(robot, pe, ws, q, b_T_obj_d, kGroupFirstPoi, false);

  bool stopped_at_minimum = false;
  for (int it = 0; it < newton_iterations && !stopped_at_minimum; ++it) {
    stopped_at_minimum = !fastGroupIteration(robot, pe, params, ws, b_T_obj_d, result, q, P);
  }

  // Step 4, the polish on Alg. 2's own step with the original parameters:
  // from the damped approach's end to the loop's damped fixed point, or from
  // the point on the curve, where qdot = 0 already unless it came out damped.
  // An early exit skips it where the Newton phase stopped at a minimum whose
  // KKT residual is below early_exit_qdot and that point is undamped; one
  // that ran out of iterations is polished as without early exit.
  switchParams(params, shape, ws);
  if (damped_path) {
    q = q_approach;
    result.clamped = approach_clamped;
    result.convergence.steps = kFastGroupPolishIterations;
  }
  Scalar mu2 = coordinatedStep(robot, params, ws, q, b_T_obj_d, true, scratch_switches).mu2;
  const bool skip = stopped_at_minimum && !damped_path && mu2 == Scalar(0);
  if (!skip) {
    result.clamped =
        polishFixedPoint(robot, pe, params, ws, b_T_obj_d, kFastGroupPolishIterations, q) ||
        result.clamped;
    mu2 = coordinatedStep(robot, params, ws, q, b_T_obj_d, true, scratch_switches).mu2;
  }
  if (!q.allFinite() || !ws.qdot.allFinite()) return Status::kNonFinite;
  result.damped = mu2 > Scalar(0);
  result.limit_active = ws.lim_w.maxCoeff() > Scalar(0) || result.clamped;
  evaluatePose(robot, ws, q);
  result.q_d = q;
  result.w_T_obj = robot.w_T_b * ws.b_T_obj;
  result.convergence.last_qdot = ws.qdot.norm();
  out = result;
  return Status::kOk;
}

}  // namespace coop::detail
