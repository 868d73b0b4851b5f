#pragma once
// How points move along one joint-space direction dq: the first and second
// derivatives of a point's position along the straight joint path q + s dq
// at s = 0, and the first derivative of its frame's angular velocity, from
// the joint axes alone (the identities of jacobian_derivative.hpp contracted
// with dq twice):
//   v = J_v dq,   a = sum_{i,k} dq_i dq_k d(J_v)_k / d q_i,
//   w = J_w dq,   alpha = sum_{i,k} dq_i dq_k d(J_w)_k / d q_i,
// so that y_v . a + y_w . alpha = dq^T C dq for contractedJacobianDerivative's
// C(y). That is what a curvature along one direction needs, in O(kDof)
// instead of C's O(kDof^2) per point (the fast GroupOptim's step along its
// constraint curve).
//
// With Omega_b = sum_{i<b} dq_i z_i, the rate of joint b's axis and origin
// are zd_b = Omega_b x z_b and od_b = sum_{i<b} dq_i z_i x (o_b - o_i), and
// for a point p moved by joints b < L
//   a = sum_{b<L} dq_b [zd_b x (p - o_b) + z_b x (v - od_b)],
//   alpha = sum_{b<L} dq_b zd_b.
// Only p depends on the point, so one sweep over the joints keeps prefix
// sums over b < L and every point takes three cross products:
//   v = w_L x p - V_L,   a = A_L x p - B_L + w_L x v,
//   w_L = sum dq_b z_b,  V_L = sum dq_b z_b x o_b,
//   A_L = sum dq_b zd_b, B_L = sum dq_b (zd_b x o_b + z_b x od_b).

#include <array>
#include <cstddef>

#include "coop/kinematics/jacobian.hpp"

namespace coop {

/// The prefix sums of one direction dq, index L - 1 for the joints b < L.
template <typename Scalar, typename Model = PandaModel>
struct DirectionalMotion {
  static constexpr std::size_t kJoints = static_cast<std::size_t>(Model::kDof);
  std::array<Vec3<Scalar>, kJoints> w{};      ///< sum dq_b z_b: the angular velocity w
  std::array<Vec3<Scalar>, kJoints> alpha{};  ///< sum dq_b zd_b: its rate alpha
  std::array<Vec3<Scalar>, kJoints> V{};      ///< sum dq_b z_b x o_b
  std::array<Vec3<Scalar>, kJoints> B{};      ///< sum dq_b (zd_b x o_b + z_b x od_b)
};

/// The sums of direction dq at the kinematics in data.
/// Precondition: forwardKinematics(data, q).
template <typename Scalar, typename Model>
void directionalMotion(const KinematicsData<Scalar, Model>& data,
                       const JointVector<Scalar, Model>& dq, DirectionalMotion<Scalar, Model>& m) {
  Vec3<Scalar> omega = Vec3<Scalar>::Zero();  // sum_{i<b} dq_i z_i
  Vec3<Scalar> s = Vec3<Scalar>::Zero();      // sum_{i<b} dq_i z_i x o_i
  Vec3<Scalar> alpha = Vec3<Scalar>::Zero();
  Vec3<Scalar> B = Vec3<Scalar>::Zero();
  for (int b = 0; b < Model::kDof; ++b) {
    const auto n = static_cast<std::size_t>(b);
    const Transform<Scalar>& f = data.frames[n + 1];
    const Vec3<Scalar> z = f.R.col(2);
    const Vec3<Scalar>& o = f.p;
    const Scalar rate = dq(b);
    const Vec3<Scalar> zd = omega.cross(z);
    const Vec3<Scalar> od = omega.cross(o) - s;  // sum_{i<b} dq_i z_i x (o - o_i)
    const Vec3<Scalar> z_x_o = z.cross(o);
    alpha += rate * zd;
    B += rate * (zd.cross(o) + z.cross(od));
    omega += rate * z;
    s += rate * z_x_o;
    m.w[n] = omega;
    m.alpha[n] = alpha;
    m.V[n] = s;
    m.B[n] = B;
  }
}

/// First and second derivative of a point's position along dq.
template <typename Scalar>
struct PointMotion {
  Vec3<Scalar> v;  ///< J_v dq
  Vec3<Scalar> a;  ///< sum dq_i dq_k dJ_v,k / dq_i
};

/// The motion of base-frame point p moved by joints 1..last_joint.
/// Precondition: 1 <= last_joint <= kDof.
template <typename Scalar, typename Model>
PointMotion<Scalar> pointMotion(const DirectionalMotion<Scalar, Model>& m, int last_joint,
                                const Vec3<Scalar>& p) {
  const auto n = static_cast<std::size_t>(last_joint - 1);
  PointMotion<Scalar> out;
  out.v = m.w[n].cross(p) - m.V[n];
  out.a = m.alpha[n].cross(p) - m.B[n] + m.w[n].cross(out.v);
  return out;
}

}  // namespace coop
