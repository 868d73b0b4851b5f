#pragma once
// SO(3) exponential and logarithm (axis * angle), and quaternion conversion.
// Both maps are robust near angle 0 (series) and near pi (the logarithm reads
// the axis from the symmetric part of R, where sin(angle) carries no axis).

#include <cmath>

#include "coop/kinematics/atan2.hpp"
#include "coop/kinematics/sincos.hpp"
#include "coop/kinematics/types.hpp"

namespace coop {

/// The skew-symmetric matrix [w]x with [w]x v = w x v.
template <typename Scalar>
Mat3<Scalar> skew(const Vec3<Scalar>& w) {
  Mat3<Scalar> m;
  m << Scalar(0), -w.z(), w.y(), w.z(), Scalar(0), -w.x(), -w.y(), w.x(), Scalar(0);
  return m;
}

/// exp: rotation vector w (axis * angle, [rad]) -> rotation matrix (Rodrigues).
template <typename Scalar>
Mat3<Scalar> expSO3(const Vec3<Scalar>& w) {
  const Scalar theta2 = w.squaredNorm();
  const Scalar theta = std::sqrt(theta2);
  Scalar a;  // sin(theta) / theta
  Scalar b;  // (1 - cos(theta)) / theta^2
  // Below this angle the series is exact to the scalar's precision.
  const Scalar small = std::is_same<Scalar, float>::value ? Scalar(1e-3) : Scalar(1e-5);
  if (theta < small) {
    a = Scalar(1) - theta2 / Scalar(6);
    b = Scalar(0.5) - theta2 / Scalar(24);
  } else {
    a = std::sin(theta) / theta;
    b = (Scalar(1) - std::cos(theta)) / theta2;
  }
  const Mat3<Scalar> k = skew(w);
  return Mat3<Scalar>::Identity() + a * k + b * (k * k);
}

/// log: rotation matrix -> rotation vector (axis * angle) with angle in [0, pi].
/// At exactly pi the axis sign is arbitrary (both are valid logarithms).
/// Below pi/2 (every pose error of the planner) the same instructions run for
/// every R: atan2FixedCost instead of the C library's atan2 (whose path, and
/// instruction count, depends on the ratio), and the small-angle series is
/// selected by an exact 0/1 product instead of a branch.
template <typename Scalar>
Vec3<Scalar> logSO3(const Mat3<Scalar>& R) {
  // v = sin(theta) * axis, c = cos(theta); atan2 keeps theta accurate everywhere.
  const Vec3<Scalar> v(Scalar(0.5) * (R(2, 1) - R(1, 2)), Scalar(0.5) * (R(0, 2) - R(2, 0)),
                       Scalar(0.5) * (R(1, 0) - R(0, 1)));
  const Scalar s = v.norm();
  const Scalar c = Scalar(0.5) * (R.trace() - Scalar(1));
  const Scalar theta = atan2FixedCost(s, c);
  if (c > Scalar(0)) {
    // theta < pi/2: theta / sin(theta) is well conditioned; series near 0.
    const Scalar small = std::is_same<Scalar, float>::value ? Scalar(1e-3) : Scalar(1e-5);
    const Scalar series = Scalar(s < small ? 1 : 0);
    // theta / s is evaluated at s = 1 where the series is used (s may be 0).
    const Scalar s_eval = (Scalar(1) - series) * s + series;
    const Scalar scale =
        series * (Scalar(1) + s * s / Scalar(6)) + (Scalar(1) - series) * (theta / s_eval);
    return scale * v;
  }
  // theta >= pi/2: axis a from a a^T = (sym(R) - c I) / (1 - c), largest diagonal.
  const Mat3<Scalar> B =
      (Scalar(0.5) * (R + R.transpose()) - c * Mat3<Scalar>::Identity()) / (Scalar(1) - c);
  int k = 0;
  B.diagonal().maxCoeff(&k);
  Vec3<Scalar> axis = B.col(k) / std::sqrt(std::max(B(k, k), Scalar(0)));
  axis.normalize();
  if (axis.dot(v) < Scalar(0)) axis = -axis;
  return theta * axis;
}

/// The inverse right Jacobian of SO(3) at w = log(E): log(E exp([d]x)) =
/// w + Jr^-1(w) d + O(|d|^2),
///   Jr^-1(w) = I + 1/2 [w]x + (1/theta^2 - (1 + cos theta) / (2 theta sin theta)) [w]x^2,
/// the coefficient by its series near theta = 0 (1/12 + theta^2 / 720). It is
/// singular at theta = pi (as the logarithm's derivative is).
template <typename Scalar>
Mat3<Scalar> rightJacobianInverseSO3(const Vec3<Scalar>& w) {
  const Scalar theta2 = w.squaredNorm();
  const Scalar theta = std::sqrt(theta2);
  const Scalar small = std::is_same<Scalar, float>::value ? Scalar(2e-2) : Scalar(1e-3);
  // As in logSO3: sinCos (fixed cost) and the series chosen by an exact 0/1
  // product; the closed form is evaluated at theta = 1 where it is not used.
  const Scalar series = Scalar(theta < small ? 1 : 0);
  const Scalar t = (Scalar(1) - series) * theta + series;
  const Scalar t2 = (Scalar(1) - series) * theta2 + series;
  Scalar sin_t;
  Scalar cos_t;
  sinCos(t, sin_t, cos_t);
  const Scalar closed = Scalar(1) / t2 - (Scalar(1) + cos_t) / (Scalar(2) * t * sin_t);
  const Scalar c =
      series * (Scalar(1) / Scalar(12) + theta2 / Scalar(720)) + (Scalar(1) - series) * closed;
  const Mat3<Scalar> k = skew(w);
  return Mat3<Scalar>::Identity() + Scalar(0.5) * k + c * (k * k);
}

/// Unit quaternion of a rotation matrix, sign chosen with w >= 0.
template <typename Scalar>
Quat<Scalar> quaternionFromRotation(const Mat3<Scalar>& R) {
  Quat<Scalar> q(R);
  q.normalize();
  if (q.w() < Scalar(0)) q.coeffs() = -q.coeffs();
  return q;
}

/// Rotation matrix of a quaternion (normalised first).
template <typename Scalar>
Mat3<Scalar> rotationFromQuaternion(const Quat<Scalar>& q) {
  return q.normalized().toRotationMatrix();
}

}  // namespace coop
