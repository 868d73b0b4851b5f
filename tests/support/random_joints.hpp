#pragma once
// Reproducible random joint vectors inside the model's limits.

#include <random>

#include "coop/kinematics/forward_kinematics.hpp"

namespace coop::test {

/// Uniform in [q_min + margin, q_max - margin] per joint.
template <typename Model = PandaModel>
JointVector<double, Model> randomJoints(std::mt19937& rng, double margin = 0.0) {
  JointVector<double, Model> q;
  for (int i = 0; i < Model::kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    std::uniform_real_distribution<double> u(Model::kQMin[k] + margin, Model::kQMax[k] - margin);
    q(i) = u(rng);
  }
  return q;
}

template <typename Model = PandaModel>
JointVector<double, Model> readyPose() {
  JointVector<double, Model> q;
  for (int i = 0; i < Model::kDof; ++i) q(i) = Model::kQReady[static_cast<std::size_t>(i)];
  return q;
}

}  // namespace coop::test
