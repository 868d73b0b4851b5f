#pragma once
// The terms of the velocity-level problems (Eq. 1 and Eq. 11) at one iterate,
// shared by LocalOptim and GroupOptim. Every (POI, obstacle) pair over the
// whole obstacle capacity, and every joint-limit term, is evaluated in every
// step, with a zero weight when inactive, so the instruction count does not
// depend on the input; a call that may stop early (early_exit_qdot > 0)
// skips the empty slots and the POIs no obstacle reaches instead
// (PlannerWorkspace::fixed_work).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include <Eigen/Cholesky>

#include "coop/kinematics/pose_error.hpp"
#include "coop/planner/gain_matrices.hpp"
#include "coop/planner/obstacle_moments.hpp"
#include "coop/planner/params.hpp"
#include "coop/planner/results.hpp"
#include "coop/planner/robot_setup.hpp"
#include "coop/planner/workspace.hpp"

// Image builds (COOP_PLANNER_STACK_SPLIT, the bare-metal toolchains) keep
// the solver pieces marked with it out of line, so that their locals are on
// the stack only while they run (the M7's RAM budget); elsewhere the compiler
// decides. Either way the arithmetic is the same.
#if defined(COOP_PLANNER_STACK_SPLIT)
#define COOP_PLANNER_NOINLINE __attribute__((noinline))
#else
#define COOP_PLANNER_NOINLINE
#endif

namespace coop::detail {

template <typename Derived>
auto smoothstepArray(const Eigen::ArrayBase<Derived>& x) {
  using Scalar = typename Derived::Scalar;
  const auto c = x.max(Scalar(0)).min(Scalar(1)).eval();
  return (c * c * (Scalar(3) - Scalar(2) * c)).eval();
}

/// The same bits (NaN and the sign of zero included). Element by element
/// rather than std::memcmp: a library call on the host (and its lazy
/// binding on the first one) for what is a few integer compares.
template <typename Derived>
bool sameBits(const Eigen::DenseBase<Derived>& a, const Eigen::DenseBase<Derived>& b) {
  using Scalar = typename Derived::Scalar;
  using Bits = std::conditional_t<sizeof(Scalar) == 8, std::uint64_t, std::uint32_t>;
  static_assert(sizeof(Bits) == sizeof(Scalar), "a 32- or 64-bit floating-point type");
  const Scalar* x = a.derived().data();
  const Scalar* y = b.derived().data();
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    Bits u = 0;
    Bits v = 0;
    std::memcpy(&u, x + i, sizeof u);
    std::memcpy(&v, y + i, sizeof v);
    if (u != v) return false;
  }
  return true;
}

/// The kinematics in ws are no longer taken for any joints' (evaluatePose).
template <typename Scalar, typename Model>
void forgetKinematics(PlannerWorkspace<Scalar, Model>& ws) {
  ws.pose_current = false;
  ws.jacobian_current = false;
}

/// The grasp of the kinematics in ws: prepare() records robot's, and forgets
/// the kinematics where it differs from the last one's. Every evaluation
/// until the next prepare() is for the robot prepared with.
template <typename Scalar, typename Model>
void recordGrasp(const RobotSetup<Scalar>& robot, PlannerWorkspace<Scalar, Model>& ws) {
  if (sameBits(robot.ee_T_obj.R, ws.kin_ee_T_obj.R) &&
      sameBits(robot.ee_T_obj.p, ws.kin_ee_T_obj.p)) {
    return;
  }
  ws.kin_ee_T_obj = robot.ee_T_obj;
  forgetKinematics(ws);
}

/// The constants of the parameters: the weights' factors, the diagonal
/// flags and the joint limits. `shape`: gainShape(params).
template <typename Scalar, typename Model>
void prepareGains(const Params<Scalar, Model>& params, const GainShape& shape,
                  PlannerWorkspace<Scalar, Model>& ws) {
  // Their Cholesky factors (validated positive definite). Diagonal weights
  // (the paper's scalars) factor element-wise and whiten by a row scaling
  // instead of a triangular product: a property of the parameters, fixed for
  // the call.
  ws.w1_diagonal = shape.W1;
  ws.k_trp_diagonal = shape.K_trp;
  ws.wobs_diagonal = shape.W_obs;
  ws.L1t = upperCholeskyFactor(params.W1, ws.w1_diagonal);
  ws.Lobs_t = upperCholeskyFactor(params.W_obs, ws.wobs_diagonal);
  ws.Lobs_tK.noalias() = ws.Lobs_t * params.K_obs;
  ws.Q_obs.noalias() = ws.Lobs_tK.transpose() * ws.Lobs_tK;
  const Mat3<Scalar> Q_iso = Scalar(ws.Q_obs.trace() / Scalar(3)) * Mat3<Scalar>::Identity();
  ws.q_obs_isotropic = (ws.Q_obs - Q_iso).cwiseAbs().maxCoeff() == Scalar(0);
  // Diagonal joint-space gains (the paper's scalars) turn three 7x7
  // matrix-vector products per step into element-wise ones.
  ws.joint_terms_diagonal = shape.W3 && shape.K_mpb;
  ws.w3_diagonal = params.W3.diagonal();
  ws.k_mpb_diagonal = params.K_mpb.diagonal();
  ws.W3_K_mpb = gainProduct(params.W3, params.K_mpb, ws.joint_terms_diagonal);
  for (int i = 0; i < Model::kDof; ++i) {
    ws.q_lo(i) = Scalar(Model::kQMin[static_cast<std::size_t>(i)]);
    ws.q_hi(i) = Scalar(Model::kQMax[static_cast<std::size_t>(i)]);
  }
}

/// The tallies of weight switches and the stacked rows, cleared.
template <typename Scalar, typename Model>
void clearTerms(PlannerWorkspace<Scalar, Model>& ws) {
  for (auto& a : ws.was_active) a.setZero();
  ws.R.setZero();
  ws.t.setZero();
  ws.cost_offset.fill(Scalar(0));
}

/// Per-call constants (prepareGains) and the obstacles moved into the
/// robot's base frame. `shape`: gainShape(params).
template <typename Scalar, typename Model>
void prepare(const Params<Scalar, Model>& params, const GainShape& shape,
             const RobotSetup<Scalar>& robot, const ObstacleSet<Scalar, kMaxObstacles>& w_obstacles,
             PlannerWorkspace<Scalar, Model>& ws) {
  prepareGains(params, shape, ws);
  const Transform<Scalar> b_T_w = robot.w_T_b.inverse();
  for (int k = 0; k < PlannerWorkspace<Scalar, Model>::kSlots; ++k) {
    const auto slot = static_cast<std::size_t>(k);
    const bool live = slot < w_obstacles.size;
    const Obstacle<Scalar> o =
        live ? w_obstacles.items[slot].transformed(b_T_w) : Obstacle<Scalar>{};
    ws.ox(k) = live ? o.p.x() : Scalar(0);
    ws.oy(k) = live ? o.p.y() : Scalar(0);
    ws.oz(k) = live ? o.p.z() : Scalar(0);
    // A point is a line without direction: the along-line part vanishes with u = 0.
    const bool line = live && o.kind == ObstacleKind::kLine;
    ws.ux(k) = line ? o.dir.x() : Scalar(0);
    ws.uy(k) = line ? o.dir.y() : Scalar(0);
    ws.uz(k) = line ? o.dir.z() : Scalar(0);
    ws.in_use(k) = live ? Scalar(1) : Scalar(0);
  }
  recordGrasp(robot, ws);
  ws.fixed_work = !(params.early_exit_qdot > Scalar(0));
  ws.visited_slots =
      ws.fixed_work ? PlannerWorkspace<Scalar, Model>::kSlots : static_cast<int>(w_obstacles.size);
  clearTerms(ws);
}

template <typename Scalar, typename Model>
void prepare(const Params<Scalar, Model>& params, const RobotSetup<Scalar>& robot,
             const ObstacleSet<Scalar, kMaxObstacles>& w_obstacles,
             PlannerWorkspace<Scalar, Model>& ws) {
  prepare(params, gainShape(params), robot, w_obstacles, ws);
}

/// A workspace prepared for one call switched to other parameters of the
/// same call with the same early_exit_qdot (the fast solvers' gain-weighted
/// ones and back): prepare() but for the obstacles, the grasp and the
/// kinematics, which stay. `shape`: gainShape(params).
template <typename Scalar, typename Model>
void switchParams(const Params<Scalar, Model>& params, const GainShape& shape,
                  PlannerWorkspace<Scalar, Model>& ws) {
  prepareGains(params, shape, ws);
  clearTerms(ws);
}

/// Position of POI index j at the current iterate (the object from ws.b_T_obj).
template <typename Scalar, typename Model>
Vec3<Scalar> poiAt(const PlannerWorkspace<Scalar, Model>& ws, int j) {
  switch (kAllPois[static_cast<std::size_t>(j)]) {
    case Poi::kObject:
      return ws.b_T_obj.p;
    case Poi::kGripper:
      return ws.kin.tcp.p;
    case Poi::kWrist:
      return ws.kin.frames[static_cast<std::size_t>(Model::kWristFrame)].p;
    case Poi::kElbow:
      return ws.kin.frames[static_cast<std::size_t>(Model::kElbowFrame)].p;
  }
  return ws.kin.tcp.p;
}

/// Coordinates of every POI, as arrays over the POIs (index j as kAllPois).
template <typename Scalar>
using PoiCoordinates = Eigen::Array<Scalar, kPoiCount, 1>;

/// The POIs' positions at the current iterate (poiAt), one array per axis.
template <typename Scalar, typename Model>
void poiCoordinates(const PlannerWorkspace<Scalar, Model>& ws, PoiCoordinates<Scalar>& px,
                    PoiCoordinates<Scalar>& py, PoiCoordinates<Scalar>& pz) {
  for (int j = 0; j < kPoiCount; ++j) {
    const Vec3<Scalar> x = poiAt(ws, j);
    px(j) = x.x();
    py(j) = x.y();
    pz(j) = x.z();
  }
}

/// Forward kinematics and the object pose at q (ws.kin, ws.b_T_obj), for the
/// robot ws was prepared with. Where the work need not be fixed (early exit)
/// an evaluation at the joints of the last one is skipped: it would write the
/// same bits. The line searches' accepted trial is where the next iteration
/// starts, and the last iterate is where the result's step is evaluated. The
/// fixed work evaluates every time, so that every call costs the same.
template <typename Scalar, typename Model>
void evaluatePose(const RobotSetup<Scalar>& robot, PlannerWorkspace<Scalar, Model>& ws,
                  const JointVector<Scalar, Model>& q) {
  if (!ws.fixed_work && ws.pose_current && sameBits(q, ws.kin_q)) return;
  forwardKinematics(ws.kin, q);
  Transform<Scalar>::compose(ws.kin.tcp, robot.ee_T_obj, ws.b_T_obj);
#if !defined(COOP_PLANNER_COMPACT)
  ws.trial_pose_current = false;
  ws.poi_jv_current.fill(false);
#endif
  ws.pose_current = !ws.fixed_work;
  ws.jacobian_current = false;
  if (ws.pose_current) ws.kin_q = q;
}

/// x~(b_T_goal, ws.b_T_obj): potential()'s where it evaluated it at these
/// kinematics for the same goal (ws.trial_pose_current; the same bits), else
/// the log map's.
template <typename Scalar, typename Model>
Vec6<Scalar> poseErrorAtPose(const PlannerWorkspace<Scalar, Model>& ws,
                             const Transform<Scalar>& b_T_goal) {
#if !defined(COOP_PLANNER_COMPACT)
  if (ws.trial_pose_current && sameBits(b_T_goal.R, ws.trial_goal.R) &&
      sameBits(b_T_goal.p, ws.trial_goal.p)) {
    return ws.trial_pose_error;
  }
#endif
  return poseError(b_T_goal, ws.b_T_obj);
}

/// Forward kinematics, object pose and J_obj at q (skipped as evaluatePose).
template <typename Scalar, typename Model>
void evaluateKinematics(const RobotSetup<Scalar>& robot, PlannerWorkspace<Scalar, Model>& ws,
                        const JointVector<Scalar, Model>& q) {
  if (!ws.fixed_work && ws.jacobian_current && sameBits(q, ws.kin_q)) return;
  evaluatePose(robot, ws, q);
  pointJacobian(ws.kin, Model::kDof, ws.b_T_obj.p, ws.J_obj);
  ws.jacobian_current = ws.pose_current;  // never without the pose (fixed work: neither)
}

/// Law (5)-(6), or the smooth law, for POI j against every obstacle slot:
/// writes POI j's rows of R and t (rows sqrt(S_j) L^T J_v, targets
/// L^T K_obs D_j / sqrt(S_j), with S_j = sum s and D_j = sum s d), its cost
/// offset, and counts weight switches against the previous step.
template <typename Scalar, typename Model>
void evaluatePoi(const Params<Scalar, Model>& params, PlannerWorkspace<Scalar, Model>& ws, int j,
                 int& switches) {
  const auto k = static_cast<std::size_t>(j);
  const Vec3<Scalar> x = poiAt(ws, j);
  const ObstacleMoments<Scalar> m = obstacleMoments(params, ws, x, ws.was_active[k], switches);
  const int row = kTransportRows + 3 * j;
  if (!ws.fixed_work && m.S == Scalar(0)) {
    // No obstacle reaches the POI: its rows, target and offset are zero, as
    // below (sqrt(S) = 0), without its Jacobian.
    ws.R.template middleRows<3>(row).setZero();
    ws.t.template segment<3>(row).setZero();
    ws.cost_offset[k] = Scalar(0);
    return;
  }
  const Scalar root = std::sqrt(m.S);
  // 1 / sqrt(S) for S > 0 and 0 for S = 0, without a branch or an overflow.
  const Scalar inv_root = root / std::max(m.S, std::numeric_limits<Scalar>::min());
#if !defined(COOP_PLANNER_COMPACT)
  LinearJacobian<Scalar, Model>& Jv = ws.poi_jv[k];
  ws.poi_jv_current[k] = true;
#else
  LinearJacobian<Scalar, Model>& Jv = ws.Jv;
#endif
  if (kAllPois[k] == Poi::kObject) {
    Jv = ws.J_obj.template topRows<3>();
  } else {
    pointLinearJacobian(ws.kin, poiLastJoint<Model>(kAllPois[k]), x, Jv);
  }
  if (ws.wobs_diagonal) {
    ws.R.template middleRows<3>(row).noalias() = (root * ws.Lobs_t.diagonal()).asDiagonal() * Jv;
  } else {
    ws.R.template middleRows<3>(row).noalias() = (root * ws.Lobs_t) * Jv;
  }
  const Vec3<Scalar> LtKD = ws.Lobs_tK * m.D;
  const Vec3<Scalar> target = inv_root * LtKD;
  ws.t.template segment<3>(row) = target;
  ws.cost_offset[k] = m.E - target.squaredNorm();
}

/// The joint-limit term: inside limit_margin of a limit, weight
/// W_lim * h(depth / margin) towards the margin's edge with gain K_lim.
/// Returns true when some weight is non-zero.
template <typename Scalar, typename Model>
bool evaluateLimits(const Params<Scalar, Model>& params, PlannerWorkspace<Scalar, Model>& ws,
                    const JointVector<Scalar, Model>& q) {
  const Scalar m = params.limit_margin;
  const auto lo_edge = (ws.q_lo.array() + m).eval();
  const auto hi_edge = (ws.q_hi.array() - m).eval();
  const auto w_lo = (params.W_lim * smoothstepArray((lo_edge - q.array()) / m)).eval();
  const auto w_hi = (params.W_lim * smoothstepArray((q.array() - hi_edge) / m)).eval();
  ws.lim_w = (w_lo + w_hi).matrix();
  const auto wv = (params.K_lim * (w_lo * (lo_edge - q.array()) + w_hi * (hi_edge - q.array())));
  ws.lim_v = (wv / ws.lim_w.array().max(std::numeric_limits<Scalar>::min())).matrix();
  return ws.lim_w.maxCoeff() > Scalar(0);
}

/// Whether the rows [kFirstRow, kStackRows) of R may be left out of A and b:
/// where the work need not be fixed, GroupOptim's rows (no transport rows)
/// add exact zeros where no obstacle reaches a POI (evaluatePoi). (LocalOptim's
/// transport rows alone would sum in another order than with the zero rows:
/// not the same bits.)
template <typename Scalar, typename Model, int kFirstRow>
bool zeroRowsSkipped(const PlannerWorkspace<Scalar, Model>& ws) {
  constexpr int kRows = kStackRows - kFirstRow;
  if constexpr (kFirstRow >= kTransportRows) {
    return !ws.fixed_work && (ws.R.template bottomRows<kRows>().array() == Scalar(0)).all();
  } else {
    return false;
  }
}

/// A (lower triangle) from the rows [kFirstRow, kStackRows) of R (left out
/// where `skip_rows`, see zeroRowsSkipped) and the joint-space and limit
/// terms: assembleSystem's A, also on its own for the fast LocalOptim, which
/// forms it only in the iterations whose step uses it.
template <typename Scalar, typename Model, int kFirstRow>
[[gnu::always_inline]] inline void assembleGram(const Params<Scalar, Model>& params,
                                                PlannerWorkspace<Scalar, Model>& ws,
                                                bool skip_rows) {
  constexpr int kRows = kStackRows - kFirstRow;
  ws.A = params.W3;
  ws.A.diagonal() += ws.lim_w;
  // R^T R over whole columns of R (contiguous in memory: the dot products
  // vectorise). The zero entries of the elbow's and wrist's rows, in the
  // columns of the joints after their frames, cost less this way than the
  // short per-block products that would skip them (measured: more
  // instructions on both the host and the M7).
  if (!skip_rows) addGramLower<Scalar, kRows, Model::kDof>(ws.R.template bottomRows<kRows>(), ws.A);
}

/// A (lower triangle) and b from the rows [first_row, kStackRows) of R, t, and
/// the joint-space and limit terms; b alone where `with_a` is false (A left
/// as it was).
template <typename Scalar, typename Model, int kFirstRow>
void assembleSystem(const Params<Scalar, Model>& params, PlannerWorkspace<Scalar, Model>& ws,
                    const JointVector<Scalar, Model>& q, bool with_a = true) {
  constexpr int kRows = kStackRows - kFirstRow;
  const bool skip_rows = zeroRowsSkipped<Scalar, Model, kFirstRow>(ws);
  if (with_a) assembleGram<Scalar, Model, kFirstRow>(params, ws, skip_rows);
  const JointVector<Scalar, Model> to_best = params.q_mpb - q;
  if (ws.joint_terms_diagonal) {
    ws.qdot_mpb = ws.k_mpb_diagonal.cwiseProduct(to_best);
    ws.b = ws.w3_diagonal.cwiseProduct(ws.qdot_mpb);
  } else {
    ws.qdot_mpb.noalias() = params.K_mpb * to_best;
    ws.b.noalias() = ws.W3_K_mpb * to_best;
  }
  ws.b += ws.lim_w.cwiseProduct(ws.lim_v);
  if (skip_rows) return;
  ws.b.noalias() +=
      ws.R.template bottomRows<kRows>().transpose() * ws.t.template bottomRows<kRows>();
}

/// The transport rows L1^T J_obj and targets L1^T xdot (W1 = L1 L1^T).
template <typename Scalar, typename Model>
void writeTransportRows(PlannerWorkspace<Scalar, Model>& ws) {
  if (ws.w1_diagonal) {
    ws.R.template topRows<kTransportRows>().noalias() = ws.L1t.diagonal().asDiagonal() * ws.J_obj;
    ws.t.template head<kTransportRows>() = ws.L1t.diagonal().cwiseProduct(ws.xdot);
  } else {
    ws.R.template topRows<kTransportRows>().noalias() = ws.L1t * ws.J_obj;
    ws.t.template head<kTransportRows>().noalias() = ws.L1t * ws.xdot;
  }
}

/// Adds the step's obstacle, manipulability and limit costs (times dt) for
/// ws.qdot, for the POIs from index first_poi on.
template <typename Scalar, typename Model>
void addJointCosts(const Params<Scalar, Model>& params, const PlannerWorkspace<Scalar, Model>& ws,
                   int first_poi, Scalar dt, PlanCosts<Scalar>& cost) {
  Scalar obs = Scalar(0);
  for (int j = first_poi; j < kPoiCount; ++j) {
    const int row = kTransportRows + 3 * j;
    const Vec3<Scalar> e =
        ws.R.template middleRows<3>(row) * ws.qdot - ws.t.template segment<3>(row);
    obs += e.squaredNorm() + ws.cost_offset[static_cast<std::size_t>(j)];
  }
  const JointVector<Scalar, Model> e = ws.qdot - ws.qdot_mpb;
  const JointVector<Scalar, Model> el = ws.qdot - ws.lim_v;
  cost.obs += Scalar(0.5) * obs * dt;
  const Scalar mpb =
      ws.joint_terms_diagonal ? e.dot(ws.w3_diagonal.cwiseProduct(e)) : e.dot(params.W3 * e);
  cost.mpb += Scalar(0.5) * mpb * dt;
  cost.lim += Scalar(0.5) * ws.lim_w.dot(el.cwiseProduct(el)) * dt;
}

/// q + qdot dt, clamped to the position limits (the last guard). Returns
/// true when the clamp changed something.
template <typename Scalar, typename Model>
bool integrateClamped(const PlannerWorkspace<Scalar, Model>& ws, Scalar dt,
                      JointVector<Scalar, Model>& q) {
  const JointVector<Scalar, Model> free = q + ws.qdot * dt;
  q = free.cwiseMax(ws.q_lo).cwiseMin(ws.q_hi);
  return (q - free).cwiseAbs().maxCoeff() > Scalar(0);
}

}  // namespace coop::detail
