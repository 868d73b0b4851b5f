#pragma once
// Joint-space PD law, Eq. (15): tau = K_P (q_d - q) + K_D (qdot_d - qdot).
// Gravity (and Coriolis) compensation is left to the robot, as Franka's
// controller adds it itself. The torque is validated like any outgoing
// command: finite, and saturated to the model's torque limits.

#include <array>

#include "coop/kinematics/forward_kinematics.hpp"
#include "coop/kinematics/status.hpp"

namespace coop {

template <typename Scalar, typename Model = PandaModel>
struct JointPdGains {
  JointVector<Scalar, Model> kp;  ///< stiffness [Nm/rad]
  JointVector<Scalar, Model> kd;  ///< damping [Nm s/rad]
};

/// Franka's joint impedance example gains: k = 600 x4, 250, 150, 50; d = 50 x4, 30, 25, 15.
template <typename Scalar>
JointPdGains<Scalar, PandaModel> frankaExampleGains() {
  JointPdGains<Scalar, PandaModel> g;
  g.kp << 600, 600, 600, 600, 250, 150, 50;
  g.kd << 50, 50, 50, 50, 30, 25, 15;
  return g;
}

/// Computes tau; returns kNonFinite (tau untouched) for a non-finite input.
/// `saturated` tells whether a torque limit clipped the result.
template <typename Scalar, typename Model>
Status jointPdTorque(const JointPdGains<Scalar, Model>& gains,
                     const JointVector<Scalar, Model>& q_d,
                     const JointVector<Scalar, Model>& qdot_d, const JointVector<Scalar, Model>& q,
                     const JointVector<Scalar, Model>& qdot, JointVector<Scalar, Model>& tau,
                     bool& saturated) {
  if (!q_d.allFinite() || !qdot_d.allFinite() || !q.allFinite() || !qdot.allFinite() ||
      !gains.kp.allFinite() || !gains.kd.allFinite()) {
    return Status::kNonFinite;
  }
  const JointVector<Scalar, Model> raw =
      gains.kp.cwiseProduct(q_d - q) + gains.kd.cwiseProduct(qdot_d - qdot);
  saturated = false;
  for (int i = 0; i < Model::kDof; ++i) {
    const Scalar limit = Scalar(Model::kTauMax[static_cast<std::size_t>(i)]);
    tau(i) = std::min(std::max(raw(i), -limit), limit);
    saturated = saturated || tau(i) != raw(i);
  }
  return Status::kOk;
}

}  // namespace coop
