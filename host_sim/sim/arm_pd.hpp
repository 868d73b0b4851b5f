#pragma once
// The joint PD law (15) with each arm's own torque limits. The Panda runs the
// firmware's jointPdTorque itself; it saturates to the Panda's limits
// (kPandaTauMax) whatever the model, so another arm runs the same law here
// with the limits of its ArmTraits.

#include <algorithm>
#include <type_traits>

#include "arm_traits.hpp"
#include "coop/planner/joint_pd.hpp"

namespace coop::sim {

template <typename Model, typename Scalar>
JointPdGains<Scalar, Model> armGains() {
  JointPdGains<Scalar, Model> g;
  for (int i = 0; i < Model::kDof; ++i) {
    g.kp(i) = Scalar(ArmTraits<Model>::kKp[static_cast<std::size_t>(i)]);
    g.kd(i) = Scalar(ArmTraits<Model>::kKd[static_cast<std::size_t>(i)]);
  }
  return g;
}

template <typename Scalar, typename Model>
Status armPdTorque(const JointPdGains<Scalar, Model>& gains, const JointVector<Scalar, Model>& q_d,
                   const JointVector<Scalar, Model>& qdot_d, const JointVector<Scalar, Model>& q,
                   const JointVector<Scalar, Model>& qdot, JointVector<Scalar, Model>& tau,
                   bool& saturated) {
  if constexpr (std::is_same_v<Model, PandaModel>) {
    return jointPdTorque(gains, q_d, qdot_d, q, qdot, tau, saturated);
  } else {
    if (!q_d.allFinite() || !qdot_d.allFinite() || !q.allFinite() || !qdot.allFinite())
      return Status::kNonFinite;
    const JointVector<Scalar, Model> raw =
        gains.kp.cwiseProduct(q_d - q) + gains.kd.cwiseProduct(qdot_d - qdot);
    saturated = false;
    for (int i = 0; i < Model::kDof; ++i) {
      const Scalar limit = Scalar(ArmTraits<Model>::kTauMax[static_cast<std::size_t>(i)]);
      tau(i) = std::min(std::max(raw(i), -limit), limit);
      saturated = saturated || tau(i) != raw(i);
    }
    return Status::kOk;
  }
}

}  // namespace coop::sim
