#pragma once
// Input checks of the planner. Every entry point validates its inputs before
// touching its outputs, so a bad input leaves the output as it was.

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "coop/kinematics/status.hpp"
#include "coop/planner/cholesky.hpp"
#include "coop/planner/gain_matrices.hpp"
#include "coop/planner/obstacles.hpp"
#include "coop/planner/params.hpp"
#include "coop/planner/robot_setup.hpp"

namespace coop {

/// Tolerance for orthonormality of rotation matrices given to the planner.
template <typename Scalar>
constexpr Scalar rotationTolerance() {
  return std::is_same<Scalar, float>::value ? Scalar(1e-4) : Scalar(1e-8);
}

template <typename Scalar>
bool isRotation(const Mat3<Scalar>& R) {
  if (!R.allFinite()) return false;
  const Scalar err = (R.transpose() * R - Mat3<Scalar>::Identity()).cwiseAbs().maxCoeff();
  return err <= rotationTolerance<Scalar>() && R.determinant() > Scalar(0);
}

template <typename Scalar>
Status validateTransform(const Transform<Scalar>& T) {
  if (!T.isFinite()) return Status::kNonFinite;
  return isRotation(T.R) ? Status::kOk : Status::kInvalidArgument;
}

/// Symmetric (to rounding) and positive definite: the Cholesky factor of the
/// lower triangle exists (checkedCholesky), with pivots no more than 1e6
/// apart. `diagonal`: isDiagonal(W), known already.
template <typename Scalar, int N>
bool isSymmetricPositiveDefinite(const Eigen::Matrix<Scalar, N, N>& W, bool diagonal) {
  if (!W.allFinite()) return false;
  if (diagonal) {  // the factor's diagonal is the square root of W's
    const Eigen::Matrix<Scalar, N, 1> w = W.diagonal();
    return w.minCoeff() > Scalar(0) &&
           std::sqrt(w.maxCoeff()) / std::sqrt(w.minCoeff()) < Scalar(1e6);
  }
  const Scalar scale = W.cwiseAbs().maxCoeff();
  if ((W - W.transpose()).cwiseAbs().maxCoeff() > Scalar(1e-6) * scale) return false;
  Eigen::Matrix<Scalar, N, N> L = Eigen::Matrix<Scalar, N, N>::Zero();
  if (!checkedCholesky(W, Scalar(0), L)) return false;
  // Reject weights that are PD only by a rounding error.
  const Eigen::Matrix<Scalar, N, 1> d = L.diagonal();
  return d.minCoeff() > Scalar(0) && d.maxCoeff() / d.minCoeff() < Scalar(1e6);
}

template <typename Scalar, int N>
bool isSymmetricPositiveDefinite(const Eigen::Matrix<Scalar, N, N>& W) {
  return W.allFinite() && isSymmetricPositiveDefinite(W, isDiagonal(W));
}

/// The fast solver minimises a potential whose gradient is b of Eq. (10). It
/// exists for the smooth law (the paper's law has no continuous gradient) when
/// W1 K_trp is symmetric with no position/rotation coupling and a scalar
/// rotation block, W_obs K_obs is a multiple of the identity and W3 K_mpb is
/// symmetric: true for the paper's scalar gains. Also 1 <= fast_iterations <= cap.
/// `shape`: gainShape(p), known already.
template <typename Scalar, typename Model>
bool fastSolverApplies(const Params<Scalar, Model>& p, const GainShape& shape) {
  if (p.obstacle_law != ObstacleLaw::kSmooth) return false;
  if (p.fast_iterations < 1 || p.fast_iterations > kMaxFastIterations) return false;
  const auto close = [](auto a, auto b) {
    const Scalar scale = std::max(Scalar(1), b.cwiseAbs().maxCoeff());
    return (a - b).cwiseAbs().maxCoeff() <= Scalar(1e-5) * scale;
  };
  const bool c1_known_diagonal = shape.W1 && shape.K_trp;
  const Mat6<Scalar> C1 = gainProduct(p.W1, p.K_trp, c1_known_diagonal);
  Mat6<Scalar> C1_expected = Mat6<Scalar>::Zero();
  C1_expected.template topLeftCorner<3, 3>() = C1.template topLeftCorner<3, 3>();
  C1_expected.template bottomRightCorner<3, 3>() =
      (C1.template bottomRightCorner<3, 3>().trace() / Scalar(3)) * Mat3<Scalar>::Identity();
  // Transposes as expressions, not copies: on the M7 every 6x6 or 7x7
  // temporary here is a stack slot of its own under localOptim's frame.
  if (!close(C1, C1_expected) || !close(C1, C1.transpose())) return false;
  if (!isSymmetricPositiveDefinite(C1, c1_known_diagonal || isDiagonal(C1))) return false;
  const Mat3<Scalar> Co = p.W_obs * p.K_obs;
  if (!close(Co, Mat3<Scalar>((Co.trace() / Scalar(3)) * Mat3<Scalar>::Identity()))) return false;
  if (!(Co.trace() > Scalar(0))) return false;
  const bool c3_known_diagonal = shape.W3 && shape.K_mpb;
  const Eigen::Matrix<Scalar, Model::kDof, Model::kDof> C3 =
      gainProduct(p.W3, p.K_mpb, c3_known_diagonal);
  return close(C3, C3.transpose()) &&
         isSymmetricPositiveDefinite(C3, c3_known_diagonal || isDiagonal(C3));
}

template <typename Scalar, typename Model>
bool fastSolverApplies(const Params<Scalar, Model>& p) {
  return fastSolverApplies(p, gainShape(p));
}

/// The checks of Params; `shape` := gainShape(p) where the entries are finite.
template <typename Scalar, typename Model>
Status validateParams(const Params<Scalar, Model>& p, GainShape& shape) {
  const bool finite = p.K_trp.allFinite() && p.W1.allFinite() && p.K_obs.allFinite() &&
                      p.W_obs.allFinite() && std::isfinite(p.r_obs) && p.K_mpb.allFinite() &&
                      p.W3.allFinite() && std::isfinite(p.T_itr) && std::isfinite(p.dt_itr) &&
                      p.q_mpb.allFinite() && std::isfinite(p.obstacle_band) &&
                      std::isfinite(p.limit_margin) && std::isfinite(p.K_lim) &&
                      std::isfinite(p.W_lim) && std::isfinite(p.damping_sigma) &&
                      std::isfinite(p.q_tolerance) && std::isfinite(p.early_exit_qdot);
  if (!finite) return Status::kNonFinite;
  shape = gainShape(p);
  if (!isSymmetricPositiveDefinite(p.W1, shape.W1) ||
      !isSymmetricPositiveDefinite(p.W_obs, shape.W_obs) ||
      !isSymmetricPositiveDefinite(p.W3, shape.W3)) {
    return Status::kNotPositiveDefinite;
  }
  if (!(p.dt_itr > Scalar(0)) || !(p.T_itr >= p.dt_itr) ||
      !(p.T_itr / p.dt_itr < Scalar(kMaxPlannerSteps)) || !(p.r_obs > Scalar(0)) ||
      !(p.obstacle_band > Scalar(0)) || !(p.limit_margin > Scalar(0)) || p.K_lim < Scalar(0) ||
      p.W_lim < Scalar(0) || !(p.damping_sigma > Scalar(0)) || p.q_tolerance < Scalar(0) ||
      p.early_exit_qdot < Scalar(0) || !std::isfinite(p.self_motion_rate) ||
      p.self_motion_rate < Scalar(0) || !std::isfinite(p.reference_period) ||
      !(p.reference_period > Scalar(0))) {
    return Status::kInvalidArgument;
  }
  if (p.obstacle_law != ObstacleLaw::kPaper && p.obstacle_law != ObstacleLaw::kSmooth) {
    return Status::kInvalidArgument;
  }
  if (p.solver != Solver::kEuler && p.solver != Solver::kFast) return Status::kInvalidArgument;
  if (p.solver == Solver::kFast && !fastSolverApplies(p, shape)) return Status::kInvalidArgument;
  for (int i = 0; i < Model::kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (p.q_mpb(i) < Scalar(Model::kQMin[k]) || p.q_mpb(i) > Scalar(Model::kQMax[k])) {
      return Status::kOutOfRange;
    }
  }
  return Status::kOk;
}

template <typename Scalar, typename Model>
Status validateParams(const Params<Scalar, Model>& p) {
  GainShape shape;
  return validateParams(p, shape);
}

/// Finite and inside the position limits widened by `tolerance` [rad].
template <typename Scalar, typename Model>
Status validateJoints(const JointVector<Scalar, Model>& q, Scalar tolerance) {
  if (!q.allFinite()) return Status::kNonFinite;
  for (int i = 0; i < Model::kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (q(i) < Scalar(Model::kQMin[k]) - tolerance || q(i) > Scalar(Model::kQMax[k]) + tolerance) {
      return Status::kOutOfRange;
    }
  }
  return Status::kOk;
}

template <typename Scalar, std::size_t kCapacity>
Status validateObstacles(const ObstacleSet<Scalar, kCapacity>& set) {
  if (set.size > kCapacity) return Status::kCapacityExceeded;
  for (std::size_t i = 0; i < set.size; ++i) {
    const Obstacle<Scalar>& o = set.items[i];
    if (!o.p.allFinite() || !o.dir.allFinite()) return Status::kNonFinite;
    if (!o.isValid()) return Status::kInvalidArgument;
  }
  return Status::kOk;
}

template <typename Scalar>
Status validateSetup(const RobotSetup<Scalar>& robot) {
  const Status s = validateTransform(robot.w_T_b);
  if (s != Status::kOk) return s;
  return validateTransform(robot.ee_T_obj);
}

/// The first non-ok status of a list, or kOk.
inline Status firstError(std::initializer_list<Status> statuses) {
  for (const Status s : statuses) {
    if (s != Status::kOk) return s;
  }
  return Status::kOk;
}

/// The input checks of a planner call (localOptim, groupOptim): the
/// parameters, the robot's set-up, q_now within the limits (to the
/// tolerance), the target pose and the obstacles.
/// `shape`: gainShape(params), for the solver, where the parameters are valid.
template <typename Scalar, typename Model, std::size_t kCapacity>
Status validatePlannerCall(const RobotSetup<Scalar>& robot, const Params<Scalar, Model>& params,
                           const JointVector<Scalar, Model>& q_now, const Transform<Scalar>& target,
                           const ObstacleSet<Scalar, kCapacity>& obstacles, GainShape& shape) {
  return firstError({validateParams(params, shape), validateSetup(robot),
                     validateJoints<Scalar, Model>(q_now, params.q_tolerance),
                     validateTransform(target), validateObstacles(obstacles)});
}

}  // namespace coop
