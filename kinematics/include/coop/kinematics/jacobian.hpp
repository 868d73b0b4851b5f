#pragma once
// Geometric Jacobians of points rigidly attached to a DH frame, in the base.
// Column i (joint i, 1-based) = [z_i x (p - o_i); z_i] for joints up to the
// point's frame, zero for joints after it.

#include "coop/kinematics/forward_kinematics.hpp"

namespace coop {

template <typename Scalar, typename Model = PandaModel>
using Jacobian = Eigen::Matrix<Scalar, 6, Model::kDof>;  // 6 x kDof: linear; angular
template <typename Scalar, typename Model = PandaModel>
using LinearJacobian = Eigen::Matrix<Scalar, 3, Model::kDof>;  // 3 x kDof

namespace detail {
/// Rows 0-2 of out's column col = z x (p - o), for frame f's axis z and
/// origin o, in scalars, in Eigen's cross product's order (the same bits):
/// in the images Eigen's result was a temporary copied into the column.
template <typename Scalar, typename Out>
[[gnu::always_inline]] inline void axisCrossOffset(const Transform<Scalar>& f,
                                                   const Vec3<Scalar>& p, Out& out, int col) {
  const Scalar dx = p(0) - f.p(0);
  const Scalar dy = p(1) - f.p(1);
  const Scalar dz = p(2) - f.p(2);
  out(0, col) = f.R(1, 2) * dz - f.R(2, 2) * dy;
  out(1, col) = f.R(2, 2) * dx - f.R(0, 2) * dz;
  out(2, col) = f.R(0, 2) * dy - f.R(1, 2) * dx;
}
}  // namespace detail

/// 6 x kDof Jacobian of base-frame point p moved by joints 1..last_joint.
/// Precondition: forwardKinematics(data, q) was called; 1 <= last_joint <= kDof.
template <typename Scalar, typename Model>
void pointJacobian(const KinematicsData<Scalar, Model>& data, int last_joint, const Vec3<Scalar>& p,
                   Jacobian<Scalar, Model>& J) {
  for (int i = 0; i < Model::kDof; ++i) {
    if (i < last_joint) {
      const Transform<Scalar>& f = data.frames[static_cast<std::size_t>(i + 1)];
      const Vec3<Scalar> z = f.R.col(2);
      J.template block<3, 1>(0, i) = z.cross(p - f.p);
      J.template block<3, 1>(3, i) = z;
    } else {
      J.col(i).setZero();
    }
  }
}

/// The first three rows of pointJacobian (J_v of DESIGN.md), 3 x kDof.
template <typename Scalar, typename Model>
void pointLinearJacobian(const KinematicsData<Scalar, Model>& data, int last_joint,
                         const Vec3<Scalar>& p, LinearJacobian<Scalar, Model>& Jv) {
  for (int i = 0; i < Model::kDof; ++i) {
    if (i < last_joint) {
      detail::axisCrossOffset(data.frames[static_cast<std::size_t>(i + 1)], p, Jv, i);
    } else {
      Jv.col(i).setZero();
    }
  }
}

/// Pose of a frame rigidly attached to the TCP (the grasped object): b_T_obj.
template <typename Scalar, typename Model>
Transform<Scalar> objectPose(const KinematicsData<Scalar, Model>& data,
                             const Transform<Scalar>& ee_T_obj) {
  return data.tcp * ee_T_obj;
}

/// 6 x kDof Jacobian of the object frame's origin (J_obj of DESIGN.md).
template <typename Scalar, typename Model>
void objectJacobian(const KinematicsData<Scalar, Model>& data, const Transform<Scalar>& ee_T_obj,
                    Jacobian<Scalar, Model>& J) {
  pointJacobian(data, Model::kDof, objectPose(data, ee_T_obj).p, J);
}

}  // namespace coop
