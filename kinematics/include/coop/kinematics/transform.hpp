#pragma once
// Rigid transforms. Notation (as libfranka writes it): A_T_B is the pose of
// frame B expressed in frame A, so A_T_C = A_T_B * B_T_C and a point
// A_p = A_T_B.act(B_p).

#include <cmath>

#include "coop/kinematics/types.hpp"

namespace coop {

template <typename Scalar>
struct Transform {
  Mat3<Scalar> R = Mat3<Scalar>::Identity();  ///< rotation, 3x3 orthonormal
  Vec3<Scalar> p = Vec3<Scalar>::Zero();      ///< translation [m]

  static Transform identity() { return Transform{}; }

  static Transform fromTranslation(const Vec3<Scalar>& t) {
    Transform out;
    out.p = t;
    return out;
  }

  static Transform fromRotation(const Mat3<Scalar>& rotation) {
    Transform out;
    out.R = rotation;
    return out;
  }

  Transform operator*(const Transform& other) const {
    Transform out;
    out.R.noalias() = R * other.R;
    out.p.noalias() = R * other.p;
    out.p += p;
    return out;
  }

  /// Applies the transform to a point: returns R x + p.
  Vec3<Scalar> act(const Vec3<Scalar>& x) const { return R * x + p; }

  Transform inverse() const {
    Transform out;
    out.R = R.transpose();
    out.p.noalias() = -(out.R * p);
    return out;
  }

  template <typename Other>
  Transform<Other> cast() const {
    Transform<Other> out;
    out.R = R.template cast<Other>();
    out.p = p.template cast<Other>();
    return out;
  }

  bool isFinite() const { return R.allFinite() && p.allFinite(); }
};

/// Rotation about x by angle [rad].
template <typename Scalar>
Mat3<Scalar> rotX(Scalar angle) {
  const Scalar c = std::cos(angle);
  const Scalar s = std::sin(angle);
  Mat3<Scalar> m;
  m << Scalar(1), Scalar(0), Scalar(0), Scalar(0), c, -s, Scalar(0), s, c;
  return m;
}

/// Rotation about z by angle [rad].
template <typename Scalar>
Mat3<Scalar> rotZ(Scalar angle) {
  const Scalar c = std::cos(angle);
  const Scalar s = std::sin(angle);
  Mat3<Scalar> m;
  m << c, -s, Scalar(0), s, c, Scalar(0), Scalar(0), Scalar(0), Scalar(1);
  return m;
}

}  // namespace coop
