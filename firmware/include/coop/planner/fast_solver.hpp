#pragma once
// The fast solver (params.solver = kFast): the stationary point of the Euler
// loops of Alg. 1 and Alg. 2, found by Newton steps instead of T_itr / dt_itr
// small ones.
//
// LocalOptim. The Euler loop q += A(q)^-1 b(q) dt stops moving where b(q) = 0
// (A is SPD). With the smooth law and scalar-like gains (fastSolverApplies),
// b = -grad P for the potential
//   P(q) = 1/2 x~^T W1 K_trp x~ + sum_pairs c Phi(|d|) + 1/2 e^T W3 K_mpb e + P_lim(q),
// e = q - q_mpb, c = W_obs K_obs (a scalar), Phi' (r) = -h((r_obs - r) / band) r,
// so the stable stationary points are P's local minima. Each iteration:
//  - the exact Hessian H = -db/dq (potential_hessian.hpp) and the Newton step
//    H^-1 b, where H is not positive definite with H's pivots made positive
//    (modified_newton.hpp: a descent step that turns away from saddles); but
//    in the first kFastFlowIterations iterations, where H is not positive
//    definite, and in the iteration after one that took no trial, the
//    Gauss-Newton step A_e^-1 b instead (A_e = A with every weight times its
//    gain, the Gauss-Newton matrix of P: always SPD), which heads where the
//    Euler flow A^-1 b heads. Far from the minimum the modified step descends
//    in a direction of its own: measured, it crossed into a neighbouring
//    basin in 1 of 200 random robots and in the 8-obstacle cycle scenario;
//    near a saddle it is what escapes fast, where Gauss-Newton crawls
//    (CONVERGENCE.md (e));
//  - the step bounded by a trust region (at most kFastTrustRegion rad per
//    joint, divided by kFastRadiusShrink after an iteration that took no
//    trial, doubled back after one that did), so that no step jumps far from
//    where the Euler flow is heading;
//  - trial points at increasing fractions of the step, clamped to the position
//    limits: the longest that decreases P enough (Armijo) while P has been
//    falling along the trials before it (a rise marks a hump of P the flow
//    would not cross). In a Gauss-Newton iteration of the first
//    kFastFlowIterations the trials follow the flow of P's quadratic model
//    instead of its tangent (flowTrialStep: one implicit Euler step
//    (H + A_e / t)^-1 b to the time t at which the tangent's trial is that
//    fraction of the step), wherever H + A_e / t is positive definite and
//    the step stays in the trust region: where P rises steeply along the
//    tangent the flow's curve goes on down its valley.
//    Measured: on paper_obstacles 10 iterations instead of 14; on 3,000
//    random robots the same number land where the Euler flow settles, and
//    more with fewer iterations (CONVERGENCE.md (n)).
//    The longest trials are evaluated first (the full and the half one):
//    where P at a Newton step's full one is what P's quadratic model
//    predicts (kFastModelAgreement), or P at the half one of either step is
//    and P falls from there to the full one enough (Armijo), the full trial
//    is taken and the early exit evaluates no other. Measured: on
//    3,200 random robots the same ones land, at every iteration cap, and the
//    early exit costs 13 % fewer instructions (CONVERGENCE.md (p)); with the
//    half trial's part and the chord exit, 8 % fewer again (CONVERGENCE.md
//    (s)).
// Measured on 200 random robots (test_newton_accuracy, CONVERGENCE.md): all
// land on the point where a long Euler run settles, to 1e-8 rad; on 3,000
// more, 2,991 of 2,997 (the others start where the flow passes close to a
// saddle, or travel farther than the iteration cap reaches: CONVERGENCE.md (i)).
//
// GroupOptim: fast_group_solver.hpp (Newton steps along the constraint of
// Eq. 11). groupResidual below is its KKT residual, shared with the tests.
//
// Cost (LocalOptim): every iteration evaluates the same terms (the system, its
// Hessian, kFastTrials trial points and their flow steps), params.fast_iterations times,
// so the instruction count does not depend on the input unless early_exit_qdot
// > 0 stops it (then at the first iterate whose residual |b| or |F| is below it
// and where P curves upwards: H positive definite, or, along GroupOptim's
// constraint, a positive curvature; LocalOptim also after a full Newton step
// on a positive definite H shorter than kFastExitStepRatio times it, or a
// chord step with the previous iteration's H (chord_exit.hpp); and the
// obstacle terms skip the empty slots and the POIs no obstacle reaches, which
// changes no iterate: PlannerWorkspace::fixed_work).
// Results: convergence.steps = iterations whose starting residual was above
// the solver's tolerance, last_qdot = |A^-1 b| (LocalOptim; the Euler step at the
// result) or |qdot| of the coordinated step (GroupOptim). The integrated costs
// (PlanCosts) are those of a zero-length horizon: zero.

#include <algorithm>
#include <cmath>

#include "coop/kinematics/elementwise.hpp"
#include "coop/planner/chord_exit.hpp"
#include "coop/planner/gain_matrices.hpp"
#include "coop/planner/modified_newton.hpp"
#include "coop/planner/planner_step.hpp"
#include "coop/planner/potential_hessian.hpp"

namespace coop::detail {

/// Number of trial step lengths per direction in the line search.
inline constexpr int kFastTrials = 4;

/// Trial fractions of a step, increasing (the line search walks out along the
/// step and stops trusting it at the first rise of P).
template <typename Scalar>
constexpr Scalar fastTrialLength(int k) {
  return k == 0 ? Scalar(0.1) : k == 1 ? Scalar(0.25) : k == 2 ? Scalar(0.5) : Scalar(1);
}

/// Longest joint move of one LocalOptim step [rad]: the trust region's
/// radius at the start and its largest value. An iteration that takes no
/// trial divides it by kFastRadiusShrink for the next; one that takes a trial
/// doubles it (up to the largest).
template <typename Scalar>
inline constexpr Scalar kFastTrustRegion = Scalar(0.25);
template <typename Scalar>
inline constexpr Scalar kFastRadiusShrink = Scalar(8);

/// A Gauss-Newton iteration's trial at time t of P's local flow: one
/// implicit Euler step of the flow of P's quadratic model in A_e's metric,
/// A_e d' = b - H d from d = 0, i.e. d = (H + A_e / t)^-1 b (H and A_e: only
/// their lower triangles are read). For small t it is t A_e^-1 b, the
/// Gauss-Newton step's fraction. Where P rises steeply along that tangent
/// (a stiff direction of H that A_e underestimates) the implicit step damps
/// it and follows the valley the flow turns into, so the walk along the
/// trials goes farther before P rises. Returns false where H + A_e / t is not
/// safely positive definite (the model's flow leaves along a direction of
/// negative curvature) or the step leaves the trust region (|d| > radius
/// in some joint): the trial is then the tangent's. Out of line with
/// COOP_PLANNER_NOINLINE: one copy of the factorisation's code in the images.
template <typename Scalar, int N>
COOP_PLANNER_NOINLINE bool flowTrialStep(const Eigen::Matrix<Scalar, N, N>& H,
                                         const Eigen::Matrix<Scalar, N, N>& A,
                                         const Eigen::Matrix<Scalar, N, 1>& b, Scalar t,
                                         Scalar radius, Eigen::Matrix<Scalar, N, 1>& d) {
  Eigen::Matrix<Scalar, N, N> M;
  const Scalar rate = Scalar(1) / t;
  for (int j = 0; j < N; ++j) {
    for (int i = j; i < N; ++i) M(i, j) = H(i, j) + rate * A(i, j);
  }
  bool modified = false;
  d = modifiedNewtonSolve<Scalar, N>(M, b, modified);
  return !modified && d.allFinite() && d.cwiseAbs().maxCoeff() <= radius;
}

/// Makes the compiler materialise `value`, as Google Benchmark's
/// DoNotOptimize does: the fixed work evaluates steps whose result a select
/// then drops, and a computation without other effects would otherwise be
/// dropped with it (GCC did so for flowTrialStep on the host, where the
/// cycle's count then depended on the input by 2.2 %).
template <typename T>
[[gnu::always_inline]] inline void keepEvaluated(const T& value) {
  asm volatile("" : : "r"(&value) : "memory");
}

/// Whether LocalOptim leaves out, where the work need not be fixed
/// (ws.fixed_work false), the work whose result it would not use: the
/// Gauss-Newton system and its solve in a Newton iteration, the trials after
/// P has risen (none of them can be taken) and the trials before a polished
/// step (the polish takes the full one). The same iterates either way; the
/// early exit also ends after a short full Newton step (kFastExitStepRatio),
/// not an iteration later at its residual. Not in the
/// flash-constrained builds (COOP_PLANNER_COMPACT), which run the fixed work.
#if defined(COOP_PLANNER_COMPACT)
inline constexpr bool kSkipUnusedLocalWork = false;
#else
inline constexpr bool kSkipUnusedLocalWork = true;
#endif

/// The first iterations of LocalOptim, in which a Hessian that is not
/// positive definite gets the Gauss-Newton step (the flow's direction) rather
/// than the modified Newton step: measured on 200 random robots, 10 and 15
/// both keep every one in the Euler flow's basin (CONVERGENCE.md (e)); 15 is
/// half the iteration cap.
inline constexpr int kFastFlowIterations = 15;

/// How far P's decrease at a trial may be from the decrease P's quadratic
/// model predicts there, relative to the prediction, for the model to count
/// as right (see fastLocalOptim: where it is right at the longest trials,
/// the full trial is taken without the walk).
template <typename Scalar>
inline constexpr Scalar kFastModelAgreement = Scalar(0.1);

/// With early exit (early_exit_qdot > 0; not in the flash-constrained builds,
/// see kSkipUnusedLocalWork), a full Newton step on a positive definite H
/// shorter than this times early_exit_qdot [rad] ends the call after it is
/// taken. Measured with early_exit_qdot = 1e-7 (a 1e-5 rad step)
/// on 999 random robots: every result as close to the full run's as with the
/// residual test alone (at most 4.4e-7 rad), in 7 % fewer iterations; 1e-4
/// rad steps left 4 of them 1.1-3.0e-6 rad off (CONVERGENCE.md (q)).
template <typename Scalar>
inline constexpr Scalar kFastExitStepRatio = Scalar(100);

/// Residual below which an iterate counts as stationary (relative to 1).
template <typename Scalar>
Scalar fastTolerance() {
  return Scalar(1e3) * std::numeric_limits<Scalar>::epsilon();
}

/// The parameters whose A is the Gauss-Newton matrix of P and whose b is the
/// same as the original's: every weight times its gain, every gain 1.
/// `shape`: gainShape(p), known already.
template <typename Scalar, typename Model>
Params<Scalar, Model> gainWeightedParams(const Params<Scalar, Model>& p, const GainShape& shape) {
  Params<Scalar, Model> e = p;
  e.W1 = gainProduct(p.W1, p.K_trp, shape.W1 && shape.K_trp);
  e.W1 = Scalar(0.5) * (e.W1 + e.W1.transpose()).eval();
  e.K_trp.setIdentity();
  e.W_obs = ((p.W_obs * p.K_obs).trace() / Scalar(3)) * Mat3<Scalar>::Identity();
  e.K_obs.setIdentity();
  e.W3 = gainProduct(p.W3, p.K_mpb, shape.W3 && shape.K_mpb);
  e.W3 = Scalar(0.5) * (e.W3 + e.W3.transpose()).eval();
  e.K_mpb.setIdentity();
  e.W_lim = p.W_lim * p.K_lim;
  e.K_lim = Scalar(1);
  return e;
}

template <typename Scalar, typename Model>
Params<Scalar, Model> gainWeightedParams(const Params<Scalar, Model>& p) {
  return gainWeightedParams(p, gainShape(p));
}

/// The shape of pe = gainWeightedParams(p) for p of shape `shape`: products
/// of diagonal gains and weights are diagonal, the rest is tested; every gain
/// is 1 and the obstacle weight a scalar.
template <typename Scalar, typename Model>
GainShape gainWeightedShape(const Params<Scalar, Model>& pe, const GainShape& shape) {
  GainShape s;
  s.W1 = (shape.W1 && shape.K_trp) || isDiagonal(pe.W1);
  s.K_trp = true;
  s.W_obs = true;
  s.W3 = (shape.W3 && shape.K_mpb) || isDiagonal(pe.W3);
  s.K_mpb = true;
  return s;
}

// The kernels of P's obstacle and limit terms (elementwise.hpp: one
// formula, on whole arrays on the host, vectorised and branch-free, which
// keeps the host's cycle constant; a coefficient at a time in the
// flash-constrained images, where Eigen's evaluated terms were each a loop
// over a stack array and cost the M7's cycle 8 % and the M4F's 22 %, measured
// 2026-12-25). Scalar clamps on the host made GCC branch (the host cycle's
// spread 0.20 -> 0.70 %, CONVERGENCE.md (t)), so the clamps are elementwise's.

/// Distance from an obstacle (a point, or a line through it with unit
/// direction u; u = 0 for a point) of the point at r = point - obstacle (U:
/// T, or the scalar of one obstacle). Forced inline: out of line, GCC's call
/// cost the host's fixed LocalOptim 3 %.
struct DistanceFromObstacle {
  template <typename T, typename U>
  [[gnu::always_inline]] inline T operator()(const T& rx, const T& ry, const T& rz, const U& ux,
                                             const U& uy, const U& uz) const {
    const T along = rx * ux + ry * uy + rz * uz;
    const T dx = rx - along * ux;
    const T dy = ry - along * uy;
    const T dz = rz - along * uz;
    return T(elementwise::squareRoot(dx * dx + dy * dy + dz * dz));
  }
};

/// Integral of s * r over the radii above r for the smooth weight s (see the
/// header comment).
struct SmoothObstaclePotential {
  template <typename T, typename Scalar>
  T operator()(const T& r, Scalar r_obs, Scalar band) const {
    const Scalar inner = r_obs - band;  // below it the weight is 1: Phi grows as -r^2 / 2
    const T u = elementwise::clampUnit((r_obs - r) / band);
    const T u2 = u * u;
    const T H1 = u2 * u - Scalar(0.5) * u2 * u2;                      // int_0^u h
    const T H2 = Scalar(0.75) * u2 * u2 - Scalar(0.4) * u2 * u2 * u;  // int_0^u u h
    const T rin = elementwise::minWith(r, inner);
    return T(band * (r_obs * H1 - band * H2) + Scalar(0.5) * (inner * inner - rin * rin));
  }
};

/// Potential of one joint-limit side at depth u = (edge distance) / margin,
/// per unit K_lim W_lim margin^2: int_0^u x h(x) dx, continued as x for x > 1.
struct LimitPotential {
  template <typename T>
  T operator()(const T& u) const {
    using Scalar = elementwise::ScalarOf<T>;
    const T c = elementwise::clampUnit(u);
    const T c2 = c * c;
    const T over = elementwise::maxWith(u, Scalar(1));
    return T(Scalar(0.75) * c2 * c2 - Scalar(0.4) * c2 * c2 * c +
             Scalar(0.5) * (over * over - Scalar(1)));
  }
};

/// Both sides' LimitPotential at q, for the limits lo and hi and the margin m.
struct LimitTerm {
  template <typename Q, typename L, typename H, typename Scalar>
  elementwise::Plain<Q> operator()(const Q& q, const L& lo, const H& hi, Scalar m) const {
    using T = elementwise::Plain<Q>;
    const T u_lo = (lo + m - q) / m;
    const T u_hi = (q - (hi - m)) / m;
    return T(LimitPotential{}(u_lo) + LimitPotential{}(u_hi));
  }
};

/// Sum over the POIs from first_poi on and the obstacle slots of in_use *
/// SmoothObstaclePotential(DistanceFromObstacle) at the POIs in ws: P's obstacle term
/// without its weight.
///
/// Every POI at once, a slot at a time over the visited slots
/// (ws.visited_slots: all of them in the fixed work, where the empty ones
/// add exact zeros; else the occupied ones, which come first): each POI's
/// sum runs in slot order either way, so the fixed work and the early exit
/// give the same P. Flash-constrained builds (COOP_PLANNER_COMPACT: the
/// Cortex-M images, which run the fixed work) take a POI at a time and, for
/// it, one slot at a time, which is smaller code there.
template <typename Scalar, typename Model>
Scalar obstaclePotential(const Params<Scalar, Model>& pe, const PlannerWorkspace<Scalar, Model>& ws,
                         int first_poi) {
  Scalar obs = Scalar(0);
  if (ws.visited_slots == 0) return obs;
#if !defined(COOP_PLANNER_COMPACT)
  using PoiArray = PoiCoordinates<Scalar>;
  PoiArray px, py, pz;
  poiCoordinates(ws, px, py, pz);
  PoiArray per_poi = PoiArray::Zero();
  for (int n = 0; n < ws.visited_slots; ++n) {
    const PoiArray r =
        elementwise::apply<PoiArray>(DistanceFromObstacle{}, px - ws.ox(n), py - ws.oy(n),
                                     pz - ws.oz(n), ws.ux(n), ws.uy(n), ws.uz(n));
    per_poi += ws.in_use(n) * elementwise::apply<PoiArray>(SmoothObstaclePotential{}, r, pe.r_obs,
                                                           pe.obstacle_band);
  }
  for (int j = first_poi; j < kPoiCount; ++j) obs += per_poi(j);
#else
  // The kernels on one slot at a time, summed as they go: the host's order
  // (each POI's sum in slot order, then the POIs'), without the per-slot
  // arrays.
  constexpr int kSlots = PlannerWorkspace<Scalar, Model>::kSlots;
  for (int j = first_poi; j < kPoiCount; ++j) {
    const Vec3<Scalar> x = poiAt(ws, j);
    Scalar per_poi = Scalar(0);
    for (int n = 0; n < kSlots; ++n) {
      const Scalar r = DistanceFromObstacle{}(x.x() - ws.ox(n), x.y() - ws.oy(n), x.z() - ws.oz(n),
                                              ws.ux(n), ws.uy(n), ws.uz(n));
      per_poi += ws.in_use(n) * SmoothObstaclePotential{}(r, pe.r_obs, pe.obstacle_band);
    }
    obs += per_poi;
  }
#endif
  return obs;
}

/// P(q) for the POIs from first_poi on; the transport term only when
/// with_transport (LocalOptim). `pe` = gainWeightedParams, ws prepared with it.
/// Overwrites ws.kin and ws.b_T_obj (and, with transport, ws.trial_pose_error).
template <typename Scalar, typename Model>
Scalar potential(const RobotSetup<Scalar>& robot, const Params<Scalar, Model>& pe,
                 PlannerWorkspace<Scalar, Model>& ws, const JointVector<Scalar, Model>& q,
                 const Transform<Scalar>& b_T_goal, int first_poi, bool with_transport) {
  evaluatePose(robot, ws, q);
  // Diagonal weights (the paper's scalars; ws prepared with pe's shape)
  // multiply element-wise: the full products add exact zeros to the same
  // sums. (In the images too, as the system's terms do: 2 % of the M7's
  // cycle for 160 B of flash, CONVERGENCE.md (u).)
  Scalar P = Scalar(0);
  if (with_transport) {
    const Vec6<Scalar> x = poseError(b_T_goal, ws.b_T_obj);
#if !defined(COOP_PLANNER_COMPACT)
    // Kept for localSystem at this pose (poseErrorAtPose), where the
    // kinematics are kept (ws.pose_current: the work need not be fixed).
    ws.trial_pose_error = x;
    ws.trial_goal = b_T_goal;
    ws.trial_pose_current = ws.pose_current;
#endif
    if (ws.w1_diagonal) {
      P += Scalar(0.5) * x.dot(pe.W1.diagonal().cwiseProduct(x));
    } else {
      P += Scalar(0.5) * x.dot(pe.W1 * x);
    }
  }
  P += pe.W_obs(0, 0) * obstaclePotential(pe, ws, first_poi);
  const JointVector<Scalar, Model> e = q - pe.q_mpb;
  if (ws.joint_terms_diagonal) {
    P += Scalar(0.5) * e.dot(ws.w3_diagonal.cwiseProduct(e));
  } else {
    P += Scalar(0.5) * e.dot(pe.W3 * e);
  }
  const Scalar m = pe.limit_margin;
  using JointArray = Eigen::Array<Scalar, Model::kDof, 1>;
  P += pe.W_lim * m * m *
       elementwise::apply<JointArray>(LimitTerm{}, q.array(), ws.q_lo.array(), ws.q_hi.array(), m)
           .sum();
  return P;
}

/// q: `free` clamped to the position limits; returns whether that moved it.
template <typename Scalar, typename Model>
inline bool clampToLimits(const PlannerWorkspace<Scalar, Model>& ws,
                          const JointVector<Scalar, Model>& free, JointVector<Scalar, Model>& q) {
  q = free.cwiseMax(ws.q_lo).cwiseMin(ws.q_hi);
  return (q - free).cwiseAbs().maxCoeff() > Scalar(0);
}

/// The fast LocalOptim (see the header comment). Inputs validated by the caller.
template <typename Scalar, typename Model>
Status fastLocalOptim(const RobotSetup<Scalar>& robot, const Params<Scalar, Model>& params,
                      PlannerWorkspace<Scalar, Model>& ws, const JointVector<Scalar, Model>& q_now,
                      const Transform<Scalar>& w_T_goal,
                      const ObstacleSet<Scalar, kMaxObstacles>& w_obstacles, const GainShape& shape,
                      LocalResult<Scalar, Model>& out) {
  constexpr int kDof = Model::kDof;
  using Joints = JointVector<Scalar, Model>;
  using MatJ = Eigen::Matrix<Scalar, kDof, kDof>;
  const Params<Scalar, Model> pe = gainWeightedParams(params, shape);
  prepare(pe, gainWeightedShape(pe, shape), robot, w_obstacles, ws);
  const Transform<Scalar> b_T_goal = robot.w_T_b.inverse() * w_T_goal;
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  LocalResult<Scalar, Model> result;
  Joints q = q_now.cwiseMax(ws.q_lo).cwiseMin(ws.q_hi);
  int scratch_switches = 0;
  Scalar P = potential(robot, pe, ws, q, b_T_goal, 0, true);
  Scalar radius = kFastTrustRegion<Scalar>;
  bool use_newton = true;
  int it = 0;
  // kSkipUnusedLocalWork, where the work need not be fixed.
  const bool skip_unused = kSkipUnusedLocalWork && !ws.fixed_work;
  const Scalar exit_step = kFastExitStepRatio<Scalar> * params.early_exit_qdot;
  ChordExit<Scalar, kDof> chord_exit(exit_step, params.early_exit_qdot);
  for (; it < params.fast_iterations; ++it) {
    (void)localSystem(robot, pe, ws, q, b_T_goal, result.convergence.switches, !skip_unused);
    const Joints b0 = ws.b;
    const Scalar residual = b0.norm();
    result.convergence.steps += residual > fastTolerance<Scalar>() ? 1 : 0;
    Joints chord;
    if (chord_exit.ends(b0, chord)) {
      const Joints free = q + chord;
      result.clamped = clampToLimits(ws, free, q) || result.clamped;
      break;
    }

    // -db/dq exactly (the Hessian of P, potential_hessian.hpp), and the
    // Newton step on it, modified where H is not positive definite
    // (modified_newton.hpp) so that it always descends on P; the Gauss-Newton
    // step (A_e is SPD: the flow's direction in P's own metric) is the
    // direction of the first iterations where H is not positive definite,
    // and the fallback.
    MatJ H;
    localHessian(pe, ws, q, H);
    bool modified = false;
    const Joints d_newton = chord_exit.newtonStep(H, b0, modified);
    // The early exit stops only at a minimum of P: at a saddle or a maximum
    // (H not positive definite) b is as small, but the Euler flow leaves it.
    if (params.early_exit_qdot > Scalar(0) && residual < params.early_exit_qdot && !modified) {
      break;
    }
    // The step (Newton; Gauss-Newton in the iteration after one that took
    // no trial, and in the first iterations where H is not positive
    // definite) bounded to the trust region, then walked out along its
    // trial fractions: the longest that decreases P enough (Armijo) is taken,
    // but only while P has been falling along the trials seen so far: a rise
    // marks a hump of P that the Euler flow would not cross. Near the minimum
    // the predicted decrease drowns in P's rounding: there the full
    // (unmodified) Newton step is taken, too short to pass a hump.
    const bool newton =
        use_newton && (!modified || it >= kFastFlowIterations) && d_newton.allFinite();
    // A_e = ws.A (the gain-weighted system's; the Hessian leaves it alone):
    // its lower triangle is what the factorisation reads. Formed and solved
    // only where its step is used, where the work need not be fixed.
    Joints d_gauss = Joints::Zero();
    if (!skip_unused || !newton) {
      if (skip_unused)
        assembleGram<Scalar, Model, 0>(pe, ws, zeroRowsSkipped<Scalar, Model, 0>(ws));
      ws.chol.compute(ws.A);
      d_gauss = ws.chol.solve(b0);
    }
    const Joints& direction = newton ? d_newton : d_gauss;
    const Scalar longest = direction.cwiseAbs().maxCoeff();
    // The step's fraction of the direction: for the Gauss-Newton direction
    // also the time of the flow at which it is the step.
    const Scalar step_time = longest > radius ? radius / longest : Scalar(1);
    const Joints step = step_time * direction;
    const Scalar slack = Scalar(16) * eps * std::max(Scalar(1), std::abs(P));
    const bool resolved = b0.dot(step) > Scalar(100) * slack;
    // Trial k: the point at fraction k of the step, clamped to the limits
    // (`clamped`: whether that moved it), and P there. A Gauss-Newton
    // iteration's trials in the first kFastFlowIterations follow the model's
    // flow (flowTrialStep) wherever it stays positive definite and inside
    // the trust region; later ones (after an iteration that took no trial,
    // with the radius cut) keep the tangent. The fixed work evaluates the
    // flow in each of the first iterations, so that every call costs the
    // same. Out of line with COOP_PLANNER_NOINLINE: one copy in the images.
    const auto evaluate_trial = [&](int k, Joints& trial, bool& clamped) COOP_PLANNER_NOINLINE {
      const Scalar alpha = fastTrialLength<Scalar>(k);
      Joints move = alpha * step;
      if (it < kFastFlowIterations && (!newton || ws.fixed_work)) {
        Joints flow;
        const bool follows =
            flowTrialStep<Scalar, kDof>(H, ws.A, b0, alpha * step_time, radius, flow);
        move = !newton && follows ? flow : move;
        keepEvaluated(flow);
      }
      const Joints free = q + move;
      clamped = clampToLimits(ws, free, trial);
      return potential(robot, pe, ws, trial, b_T_goal, 0, true);
    };
    // The longest trials first, before the walk: the full and the half one
    // of a Newton step on a positive definite H (in that order) and of a
    // Gauss-Newton step (whose flow trials bend away from the tangent; half
    // first); none of a modified Newton step. The full trial is taken
    // whatever the shorter ones show (and the early exit leaves them out)
    // where P is what P's quadratic model predicts (within
    // kFastModelAgreement of the predicted decrease) at a Newton step's full
    // trial, or at the half trial of either step where P then falls from the
    // half to the full one enough (Armijo): the shorter trials the walk would
    // add lie before the half, where the model vouches for P already. With
    // the full trial alone, a Gauss-Newton step took one random robot of 999
    // into another basin: P rose between its half and full trials, both of
    // which the model predicted (CONVERGENCE.md (p)). The fixed work
    // evaluates four trials either way.
    static_assert(kFastTrials == 4, "the evaluation orders below list four trials");
    constexpr int kFull = kFastTrials - 1;
    constexpr int kHalf = kFastTrials - 2;
    static constexpr signed char kOrder[3][kFastTrials] = {
        {kFull, kHalf, 0, 1}, {kHalf, kFull, 0, 1}, {0, 1, kHalf, kFull}};
    const signed char* const order = kOrder[newton ? (modified ? 2 : 0) : 1];
    const int known = newton && modified ? 0 : 2;
    const bool polishable = newton && !modified && !resolved;
    Joints trials[kFastTrials];
    Scalar trial_P[kFastTrials];
    bool trial_clamped[kFastTrials];
    bool modelled[kFastTrials] = {false, false, false, false};
    bool agrees = false;
    bool polished = false;
    Scalar before = P;
    for (int n = 0; n < kFastTrials; ++n) {
      const int k = order[n];
      const Scalar Pt = evaluate_trial(k, trials[k], trial_clamped[k]);
      trial_P[k] = Pt;
      if (n < known) {
        const Joints move = trials[k] - q;
        // P's model: P - b^T d + 1/2 d^T H d (localHessian fills both triangles).
        const Scalar predicted = b0.dot(move) - Scalar(0.5) * move.dot(H * move);
        // (Comparisons with a NaN are false: a non-finite trial never agrees.)
        modelled[k] = predicted > Scalar(100) * slack &&
                      std::abs(P - Pt - predicted) <= kFastModelAgreement<Scalar> * predicted;
        // A Newton step's full trial decides alone where the model predicts
        // it; else the half and the full one decide together.
        agrees = agrees || (newton && modelled[kFull]) ||
                 (n + 1 == known && modelled[kHalf] && trial_P[kFull] <= trial_P[kHalf] + slack &&
                  trial_P[kFull] <= P - Scalar(1e-4) * b0.dot(trials[kFull] - q) + slack);
        if (skip_unused && agrees) break;
        // A polishable step's full trial is what the selection takes (the
        // polish) wherever it is finite, whatever the shorter ones show.
        polished =
            skip_unused && polishable && k == kFull && std::isfinite(Pt) && trials[k].allFinite();
        if (polished) break;
      } else if (skip_unused && !polishable) {
        // Once P has risen no later trial can be taken.
        if (!(std::isfinite(Pt) && Pt <= before + slack)) break;
        before = Pt;
      }
    }
    Joints next = q;
    Scalar next_P = P;
    bool found = false;
    Scalar previous = P;
    bool falling = true;
    // Where the full trial is taken without the walk (the model agrees, or
    // the polish), the early exit leaves the walk out.
    const bool took_full = agrees || polished;
    for (int k = 0; k < kFastTrials && !(skip_unused && took_full); ++k) {
      const Scalar Pt = trial_P[k];
      const Joints& trial = trials[k];
      falling = falling && std::isfinite(Pt) && Pt <= previous + slack;
      const bool descends = falling && Pt <= P - Scalar(1e-4) * b0.dot(trial - q) + slack;
      const bool polish = polishable && k + 1 == kFastTrials;
      const bool ok = trial.allFinite() && std::isfinite(Pt) && (descends || polish);
      next = ok ? trial : next;
      next_P = ok ? Pt : next_P;
      result.clamped = result.clamped || (ok && trial_clamped[k]);
      found = found || ok;
      previous = Pt;
      // Once P has risen no later trial can be taken but the polish (and the
      // early exit evaluated none after the rise).
      if (skip_unused && !falling && !polishable) break;
    }
    const int full = kFastTrials - 1;
    next = took_full ? trials[full] : next;
    next_P = took_full ? trial_P[full] : next_P;
    result.clamped = result.clamped || (took_full && trial_clamped[full]);
    found = found || took_full;
    // With early exit (skip_unused: not in the compact images), a full
    // Newton step on a positive definite H shorter than
    // kFastExitStepRatio * early_exit_qdot is the last: Newton's
    // quadratic convergence puts its end as close to the minimum as the
    // residual test would, one iteration (a system and a Hessian) sooner.
    const bool full_newton = skip_unused && took_full && newton && !modified;
    const bool settles = full_newton && longest < exit_step;
    chord_exit.keep(full_newton && params.early_exit_qdot > Scalar(0), longest);
    use_newton = found;
    P = next_P;
    q = next;
    if (settles) break;
    radius = found ? std::min(Scalar(2) * radius, kFastTrustRegion<Scalar>)
                   : radius / kFastRadiusShrink<Scalar>;
  }
  // The Euler step at the result, with the original parameters: how far the
  // paper's loop would still move from here.
  switchParams(params, shape, ws);
  (void)localSystem(robot, params, ws, q, b_T_goal, scratch_switches);
  ws.chol.compute(ws.A);
  ws.qdot = ws.chol.solve(ws.b);
  if (!q.allFinite() || !ws.qdot.allFinite()) return Status::kNonFinite;
  result.limit_active = ws.lim_w.maxCoeff() > Scalar(0) || result.clamped;
  evaluatePose(robot, ws, q);
  result.q_d0 = q;
  result.w_T_obj_d0 = robot.w_T_b * ws.b_T_obj;
  result.convergence.last_qdot = ws.qdot.norm();
  out = result;
  return Status::kOk;
}

/// F = [Theta + J_obj^T lambda; K_trp x~ - mu2 lambda] from the system in ws
/// (Theta in ws.b, J_obj, K_trp x~ in ws.xdot): groupResidual's and the
/// polish's.
template <typename Scalar, typename Model>
void assembleGroupResidual(const PlannerWorkspace<Scalar, Model>& ws, const Vec6<Scalar>& lambda,
                           Scalar mu2, Eigen::Matrix<Scalar, Model::kDof + 6, 1>& F) {
  F.template head<Model::kDof>() = ws.b;
  F.template head<Model::kDof>().noalias() += ws.J_obj.transpose() * lambda;
  F.template tail<6>() = ws.xdot - mu2 * lambda;
}

/// The KKT residual of GroupOptim at (q, lambda),
///   F = [Theta(q) + J(q)^T lambda ; K_trp x~(T_obj_d, T_obj(q)) - mu^2(q) lambda],
/// zero exactly where the constrained Euler loop of Alg. 2 stops (qdot = 0),
/// with the parameters `p` for Theta and `params` for K_trp and the damping rule.
/// Leaves Theta in ws.b, Gamma in ws.A, J_obj in ws.J_obj. Returns mu^2.
template <typename Scalar, typename Model>
Scalar groupResidual(const RobotSetup<Scalar>& robot, const Params<Scalar, Model>& p,
                     const Params<Scalar, Model>& params, PlannerWorkspace<Scalar, Model>& ws,
                     const JointVector<Scalar, Model>& q, const Vec6<Scalar>& lambda,
                     const Transform<Scalar>& b_T_obj_d, int& switches,
                     Eigen::Matrix<Scalar, Model::kDof + 6, 1>& F) {
  (void)groupSystem(robot, p, params, ws, q, b_T_obj_d, switches);
  const Scalar mu2 = objectDamping(params, ws, true);
  assembleGroupResidual(ws, lambda, mu2, F);
  return mu2;
}

}  // namespace coop::detail
