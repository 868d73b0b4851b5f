#pragma once
// Planner parameters (constant per deployment). The gains and weights are the
// paper's (Section 5.1): K_trp = 3, W1 = 1, K_obs = 2, W_obs = 30, r_obs = 0.3 m,
// K_mpb = 1, W3 = 0.2, T_itr = 5 s, dt_itr = 0.01 s, q_mpb = the ready pose.
// A gain or weight is a full matrix; a scalar means scalar * identity.
// `Params{}` is the default preset (DESIGN.md): the smooth law solved by
// Newton steps (Solver::kFast, fast_solver.hpp), constant work on every path.
// paperParams() is the `paper` preset: the paper's switched law and its
// 500-step Euler loop.

#include <cstdint>

#include "coop/kinematics/forward_kinematics.hpp"

namespace coop {

/// How the weight W2 of a (POI, obstacle) pair depends on its distance d.
enum class ObstacleLaw : std::uint8_t {
  kPaper = 0,   ///< Eq. (5)-(6): W_obs inside r_obs, 0 outside (switches)
  kSmooth = 1,  ///< W_obs * h((r_obs - |d|) / band), h the smoothstep (DESIGN.md)
};

/// How a planner call finds its stationary point.
enum class Solver : std::uint8_t {
  kEuler = 0,  ///< the paper's fixed-step loop (T_itr / dt_itr steps)
  kFast = 1,   ///< Newton steps with a line search on the same stationary point
               ///< (fast_solver.hpp), the default; needs the smooth law and
               ///< scalar-like gains
};

/// The hard cap of the fast solver's iterations (bounds its worst case).
inline constexpr int kMaxFastIterations = 30;

template <typename Scalar, typename Model = PandaModel>
struct Params {
  static constexpr int kDof = Model::kDof;
  using Mat3s = Mat3<Scalar>;
  using Mat6s = Mat6<Scalar>;
  using MatJ = Eigen::Matrix<Scalar, kDof, kDof>;
  using Joints = JointVector<Scalar, Model>;

  Mat6s K_trp = Scalar(3) * Mat6s::Identity();   ///< transport P gain [1/s], 6x6
  Mat6s W1 = Mat6s::Identity();                  ///< transport weight, 6x6, SPD
  Mat3s K_obs = Scalar(2) * Mat3s::Identity();   ///< avoidance P gain [1/s], 3x3
  Mat3s W_obs = Scalar(30) * Mat3s::Identity();  ///< avoidance weight, 3x3, SPD
  Scalar r_obs = Scalar(0.3);                    ///< reaction radius [m]
  MatJ K_mpb = MatJ::Identity();                 ///< manipulability P gain [1/s], kDof x kDof
  MatJ W3 = Scalar(0.2) * MatJ::Identity();      ///< joint-space weight, kDof x kDof, SPD
  Scalar T_itr = Scalar(5);                      ///< planning horizon [s]
  Scalar dt_itr = Scalar(0.01);                  ///< iteration step [s]
  Joints q_mpb = readyPose();                    ///< best-manipulability pose [rad]

  ObstacleLaw obstacle_law = ObstacleLaw::kSmooth;
  Scalar obstacle_band = Scalar(0.05);  ///< smooth law's ramp width [m]

  Solver solver = Solver::kFast;
  /// Iterations of the fast LocalOptim (each: one Newton step with a line
  /// search), 1..kMaxFastIterations; it always runs all of them unless
  /// early_exit_qdot > 0. GroupOptim runs at most kFastGroupIterations of them.
  /// Measured: at most 24 until stationary on 200 random robots (CONVERGENCE.md).
  int fast_iterations = 30;

  /// Joint-limit term (beyond the paper): inside `limit_margin` of a limit the
  /// joint is pulled back to the margin's edge with K_lim, weighted by
  /// W_lim * h(depth / margin); zero weight elsewhere, so results far from the
  /// limits are untouched.
  Scalar limit_margin = Scalar(0.1);  ///< [rad]
  Scalar K_lim = Scalar(2);           ///< [1/s]
  Scalar W_lim = Scalar(30);          ///< weight (same scale as W_obs)

  /// Below this sigma_min(J_obj) the coordinated step's 6x6 inverse is damped.
  Scalar damping_sigma = Scalar(0.05);
  /// Measured q may lie this far outside the position limits [rad] (then clamped).
  Scalar q_tolerance = Scalar(0.01);
  /// Optional early exit (never the default); 0 = off. Euler loops: stop once
  /// |qdot| < this [rad/s]. Fast solver: stop at the first iterate whose
  /// residual is below this and that is a minimum (not a saddle or maximum);
  /// LocalOptim also after a full Newton step at a minimum that is shorter
  /// than 100 times this [rad] (kFastExitStepRatio), or after a step solved
  /// with the previous iteration's Hessian whose estimated error is below
  /// this [rad] (chord_exit.hpp); neither in the Cortex-M images, which
  /// leave out no work.
  /// With it on, a call's cost depends on its input anyway, so the obstacle
  /// terms also skip the empty slots and the POIs no obstacle reaches (the
  /// same iterates; PlannerWorkspace::fixed_work).
  Scalar early_exit_qdot = Scalar(0);

  /// Self-motion rate limit between two coordinated references (beyond the
  /// paper; self_motion_limit.hpp): along the null space of J_obj a joint
  /// moves at most self_motion_rate * its speed limit per reference_period,
  /// the object's motion is never slowed. 0 = off. Applied by the node's
  /// planner (CoopPlanner::follow), not by groupOptim itself.
  Scalar self_motion_rate = Scalar(0.5);
  Scalar reference_period = Scalar(0.01);  ///< the node's cycle period [s]

  /// The fixed number of iterations round(T_itr / dt_itr).
  int steps() const { return static_cast<int>(T_itr / dt_itr + Scalar(0.5)); }

  static Joints readyPose() {
    Joints q;
    for (int i = 0; i < kDof; ++i) q(i) = Scalar(Model::kQReady[static_cast<std::size_t>(i)]);
    return q;
  }
};

/// The `paper` preset: the paper's switched law (Eq. 5-6) and its fixed-horizon
/// Euler loop (T_itr / dt_itr = 500 steps), checked number by number against
/// the paper's definitions. It is there to reproduce the paper.
template <typename Scalar, typename Model = PandaModel>
Params<Scalar, Model> paperParams() {
  Params<Scalar, Model> p;
  p.obstacle_law = ObstacleLaw::kPaper;
  p.solver = Solver::kEuler;
  return p;
}

/// The paper preset in fewer, longer steps (dt_itr = 0.05 s: 100 instead of
/// 500 steps, the same horizon). Its result is compared with the paper
/// preset's in the tests and the README.
template <typename Scalar, typename Model = PandaModel>
Params<Scalar, Model> coarseStepParams() {
  Params<Scalar, Model> p = paperParams<Scalar, Model>();
  p.dt_itr = Scalar(0.05);
  return p;
}

/// The most iterations a planner call may run (bounds the worst case).
inline constexpr int kMaxPlannerSteps = 100000;

}  // namespace coop
