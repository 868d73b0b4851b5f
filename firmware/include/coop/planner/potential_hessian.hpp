#pragma once
// The exact Jacobian -db/dq of the right-hand side b of Eq. (10) (LocalOptim)
// and of Theta of Eq. (13) (GroupOptim), for the smooth law. With the solver's
// gain-weighted parameters (gainWeightedParams: scalar-like gains) b = -grad P
// for the potential P of fast_solver.hpp, so this is the Hessian of P:
//   transport   -C(W x~) + J_obj^T W [J_v; Jr^-1(phi) J_w]      (W = W1 K_trp,
//               phi the angular part of x~, Jr^-1 the log map's derivative;
//               C(y) = d(J_obj^T y)/dq at fixed y, kinematics/jacobian_derivative.hpp)
//   obstacles   -G (Jv^T M Jv + C_v(D)) per POI, G = W_obs K_obs,
//               D = sum s d, M = sum s (I - u u^T) + (s'(r) / r) d d^T
//               (d the POI minus the closest obstacle point, r = |d|, u the
//               line's direction, 0 for a point; s' = ds/dr of the smooth weight)
//   joint space W3 K_mpb
//   limits      diag(W_lim K_lim (g(u_lo) + g(u_hi))), g(u) = u h'(u) + h(u)
//               (1 beyond the margin's depth, 0 outside the margin).
// Exact where P is twice differentiable: everywhere except on the band's edges
// and the limit margin's edges, where h'' jumps (h' does not, so the Hessian
// is continuous there). GroupOptim's steps along its constraint curve need
// only the curvature z^T H z along one direction: groupCurvature gives it
// from the same terms contracted with z as they are computed
// (kinematics/directional_motion.hpp), without forming H.

#include "coop/kinematics/directional_motion.hpp"
#include "coop/kinematics/jacobian_derivative.hpp"
#include "coop/planner/planner_terms.hpp"

namespace coop::detail {

/// g(u) = d(u h(u))/du for the limit term, h clamped: 0 below 0, 1 above 1.
template <typename Scalar>
Scalar limitCurvature(Scalar u) {
  const Scalar c = std::min(std::max(u, Scalar(0)), Scalar(1));
  return u >= Scalar(1) ? Scalar(1) : c * c * (Scalar(9) - Scalar(8) * c);  // u h' + h
}

/// The lane operations of the obstacle Hessian's sums (addSlotToHessianSums)
/// for Value = Scalar (one POI) or an Eigen array over the POIs (every POI
/// at once, each lane with the one-POI operations: the same bits).
template <typename Scalar>
Scalar laneMax(Scalar a, Scalar b) {
  return std::max(a, b);
}
template <typename Scalar, int N>
Eigen::Array<Scalar, N, 1> laneMax(const Eigen::Array<Scalar, N, 1>& a, Scalar b) {
  return a.max(b);
}
template <typename Scalar, int N>
Eigen::Array<Scalar, N, 1> laneMax(const Eigen::Array<Scalar, N, 1>& a,
                                   const Eigen::Array<Scalar, N, 1>& b) {
  return a.max(b);
}
template <typename Scalar>
Scalar laneMin(Scalar a, Scalar b) {
  return std::min(a, b);
}
template <typename Scalar, int N>
Eigen::Array<Scalar, N, 1> laneMin(const Eigen::Array<Scalar, N, 1>& a, Scalar b) {
  return a.min(b);
}
template <typename Scalar>
Scalar laneSqrt(Scalar a) {
  return std::sqrt(a);
}
/// std::sqrt per lane: Eigen's float packets take an approximate square root
/// (EIGEN_FAST_MATH), not the correctly rounded one of a lane alone.
template <typename Scalar, int N>
Eigen::Array<Scalar, N, 1> laneSqrt(const Eigen::Array<Scalar, N, 1>& a) {
  Eigen::Array<Scalar, N, 1> r;
  for (int j = 0; j < N; ++j) r(j) = std::sqrt(a(j));
  return r;
}

/// Running sums of the obstacle Hessian's moments (see
/// obstacleHessianMoments): M's six (it is symmetric), D's three, and the
/// largest weight factor c (> 0 where some slot reaches the POI).
template <typename Value>
struct HessianSums {
  Value mxx, myy, mzz, mxy, mxz, myz;
  Value sdx, sdy, sdz;
  Value reach;

  explicit HessianSums(const Value& zero)
      : mxx(zero),
        myy(zero),
        mzz(zero),
        mxy(zero),
        mxz(zero),
        myz(zero),
        sdx(zero),
        sdy(zero),
        sdz(zero),
        reach(zero) {}
};

/// Slot n's terms added to the sums of the POI(s) at (px, py, pz): d the POI
/// minus the closest obstacle point, r = |d|, c the smooth weight's clamped
/// argument, s = h(c), w = s'(r) / r.
template <typename Value, typename Scalar, typename Model>
[[gnu::always_inline]] inline void addSlotToHessianSums(const Params<Scalar, Model>& p,
                                                        const PlannerWorkspace<Scalar, Model>& ws,
                                                        int n, const Value& px, const Value& py,
                                                        const Value& pz, HessianSums<Value>& m) {
  const Scalar band = p.obstacle_band;
  const Scalar ux = ws.ux(n), uy = ws.uy(n), uz = ws.uz(n);
  const Value rx = px - ws.ox(n);
  const Value ry = py - ws.oy(n);
  const Value rz = pz - ws.oz(n);
  const Value along = rx * ux + ry * uy + rz * uz;
  const Value dx = rx - along * ux;
  const Value dy = ry - along * uy;
  const Value dz = rz - along * uz;
  const Value r = laneSqrt(Value(dx * dx + dy * dy + dz * dz));
  const Value c = laneMin(laneMax(Value((p.r_obs - r) / band), Scalar(0)), Scalar(1));
  m.reach = laneMax(m.reach, c);
  const Value s = ws.in_use(n) * (c * c * (Scalar(3) - Scalar(2) * c));
  const Value w = ws.in_use(n) * (-Scalar(6) * c * (Scalar(1) - c) / band) /
                  laneMax(r, std::numeric_limits<Scalar>::min());
  m.mxx += s * (Scalar(1) - ux * ux) + w * dx * dx;
  m.myy += s * (Scalar(1) - uy * uy) + w * dy * dy;
  m.mzz += s * (Scalar(1) - uz * uz) + w * dz * dz;
  m.mxy += w * dx * dy - s * ux * uy;
  m.mxz += w * dx * dz - s * ux * uz;
  m.myz += w * dy * dz - s * uy * uz;
  m.sdx += s * dx;
  m.sdy += s * dy;
  m.sdz += s * dz;
}

/// The obstacle terms' second-order moments for the POI at x (base frame):
/// M = sum s (I - u u^T) + w d d^T (w = s'(r) / r) and D = sum s d. Returns
/// false where no slot reaches x (then M = 0 and D = 0). One pass over the
/// slots with nine running sums, no per-slot arrays: the Hessian sits under
/// the polish's frames, at the M7 image's stack high-water mark.
template <typename Scalar, typename Model>
bool obstacleHessianMoments(const Params<Scalar, Model>& p,
                            const PlannerWorkspace<Scalar, Model>& ws, const Vec3<Scalar>& x,
                            Mat3<Scalar>& M, Vec3<Scalar>& D) {
  HessianSums<Scalar> m(Scalar(0));
  for (int n = 0; n < ws.visited_slots; ++n) {
    addSlotToHessianSums(p, ws, n, x.x(), x.y(), x.z(), m);
  }
  M << m.mxx, m.mxy, m.mxz, m.mxy, m.myy, m.myz, m.mxz, m.myz, m.mzz;
  D = Vec3<Scalar>(m.sdx, m.sdy, m.sdz);
  return m.reach > Scalar(0);
}

#if !defined(COOP_PLANNER_COMPACT)
/// The obstacle terms' second-order moments of every POI (index j as
/// kAllPois; positions poiAt(ws, j)).
template <typename Scalar>
struct PoiHessianMoments {
  std::array<Mat3<Scalar>, kPoiCount> M;
  std::array<Vec3<Scalar>, kPoiCount> D;
  std::array<bool, kPoiCount> in_reach;
};

/// obstacleHessianMoments for every POI at once, the POIs in the lanes of
/// small arrays, a slot at a time: the same bits, and the lanes vectorise
/// where the one-POI loop's nine running sums spilled to the stack. Host
/// builds only: the flash-constrained ones keep the one-POI loop (less code,
/// and no moments of four POIs on the M7 image's stack).
template <typename Scalar, typename Model>
void allObstacleHessianMoments(const Params<Scalar, Model>& p,
                               const PlannerWorkspace<Scalar, Model>& ws,
                               PoiHessianMoments<Scalar>& out) {
  using PoiArray = PoiCoordinates<Scalar>;
  PoiArray px, py, pz;
  poiCoordinates(ws, px, py, pz);
  HessianSums<PoiArray> m(PoiArray::Zero());
  for (int n = 0; n < ws.visited_slots; ++n) addSlotToHessianSums(p, ws, n, px, py, pz, m);
  for (int j = 0; j < kPoiCount; ++j) {
    const auto k = static_cast<std::size_t>(j);
    out.M[k] << m.mxx(j), m.mxy(j), m.mxz(j), m.mxy(j), m.myy(j), m.myz(j), m.mxz(j), m.myz(j),
        m.mzz(j);
    out.D[k] = Vec3<Scalar>(m.sdx(j), m.sdy(j), m.sdz(j));
    out.in_reach[k] = m.reach(j) > Scalar(0);
  }
}
#endif

/// The obstacle Hessian's moments POI by POI (obstacleHessianMoments), for
/// the Hessian and the curvature: host builds form all four at once
/// (allObstacleHessianMoments), the flash-constrained ones each POI when it
/// is asked for (no four POIs' moments on the M7 image's stack).
template <typename Scalar, typename Model>
class ObstacleHessianMomentsByPoi {
 public:
  ObstacleHessianMomentsByPoi(const Params<Scalar, Model>& p,
                              const PlannerWorkspace<Scalar, Model>& ws)
      : p_(p), ws_(ws) {
#if !defined(COOP_PLANNER_COMPACT)
    allObstacleHessianMoments(p, ws, all_);
#endif
  }

  /// M and D of POI j, at x = poiAt(ws, j). Returns false where no slot
  /// reaches it (then M = 0 and D = 0).
  bool of(int j, const Vec3<Scalar>& x, Mat3<Scalar>& M, Vec3<Scalar>& D) const {
#if !defined(COOP_PLANNER_COMPACT)
    (void)x;
    const auto k = static_cast<std::size_t>(j);
    M = all_.M[k];
    D = all_.D[k];
    return all_.in_reach[k];
#else
    (void)j;
    return obstacleHessianMoments(p_, ws_, x, M, D);
#endif
  }

 private:
  const Params<Scalar, Model>& p_;
  const PlannerWorkspace<Scalar, Model>& ws_;
#if !defined(COOP_PLANNER_COMPACT)
  PoiHessianMoments<Scalar> all_;
#endif
};

/// H -= the obstacle terms' part for POI j at x (base frame) with the
/// moments M and D (obstacleHessianMoments), moved by joints 1..last_joint:
/// G (Jv^T M Jv + C_v(D)), the Hessian of P's obstacle term through the
/// POI's motion (addPointHessian). ws.kin at the iterate. Precondition:
/// G = W_obs K_obs is a multiple of I (the gain-weighted parameters',
/// gainWeightedParams), so that G M is symmetric.
template <typename Scalar, typename Model>
void addObstacleHessian(const Params<Scalar, Model>& p, const PlannerWorkspace<Scalar, Model>& ws,
                        int j, const Vec3<Scalar>& x, int last_joint, const Mat3<Scalar>& M,
                        const Vec3<Scalar>& D, JointMatrix<Scalar, Model>& H) {
  const Scalar g = p.W_obs(0, 0) * p.K_obs(0, 0);
  const Mat3<Scalar> S = -g * M;
  const Vec3<Scalar> y = -g * D;
#if !defined(COOP_PLANNER_COMPACT)
  // POI j's Jacobian where evaluatePoi formed it at these kinematics.
  const auto k = static_cast<std::size_t>(j);
  if (ws.poi_jv_current[k]) {
    addPointHessian(ws.kin, last_joint, ws.poi_jv[k], S, y, H);
    return;
  }
#else
  (void)j;
#endif
  addPointHessian(ws.kin, last_joint, x, S, y, H);
}

/// H -= the obstacle terms' part of the POIs from kGroupFirstPoi on, then
/// (with_object) the object POI's. Out of every obstacle's reach M = 0 and
/// D = 0: those terms add exact zeros, and are skipped where the work need
/// not be fixed (ws.fixed_work).
template <typename Scalar, typename Model>
void addObstacleHessians(const Params<Scalar, Model>& p, const PlannerWorkspace<Scalar, Model>& ws,
                         bool with_object, JointMatrix<Scalar, Model>& H) {
  const ObstacleHessianMomentsByPoi<Scalar, Model> moments(p, ws);
  for (int n = kGroupFirstPoi; n <= kPoiCount; ++n) {
    const int j = n < kPoiCount ? n : 0;  // the object POI (index 0) last
    if (j == 0 && !with_object) break;
    const Vec3<Scalar> x = poiAt(ws, j);
    const int last = poiLastJoint<Model>(kAllPois[static_cast<std::size_t>(j)]);
    Mat3<Scalar> M;
    Vec3<Scalar> D;
    if (!moments.of(j, x, M, D) && !ws.fixed_work) continue;
    addObstacleHessian(p, ws, j, x, last, M, D, H);
  }
}

/// dq^T (the obstacle terms' part of H) dq for the POI at x, moved by joints
/// 1..last_joint, with its moments M and D and the sums m of dq
/// (directional_motion.hpp): -(v^T G M v + (G D) . a), the same terms as
/// addObstacleHessian's contracted with dq twice.
template <typename Scalar, typename Model>
Scalar obstacleCurvature(const Params<Scalar, Model>& p, const Vec3<Scalar>& x, int last_joint,
                         const Mat3<Scalar>& M, const Vec3<Scalar>& D,
                         const DirectionalMotion<Scalar, Model>& m) {
  const PointMotion<Scalar> motion = pointMotion(m, last_joint, x);
  const Mat3<Scalar> G = p.W_obs * p.K_obs;
  return -(motion.v.dot(G * (M * motion.v)) + (G * D).dot(motion.a));
}

/// The limit terms' part of H at q, which is diagonal: W_lim K_lim (g(u_lo) +
/// g(u_hi)) per joint. Out of line with COOP_PLANNER_NOINLINE: one copy for
/// the Hessian and the curvature (the M7 image's flash).
template <typename Scalar, typename Model>
COOP_PLANNER_NOINLINE JointVector<Scalar, Model> limitHessianDiagonal(
    const Params<Scalar, Model>& p, const PlannerWorkspace<Scalar, Model>& ws,
    const JointVector<Scalar, Model>& q) {
  JointVector<Scalar, Model> d;
  const Scalar m = p.limit_margin;
  for (int i = 0; i < Model::kDof; ++i) {
    const Scalar u_lo = (ws.q_lo(i) + m - q(i)) / m;
    const Scalar u_hi = (q(i) - (ws.q_hi(i) - m)) / m;
    d(i) = p.W_lim * p.K_lim * (limitCurvature(u_lo) + limitCurvature(u_hi));
  }
  return d;
}

/// H += the joint-space and limit terms' part at q.
template <typename Scalar, typename Model>
void addJointHessian(const Params<Scalar, Model>& p, const PlannerWorkspace<Scalar, Model>& ws,
                     const JointVector<Scalar, Model>& q, JointMatrix<Scalar, Model>& H) {
  H += ws.W3_K_mpb;  // p.W3 * p.K_mpb, from prepare
  H.diagonal() += limitHessianDiagonal(p, ws, q);
}

/// dq^T H dq for the joint-space and limit terms' part of H at q.
template <typename Scalar, typename Model>
Scalar jointCurvature(const Params<Scalar, Model>& p, const PlannerWorkspace<Scalar, Model>& ws,
                      const JointVector<Scalar, Model>& q, const JointVector<Scalar, Model>& dq) {
  Scalar c = dq.dot(ws.W3_K_mpb * dq);
  const JointVector<Scalar, Model> limit = limitHessianDiagonal(p, ws, q);
  for (int i = 0; i < Model::kDof; ++i) c += limit(i) * dq(i) * dq(i);
  return c;
}

/// dq^T (groupHessian - C(lambda)) dq at q, C(lambda) = d(J_obj^T lambda)/dq:
/// the curvature along dq of GroupOptim's Lagrangian at fixed lambda, in
/// O(kDof) per POI (directional_motion.hpp) instead of the full Hessian's
/// O(kDof^2). Precondition as groupHessian. Out of line with
/// COOP_PLANNER_NOINLINE: its directional sums are on the stack only while it
/// runs.
template <typename Scalar, typename Model>
COOP_PLANNER_NOINLINE Scalar groupCurvature(const Params<Scalar, Model>& p,
                                            const PlannerWorkspace<Scalar, Model>& ws,
                                            const JointVector<Scalar, Model>& q,
                                            const Vec6<Scalar>& lambda,
                                            const JointVector<Scalar, Model>& dq) {
  DirectionalMotion<Scalar, Model> m;
  directionalMotion(ws.kin, dq, m);
  Scalar c = jointCurvature(p, ws, q, dq);
  const ObstacleHessianMomentsByPoi<Scalar, Model> moments(p, ws);
  for (int j = kGroupFirstPoi; j < kPoiCount; ++j) {
    const int last = poiLastJoint<Model>(kAllPois[static_cast<std::size_t>(j)]);
    const Vec3<Scalar> x = poiAt(ws, j);
    // Out of every obstacle's reach the term is an exact zero (as in
    // addObstacleHessians).
    Mat3<Scalar> M;
    Vec3<Scalar> D;
    if (!moments.of(j, x, M, D) && !ws.fixed_work) continue;
    c += obstacleCurvature(p, x, last, M, D, m);
  }
  const PointMotion<Scalar> object = pointMotion(m, Model::kDof, ws.b_T_obj.p);
  const Vec3<Scalar> alpha = m.alpha[static_cast<std::size_t>(Model::kDof - 1)];
  return c - (lambda.template head<3>().dot(object.a) + lambda.template tail<3>().dot(alpha));
}

/// H = -dTheta/dq of GroupOptim's terms (POIs from kGroupFirstPoi on) at q.
/// Precondition: ws prepared with p, ws.kin and ws.b_T_obj at q
/// (groupSystem or evaluateKinematics).
template <typename Scalar, typename Model>
void groupHessian(const Params<Scalar, Model>& p, PlannerWorkspace<Scalar, Model>& ws,
                  const JointVector<Scalar, Model>& q, JointMatrix<Scalar, Model>& H) {
  H.setZero();
  addJointHessian(p, ws, q, H);
  addObstacleHessians(p, ws, false, H);
}

/// H += J_obj^T W [J_v; Jr^-1(phi) J_w], the first half of LocalOptim's
/// transport part (see localHessian), W = W1 K_trp (`diagonal`: W is, and
/// scales rows), x = x~(T_goal, T_obj(q)).
template <typename Scalar, typename Model>
COOP_PLANNER_NOINLINE void addTransportGaussNewton(const PlannerWorkspace<Scalar, Model>& ws,
                                                   const Mat6<Scalar>& W, bool diagonal,
                                                   const Vec6<Scalar>& x,
                                                   JointMatrix<Scalar, Model>& H) {
  Jacobian<Scalar, Model> dx = ws.J_obj;
  dx.template bottomRows<3>() = rightJacobianInverseSO3(Vec3<Scalar>(x.template tail<3>())) *
                                ws.J_obj.template bottomRows<3>();
  Jacobian<Scalar, Model> Wdx;
  if (diagonal) {
    Wdx.noalias() = W.diagonal().asDiagonal() * dx;
  } else {
    Wdx.noalias() = W * dx;
  }
  addTransposedProduct<Scalar, 6, Model::kDof>(ws.J_obj, Wdx, H);
}

/// C = d(J_obj^T y)/dq at fixed y (kinematics/jacobian_derivative.hpp), the
/// second half of LocalOptim's transport part, y = W x~.
template <typename Scalar, typename Model>
COOP_PLANNER_NOINLINE void transportCurvature(const PlannerWorkspace<Scalar, Model>& ws,
                                              const Vec6<Scalar>& y,
                                              JointMatrix<Scalar, Model>& C) {
  contractedJacobianDerivative(ws.kin, Model::kDof, ws.b_T_obj.p,
                               Vec3<Scalar>(y.template head<3>()),
                               Vec3<Scalar>(y.template tail<3>()), C);
}

/// H += LocalOptim's transport part at q (see localHessian), in two
/// functions of their own so that their locals are on the stack only while
/// they run (COOP_PLANNER_NOINLINE). x~ is localSystem's (ws.pose_error).
template <typename Scalar, typename Model>
COOP_PLANNER_NOINLINE void addTransportHessian(const Params<Scalar, Model>& p,
                                               const PlannerWorkspace<Scalar, Model>& ws,
                                               JointMatrix<Scalar, Model>& H) {
  // Transport: b = J^T W x~, dx~/dq = -[J_v; Jr^-1(phi) J_w]. Diagonal gains
  // (the paper's scalars; a property of the parameters, fixed for the call)
  // multiply element-wise: the same numbers as the full products (in the
  // images too: 2.2 % of the M7's cycle for 8 B of flash, CONVERGENCE.md (u)).
  const bool diagonal = ws.w1_diagonal && ws.k_trp_diagonal;
  const Mat6<Scalar> W = gainProduct(p.W1, p.K_trp, diagonal);
  const Vec6<Scalar>& x = ws.pose_error;
  Vec6<Scalar> y;
  if (diagonal) {
    y = W.diagonal().cwiseProduct(x);
  } else {
    y.noalias() = W * x;
  }
  JointMatrix<Scalar, Model> C;
  transportCurvature(ws, y, C);
  addTransportGaussNewton(ws, W, diagonal, x, H);
  H -= C;
}

/// H = -db/dq of LocalOptim's Eq. (10) at q (all four POIs and the transport
/// term). Precondition: ws prepared with p; localSystem(p) at q (ws.kin,
/// ws.b_T_obj, ws.J_obj and ws.pose_error).
template <typename Scalar, typename Model>
void localHessian(const Params<Scalar, Model>& p, PlannerWorkspace<Scalar, Model>& ws,
                  const JointVector<Scalar, Model>& q, JointMatrix<Scalar, Model>& H) {
  H.setZero();
  addJointHessian(p, ws, q, H);
  addObstacleHessians(p, ws, true, H);
  addTransportHessian(p, ws, H);
}

}  // namespace coop::detail
