#pragma once
// What a planner call returns besides its status.

#include "coop/kinematics/forward_kinematics.hpp"

namespace coop {

/// Cost of one call integrated over its steps (sum of g * dt_itr, the paper's
/// Fig. 7/8), split by term. GroupOptim has no transport term (trp = 0).
template <typename Scalar>
struct PlanCosts {
  Scalar trp = Scalar(0);  ///< transport
  Scalar obs = Scalar(0);  ///< obstacle avoidance
  Scalar mpb = Scalar(0);  ///< manipulability (joint-space) term
  Scalar lim = Scalar(0);  ///< joint-limit term (beyond the paper)
  Scalar total() const { return trp + obs + mpb + lim; }
};

/// How far a call is from its stationary point when it stops.
template <typename Scalar>
struct Convergence {
  Scalar last_qdot = Scalar(0);  ///< |qdot| of the last step [rad/s]
  int switches = 0;              ///< (POI, obstacle) weights switched on or off between steps
  int steps = 0;                 ///< iterations run
};

template <typename Scalar, typename Model = PandaModel>
struct LocalResult {
  JointVector<Scalar, Model> q_d0 = JointVector<Scalar, Model>::Zero();  ///< local optimum [rad]
  Transform<Scalar> w_T_obj_d0;  ///< its object pose in the world (the proposal)
  PlanCosts<Scalar> cost;
  Convergence<Scalar> convergence;
  bool limit_active = false;  ///< the joint-limit term acted or the final guard clamped
  bool clamped = false;       ///< the last-guard clamp to the position limits engaged
};

template <typename Scalar, typename Model = PandaModel>
struct GroupResult {
  JointVector<Scalar, Model> q_d = JointVector<Scalar, Model>::Zero();  ///< reference [rad]
  Transform<Scalar> w_T_obj;  ///< object pose at q_d in the world
  PlanCosts<Scalar> cost;
  Convergence<Scalar> convergence;
  bool limit_active = false;
  bool clamped = false;
  bool damped = false;  ///< sigma_min(J_obj) fell below damping_sigma in some step
};

}  // namespace coop
