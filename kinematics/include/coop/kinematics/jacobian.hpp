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
      const Transform<Scalar>& f = data.frames[static_cast<std::size_t>(i + 1)];
      Jv.col(i) = f.R.col(2).cross(p - f.p);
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
