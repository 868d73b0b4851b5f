#pragma once
// Rigid transforms. Notation (as libfranka writes it): A_T_B is the pose of
// frame B expressed in frame A, so A_T_C = A_T_B * B_T_C and a point
// A_p = A_T_B.act(B_p).

#include <cmath>

#include "coop/kinematics/sincos.hpp"
#include "coop/kinematics/types.hpp"

namespace coop {

namespace transform_detail {
/// sin and cos of a rotation angle: the C library's, or, where
/// COOP_ROTATION_OWN_SINCOS is defined (the bare-metal images, GCC: libm's
/// sin/cos cost 4 KB of flash there and are needed nowhere else), the C
/// library's for an angle known at compile time (folded by the compiler, as
/// before) and coop's sinCos (sincos.hpp, within about 1 ulp) for any other.
#if defined(COOP_ROTATION_OWN_SINCOS)
#define COOP_ROTATION_INLINE inline __attribute__((always_inline))
#else
#define COOP_ROTATION_INLINE
#endif
template <typename Scalar>
COOP_ROTATION_INLINE void rotationSinCos(Scalar angle, Scalar& s, Scalar& c) {
#if defined(COOP_ROTATION_OWN_SINCOS)
  if (__builtin_constant_p(angle)) {
    c = std::cos(angle);
    s = std::sin(angle);
  } else {
    sinCos(angle, s, c);
  }
#else
  c = std::cos(angle);
  s = std::sin(angle);
#endif
}
}  // namespace transform_detail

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
    compose(*this, other, out);
    return out;
  }

  /// out = a * b in place, for out neither a nor b: no temporary to copy (a
  /// 72-byte memcpy per product in the bare-metal images).
  static void compose(const Transform& a, const Transform& b, Transform& out) {
    out.R.noalias() = a.R * b.R;
    out.p.noalias() = a.R * b.p;
    out.p += a.p;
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
COOP_ROTATION_INLINE Mat3<Scalar> rotX(Scalar angle) {
  Scalar s;
  Scalar c;
  transform_detail::rotationSinCos(angle, s, c);
  Mat3<Scalar> m;
  m << Scalar(1), Scalar(0), Scalar(0), Scalar(0), c, -s, Scalar(0), s, c;
  return m;
}

/// Rotation about z by angle [rad].
template <typename Scalar>
COOP_ROTATION_INLINE Mat3<Scalar> rotZ(Scalar angle) {
  Scalar s;
  Scalar c;
  transform_detail::rotationSinCos(angle, s, c);
  Mat3<Scalar> m;
  m << c, -s, Scalar(0), s, c, Scalar(0), Scalar(0), Scalar(0), Scalar(1);
  return m;
}

}  // namespace coop
