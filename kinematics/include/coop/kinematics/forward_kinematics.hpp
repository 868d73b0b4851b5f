#pragma once
// Forward kinematics of a DH model: all frames 1..kDof, the flange and the TCP
// in one pass, with sin/cos of each joint evaluated once (branch-free sinCos).

#include <array>
#include <cmath>
#include <utility>

#include "coop/kinematics/panda_model.hpp"
#include "coop/kinematics/sincos.hpp"
#include "coop/kinematics/transform.hpp"

namespace coop {

template <typename Scalar, typename Model = PandaModel>
using JointVector = Eigen::Matrix<Scalar, Model::kDof, 1>;

/// Per-call kinematic state (Pinocchio's "Data"): filled by forwardKinematics.
template <typename Scalar, typename Model = PandaModel>
struct KinematicsData {
  static constexpr int kDof = Model::kDof;
  /// b_T_i for i = 0 (the base, identity) .. kDof; frame i carries joint i's axis z.
  std::array<Transform<Scalar>, static_cast<std::size_t>(kDof) + 1> frames{};
  Transform<Scalar> flange{};  ///< b_T_flange
  Transform<Scalar> tcp{};     ///< b_T_ee (Franka Hand TCP)
};

/// The model's constant transform frame kDof -> TCP.
template <typename Scalar, typename Model = PandaModel>
Transform<Scalar> lastFrameToTcp() {
  Transform<Scalar> t;
  t.R = rotZ<Scalar>(Scalar(Model::kHandYaw));
  t.p = Vec3<Scalar>(Scalar(0), Scalar(0), Scalar(Model::kFlangeOffset + Model::kHandOffset));
  return t;
}

namespace detail {

/// Joint I's frame from frame I-1. R RotX(alpha) has columns (R0, Y, Z); the
/// DH constants are compile-time, so the multiples of pi/2 in alpha and the
/// zeros in a and d cost no arithmetic. A row at a time in scalars: Eigen's
/// 3-vector expressions, which the images do not unroll
/// (EIGEN_UNROLLING_LIMIT=0), were a loop and a stack copy per term there
/// (about 4x the instructions of this, measured 2026-12-25); the same
/// operations in the same order, so the same bits.
template <typename Scalar, typename Model, std::size_t I>
void forwardJoint(KinematicsData<Scalar, Model>& data,
                  const Eigen::Array<Scalar, Model::kDof, 1>& sin_q,
                  const Eigen::Array<Scalar, Model::kDof, 1>& cos_q) {
  constexpr DhRow kRow = Model::kDh[I];
  const Transform<Scalar>& prev = data.frames[I];
  Transform<Scalar>& next = data.frames[I + 1];
  const Scalar st = sin_q(static_cast<Eigen::Index>(I));
  const Scalar ct = cos_q(static_cast<Eigen::Index>(I));
#pragma GCC unroll 3
  for (int r = 0; r < 3; ++r) {
    const Scalar r0 = prev.R(r, 0);
    Scalar y;
    Scalar z;
    if constexpr (kRow.cos_alpha == 1.0 && kRow.sin_alpha == 0.0) {
      y = prev.R(r, 1);
      z = prev.R(r, 2);
    } else if constexpr (kRow.cos_alpha == 0.0 && kRow.sin_alpha == 1.0) {
      y = prev.R(r, 2);
      z = -prev.R(r, 1);
    } else if constexpr (kRow.cos_alpha == 0.0 && kRow.sin_alpha == -1.0) {
      y = -prev.R(r, 2);
      z = prev.R(r, 1);
    } else {
      const Scalar ca = Scalar(kRow.cos_alpha);
      const Scalar sa = Scalar(kRow.sin_alpha);
      y = ca * prev.R(r, 1) + sa * prev.R(r, 2);
      z = ca * prev.R(r, 2) - sa * prev.R(r, 1);
    }
    // RotZ(theta): (R0 ct + Y st, Y ct - R0 st, Z); TransX(a) then TransZ(d).
    Scalar p = prev.p(r);
    if constexpr (kRow.a != 0.0) p += Scalar(kRow.a) * r0;
    if constexpr (kRow.d != 0.0) p += Scalar(kRow.d) * z;
    next.R(r, 0) = ct * r0 + st * y;
    next.R(r, 1) = ct * y - st * r0;
    next.R(r, 2) = z;
    next.p(r) = p;
  }
}

/// Forced inline into forwardKinematics, as sinCosArray (see there).
template <typename Scalar, typename Model, std::size_t... I>
[[gnu::always_inline]] inline void forwardJoints(KinematicsData<Scalar, Model>& data,
                                                 const JointVector<Scalar, Model>& q,
                                                 std::index_sequence<I...>) {
  using Array = Eigen::Array<Scalar, Model::kDof, 1>;
  Array sin_q;
  Array cos_q;
  sinCosArray(Array(q.array()), sin_q, cos_q);
  (forwardJoint<Scalar, Model, I>(data, sin_q, cos_q), ...);
}

}  // namespace detail

/// Computes data.frames, data.flange and data.tcp for joint positions q [rad].
/// Precondition: q finite (not checked here; the planner validates its inputs).
template <typename Scalar, typename Model>
void forwardKinematics(KinematicsData<Scalar, Model>& data, const JointVector<Scalar, Model>& q) {
  // In place (a temporary's copy was a memcpy call in the bare-metal images).
  data.frames[0].R.setIdentity();
  data.frames[0].p.setZero();
  detail::forwardJoints(data, q, std::make_index_sequence<static_cast<std::size_t>(Model::kDof)>{});
  const Transform<Scalar>& last = data.frames[static_cast<std::size_t>(Model::kDof)];
  // TCP = flange * TransZ(hand offset) * RotZ(hand yaw); a row at a time, as
  // forwardJoint.
  const Scalar cy = Scalar(Model::kHandYawCos);
  const Scalar sy = Scalar(Model::kHandYawSin);
#pragma GCC unroll 3
  for (int r = 0; r < 3; ++r) {
    const Scalar x = last.R(r, 0);
    const Scalar y = last.R(r, 1);
    const Scalar z = last.R(r, 2);
    const Scalar flange_p = last.p(r) + Scalar(Model::kFlangeOffset) * z;
    data.flange.R(r, 0) = x;
    data.flange.R(r, 1) = y;
    data.flange.R(r, 2) = z;
    data.flange.p(r) = flange_p;
    data.tcp.R(r, 0) = cy * x + sy * y;
    data.tcp.R(r, 1) = cy * y - sy * x;
    data.tcp.R(r, 2) = z;
    data.tcp.p(r) = flange_p + Scalar(Model::kHandOffset) * z;
  }
}

}  // namespace coop
