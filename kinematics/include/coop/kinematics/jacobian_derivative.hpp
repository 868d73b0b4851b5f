#pragma once
// Derivatives of the point Jacobians (jacobian.hpp) with respect to q, from
// the joint axes alone. Joint i (0-based column i) turns everything after
// frame i + 1 about z_i through o_i, so for a < b (both < last_joint)
//   d z_b / d q_a = z_a x z_b,   d o_b / d q_a = z_a x (o_b - o_a),
//   d p / d q_a = z_a x (p - o_a),
// and nothing of column b depends on the joints from b on. Column k of J is
// [z_k x (p - o_k); z_k], hence
//   d Jv_k / d q_i = z_a x (z_b x (p - o_b)) = z_a x Jv_b,  a = min(i, k), b = max(i, k)
//   d Jw_k / d q_i = z_i x z_k  for i < k, else 0.
// (The linear part is symmetric in i and k: it is the Hessian of p.)

#include <algorithm>
#include <array>

#include "coop/kinematics/jacobian.hpp"

namespace coop {

template <typename Scalar, typename Model = PandaModel>
using JointMatrix = Eigen::Matrix<Scalar, Model::kDof, Model::kDof>;

/// d J / d q_i (6 x kDof) of pointJacobian(data, last_joint, p, .).
/// Precondition: forwardKinematics(data, q); 0 <= i < kDof; 1 <= last_joint <= kDof.
template <typename Scalar, typename Model>
void pointJacobianDerivative(const KinematicsData<Scalar, Model>& data, int last_joint,
                             const Vec3<Scalar>& p, int i, Jacobian<Scalar, Model>& dJ) {
  dJ.setZero();
  if (i >= last_joint) return;
  const Transform<Scalar>& fi = data.frames[static_cast<std::size_t>(i + 1)];
  const Vec3<Scalar> zi = fi.R.col(2);
  for (int k = 0; k < last_joint; ++k) {
    const int a = std::min(i, k);
    const int b = std::max(i, k);
    const Transform<Scalar>& fa = data.frames[static_cast<std::size_t>(a + 1)];
    const Transform<Scalar>& fb = data.frames[static_cast<std::size_t>(b + 1)];
    const Vec3<Scalar> zb = fb.R.col(2);
    dJ.template block<3, 1>(0, k) = fa.R.col(2).cross(zb.cross(p - fb.p));
    if (i < k)
      dJ.template block<3, 1>(3, k) =
          zi.cross(data.frames[static_cast<std::size_t>(k + 1)].R.col(2));
  }
}

/// The derivative contracted with a 6-vector y = [y_v; y_w]: C(k, i) =
/// y . d J_k / d q_i, i.e. column i of C is (d J / d q_i)^T y, the kDof x kDof
/// matrix d(J^T y)/dq at fixed y. This is what a Hessian needs (the full
/// 6 x kDof x kDof tensor is never formed): O(kDof^2) dot products.
/// Precondition as pointJacobianDerivative.
template <typename Scalar, typename Model>
void contractedJacobianDerivative(const KinematicsData<Scalar, Model>& data, int last_joint,
                                  const Vec3<Scalar>& p, const Vec3<Scalar>& y_v,
                                  const Vec3<Scalar>& y_w, JointMatrix<Scalar, Model>& C) {
  constexpr int kDof = Model::kDof;
  // y_v . (z_a x Jv_b) = (y_v x z_a) . Jv_b;  y_w . (z_i x z_k) = (z_k x y_w) . z_i.
  std::array<Vec3<Scalar>, static_cast<std::size_t>(kDof)> z;
  std::array<Vec3<Scalar>, static_cast<std::size_t>(kDof)> jv;
  std::array<Vec3<Scalar>, static_cast<std::size_t>(kDof)> yz;
  for (int k = 0; k < kDof; ++k) {
    const auto n = static_cast<std::size_t>(k);
    const Transform<Scalar>& f = data.frames[n + 1];
    z[n] = f.R.col(2);
    jv[n] = z[n].cross(p - f.p);
    yz[n] = y_v.cross(z[n]);
  }
  for (int k = 0; k < kDof; ++k) {
    const auto nk = static_cast<std::size_t>(k);
    const Vec3<Scalar> zk_yw = z[nk].cross(y_w);
    for (int i = 0; i <= k; ++i) {
      const auto ni = static_cast<std::size_t>(i);
      const bool moves = k < last_joint;  // i <= k < last_joint
      const Scalar lin = moves ? yz[ni].dot(jv[nk]) : Scalar(0);
      C(k, i) = lin + (moves && i < k ? zk_yw.dot(z[ni]) : Scalar(0));
      if (i < k) C(i, k) = lin;
    }
  }
}

namespace detail {

/// addPointHessian's work, with column k of Jv from column(k, z_k).
template <typename Scalar, typename Model, typename Column>
[[gnu::always_inline]] inline void addPointHessianColumns(const KinematicsData<Scalar, Model>& data,
                                                          int last_joint, const Column& column,
                                                          const Mat3<Scalar>& S,
                                                          const Vec3<Scalar>& y,
                                                          JointMatrix<Scalar, Model>& H) {
  constexpr auto kDof = static_cast<std::size_t>(Model::kDof);
  std::array<Vec3<Scalar>, kDof> jv;
  std::array<Vec3<Scalar>, kDof> w;
  const auto last = static_cast<std::size_t>(last_joint);
  for (std::size_t k = 0; k < last; ++k) {
    const Vec3<Scalar> z = data.frames[k + 1].R.col(2);
    jv[k] = column(k, z);
    const Vec3<Scalar> yz = y.cross(z);
    // w_k = S Jv_k + y x z_k in scalars, each sum in the order of Eigen's
    // product in double (the same bits; the host's float product vectorises
    // in another order: its reference values moved within 2e-7): in the
    // images Eigen's expression was an out-of-line call per joint with the
    // expression built on the stack.
#pragma GCC unroll 3
    for (int r = 0; r < 3; ++r) {
      w[k](r) = (S(r, 0) * jv[k](0) + S(r, 1) * jv[k](1) + S(r, 2) * jv[k](2)) + yz(r);
    }
  }
  for (std::size_t k = 0; k < last; ++k) {
    const auto col_k = static_cast<Eigen::Index>(k);
    for (std::size_t i = 0; i <= k; ++i) {
      const auto col_i = static_cast<Eigen::Index>(i);
      const Scalar h = jv[k].dot(w[i]);
      H(col_k, col_i) += h;
      if (i < k) H(col_i, col_k) += h;
    }
  }
}

}  // namespace detail

/// H += Jv^T S Jv + d(Jv^T y)/dq: the Hessian with respect to q of f(p(q))
/// for the point p moved by joints 1..last_joint (Jv its linear Jacobian,
/// pointLinearJacobian), where f has gradient y and symmetric Hessian S at p.
/// Column k of Jv is z_k x (p - o_k) and (y . d Jv_k / d q_i) = (y x z_i) .
/// Jv_k for i <= k (the header comment), so with w_i = S Jv_i + y x z_i
/// both terms are Jv_k . w_i: one 3-vector per joint and a dot product per
/// entry of the lower triangle, only over the joints that move p (the
/// others' rows and columns are zero and H keeps them). Both triangles are
/// written. Precondition as pointJacobianDerivative.
template <typename Scalar, typename Model>
void addPointHessian(const KinematicsData<Scalar, Model>& data, int last_joint,
                     const Vec3<Scalar>& p, const Mat3<Scalar>& S, const Vec3<Scalar>& y,
                     JointMatrix<Scalar, Model>& H) {
  const auto column = [&](std::size_t k, const Vec3<Scalar>& z) {
    return Vec3<Scalar>(z.cross(p - data.frames[k + 1].p));
  };
  detail::addPointHessianColumns(data, last_joint, column, S, y, H);
}

/// addPointHessian with the point's linear Jacobian Jv already evaluated
/// (pointLinearJacobian(data, last_joint, p, Jv): the same columns, the same
/// bits), where the caller has it.
template <typename Scalar, typename Model>
void addPointHessian(const KinematicsData<Scalar, Model>& data, int last_joint,
                     const LinearJacobian<Scalar, Model>& Jv, const Mat3<Scalar>& S,
                     const Vec3<Scalar>& y, JointMatrix<Scalar, Model>& H) {
  const auto column = [&](std::size_t k, const Vec3<Scalar>&) {
    return Vec3<Scalar>(Jv.col(static_cast<Eigen::Index>(k)));
  };
  detail::addPointHessianColumns(data, last_joint, column, S, y, H);
}

}  // namespace coop
