#pragma once
// All per-call scratch of the planner, as one fixed-size value (Pinocchio's
// "Data"): a planner instance needs exactly sizeof(PlannerWorkspace) bytes,
// known at compile time, and can live in static memory.
//
// Each step's problem is kept in least-squares form: the transport and
// obstacle terms of Eq. (1) are the rows of R (whitened by their weights) and
// targets t, so that A = W3 + diag(lim_w) + R^T R and b = W3 qdot_mpb +
// lim_w .* lim_v + R^T t (Eq. 10; Gamma and Theta of Eq. 13 without the
// transport rows).

#include <array>
#include <cstdint>

#include "coop/kinematics/points_of_interest.hpp"
#include "coop/planner/cholesky.hpp"
#include "coop/planner/obstacles.hpp"

namespace coop {

/// Rows of the stacked least-squares system: 6 transport rows, then 3 per POI.
inline constexpr int kTransportRows = 6;
inline constexpr int kStackRows = kTransportRows + 3 * kPoiCount;
/// The first POI index GroupOptim uses (kAllPois: object, gripper, wrist, elbow).
inline constexpr int kGroupFirstPoi = 1;

template <typename Scalar, typename Model = PandaModel>
struct PlannerWorkspace {
  static constexpr int kDof = Model::kDof;
  static constexpr int kSlots = static_cast<int>(kMaxObstacles);
  using MatJ = Eigen::Matrix<Scalar, kDof, kDof>;
  using Joints = JointVector<Scalar, Model>;
  using SlotArray = Eigen::Array<Scalar, kSlots, 1>;

  KinematicsData<Scalar, Model> kin;
  Transform<Scalar> b_T_obj;      ///< object pose at the iterate (base frame)
  Jacobian<Scalar, Model> J_obj;  ///< 6 x kDof
  /// The joints kin and b_T_obj (and J_obj, where jacobian_current, which
  /// implies pose_current) were last evaluated at, for the grasp
  /// kin_ee_T_obj (evaluatePose; prepare() forgets them where the grasp
  /// changes). Only kept where the work need not be fixed.
  Joints kin_q = Joints::Zero();
  Transform<Scalar> kin_ee_T_obj{};
  bool pose_current = false;
  bool jacobian_current = false;
  LinearJacobian<Scalar, Model> Jv;  ///< 3 x kDof, scratch for one POI
#if !defined(COOP_PLANNER_COMPACT)
  /// Host builds: each POI's linear Jacobian as evaluatePoi last formed it
  /// (instead of the scratch Jv), valid while poi_jv_current[j] (evaluatePose
  /// clears it where it moves the kinematics): the obstacle Hessian reads it.
  std::array<LinearJacobian<Scalar, Model>, kPoiCount> poi_jv;
  std::array<bool, kPoiCount> poi_jv_current{};
#endif

  /// Stacked rows R (kStackRows x kDof) and targets t (kStackRows).
  Eigen::Matrix<Scalar, kStackRows, kDof> R;
  Eigen::Matrix<Scalar, kStackRows, 1> t;

  /// Per POI: E_j = sum s (K d)^T W_obs (K d) - |t_j|^2 (what the cost needs
  /// beyond |R_j qdot - t_j|^2).
  std::array<Scalar, kPoiCount> cost_offset{};
  std::array<SlotArray, kPoiCount> was_active{};  ///< 1 where the pair's weight was > 0

  /// Obstacles in the base frame, structure of arrays over all capacity slots;
  /// empty slots carry zero weight (in_use = 0).
  SlotArray ox, oy, oz;  ///< a point of the obstacle [m]
  SlotArray ux, uy, uz;  ///< unit direction for a line, 0 for a point
  SlotArray in_use;      ///< 1 live, 0 empty
  /// Every obstacle term over every slot, so that a call costs the same for
  /// every input: true unless the call may stop early (early_exit_qdot > 0).
  /// A call that may stop early costs what its input asks for anyway; there
  /// the obstacle terms visit only the live slots and skip a POI that no
  /// obstacle reaches (obstacleMoments, evaluatePoi, addObstacleHessian):
  /// what they skip adds exact zeros, so the iterates are the same.
  bool fixed_work = true;
  /// The slots the obstacle terms visit, [0, visited_slots): every slot with
  /// fixed_work, else the live ones (prepare sets both).
  int visited_slots = kSlots;

  /// Per-call constants derived from Params.
  Mat6<Scalar> L1t;                  ///< W1 = L1 L1^T, upper factor L1^T
  Mat3<Scalar> Lobs_t;               ///< W_obs = L L^T, upper factor L^T
  Mat3<Scalar> Lobs_tK;              ///< L^T K_obs
  Mat3<Scalar> Q_obs;                ///< K_obs^T W_obs K_obs
  bool q_obs_isotropic = true;       ///< Q_obs is a multiple of the identity
  bool w1_diagonal = true;           ///< W1 is diagonal
  bool k_trp_diagonal = true;        ///< K_trp is diagonal
  bool wobs_diagonal = true;         ///< W_obs is diagonal
  MatJ W3_K_mpb;                     ///< W3 K_mpb
  bool joint_terms_diagonal = true;  ///< W3 and K_mpb are diagonal
  Joints w3_diagonal;                ///< diag(W3), contiguous (W3's own is strided)
  Joints k_mpb_diagonal;             ///< diag(K_mpb), contiguous
  Joints q_lo;                       ///< lower position limits [rad]
  Joints q_hi;                       ///< upper position limits [rad]

  /// The step's system A qdot = b (lower triangle of A is used).
  MatJ A;
  Joints b;
  FixedCholesky<Scalar, kDof> chol;
  Joints lim_w;       ///< joint-limit weights
  Joints lim_v;       ///< joint-limit target velocities [rad/s]
  Joints qdot;        ///< the step's joint velocity [rad/s]
  Joints qdot_mpb;    ///< K_mpb (q_mpb - q) [rad/s]
  Vec6<Scalar> xdot;  ///< desired object twist of the step
  /// x~(T_goal, T_obj(q)) at localSystem's q (LocalOptim's transport term:
  /// its Hessian reads it instead of evaluating the log map again).
  Vec6<Scalar> pose_error;
#if !defined(COOP_PLANNER_COMPACT)
  /// Where the work need not be fixed (not in the flash-constrained builds):
  /// x~(trial_goal, b_T_obj) as potential() last evaluated it, valid while
  /// trial_pose_current (evaluatePose clears it where it moves the
  /// kinematics). localSystem at the line search's accepted trial, which is
  /// often the last one evaluated, reads it instead of the log map.
  Vec6<Scalar> trial_pose_error;
  Transform<Scalar> trial_goal{};
  bool trial_pose_current = false;
#endif

  /// GroupOptim only.
  Eigen::Matrix<Scalar, kDof, 6> Y;  ///< L^-1 J_obj^T (Gamma = L L^T)
  FixedCholesky<Scalar, 6> chol6;
  Vec6<Scalar> sigma_vector;  ///< inverse-iteration vector for sigma_min(J_obj)
};

}  // namespace coop
