#pragma once
// The 6-D pose error of DESIGN.md: x~(T_d, T) = [p_d - p ; log(R_d R^T)].
// Linear part first [m], angular part second [rad], both in the frame the
// poses are expressed in.

#include "coop/kinematics/so3.hpp"
#include "coop/kinematics/transform.hpp"

namespace coop {

template <typename Scalar>
Vec6<Scalar> poseError(const Transform<Scalar>& desired, const Transform<Scalar>& actual) {
  Vec6<Scalar> e;
  e.template head<3>() = desired.p - actual.p;
  const Mat3<Scalar> rel = desired.R * actual.R.transpose();
  e.template tail<3>() = logSO3(rel);
  return e;
}

}  // namespace coop
