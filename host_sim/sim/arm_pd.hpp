#pragma once
// Each arm's gains for the firmware's joint PD law (15), jointPdTorque,
// which saturates to the model's own torque limits (Model::kTauMax).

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

}  // namespace coop::sim
