#pragma once
// Fixed-size Eigen aliases used throughout coop. Nothing here allocates.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace coop {

template <typename Scalar>
using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
template <typename Scalar>
using Vec4 = Eigen::Matrix<Scalar, 4, 1>;
template <typename Scalar>
using Vec6 = Eigen::Matrix<Scalar, 6, 1>;
template <typename Scalar>
using Mat3 = Eigen::Matrix<Scalar, 3, 3>;
template <typename Scalar>
using Mat4 = Eigen::Matrix<Scalar, 4, 4>;
template <typename Scalar>
using Mat6 = Eigen::Matrix<Scalar, 6, 6>;
template <typename Scalar>
using Quat = Eigen::Quaternion<Scalar>;

/// True when every coefficient of a fixed-size expression is finite.
template <typename Derived>
bool allFinite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}

}  // namespace coop
