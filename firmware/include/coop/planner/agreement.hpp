#pragma once
// The negotiation result of Algorithm 2, line 5: T_obj_d = mean of all
// proposals T_obj_d0 (positions averaged, rotations by Markley's average).
// The robot node and the hub both call this one function.

#include <cstddef>

#include "coop/kinematics/pose_mean.hpp"

namespace coop {

/// The most robots one team may have (compile-time capacity of every set).
inline constexpr std::size_t kMaxRobots = 8;

/// Equal-weight mean of the proposals; the error statuses of poseMean apply,
/// and `agreed` is untouched on error.
template <typename Scalar, std::size_t kMaxPoses>
Status agreeOnObjectPose(const PoseSet<Scalar, kMaxPoses>& proposals, Transform<Scalar>& agreed) {
  PoseSet<Scalar, kMaxPoses> equal = proposals;
  for (std::size_t i = 0; i < equal.size; ++i) equal.weights[i] = Scalar(1);
  return poseMean(equal, agreed);
}

}  // namespace coop
