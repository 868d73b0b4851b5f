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
/// zeros in a and d cost no arithmetic.
template <typename Scalar, typename Model, std::size_t I>
void forwardJoint(KinematicsData<Scalar, Model>& data,
                  const Eigen::Array<Scalar, Model::kDof, 1>& sin_q,
                  const Eigen::Array<Scalar, Model::kDof, 1>& cos_q) {
  constexpr DhRow kRow = Model::kDh[I];
  const Transform<Scalar>& prev = data.frames[I];
  Transform<Scalar>& next = data.frames[I + 1];
  const Scalar st = sin_q(static_cast<Eigen::Index>(I));
  const Scalar ct = cos_q(static_cast<Eigen::Index>(I));
  const auto R0 = prev.R.col(0);
  Vec3<Scalar> Y;
  Vec3<Scalar> Z;
  if constexpr (kRow.cos_alpha == 1.0 && kRow.sin_alpha == 0.0) {
    Y = prev.R.col(1);
    Z = prev.R.col(2);
  } else if constexpr (kRow.cos_alpha == 0.0 && kRow.sin_alpha == 1.0) {
    Y = prev.R.col(2);
    Z = -prev.R.col(1);
  } else if constexpr (kRow.cos_alpha == 0.0 && kRow.sin_alpha == -1.0) {
    Y = -prev.R.col(2);
    Z = prev.R.col(1);
  } else {
    const Scalar ca = Scalar(kRow.cos_alpha);
    const Scalar sa = Scalar(kRow.sin_alpha);
    Y = ca * prev.R.col(1) + sa * prev.R.col(2);
    Z = ca * prev.R.col(2) - sa * prev.R.col(1);
  }
  // RotZ(theta): (R0 ct + Y st, Y ct - R0 st, Z); TransX(a) then TransZ(d).
  next.R.col(0) = ct * R0 + st * Y;
  next.R.col(1) = ct * Y - st * R0;
  next.R.col(2) = Z;
  next.p = prev.p;
  if constexpr (kRow.a != 0.0) next.p += Scalar(kRow.a) * R0;
  if constexpr (kRow.d != 0.0) next.p += Scalar(kRow.d) * Z;
}

template <typename Scalar, typename Model, std::size_t... I>
void forwardJoints(KinematicsData<Scalar, Model>& data, const JointVector<Scalar, Model>& q,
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
  data.flange.R = last.R;
  data.flange.p = last.p + Scalar(Model::kFlangeOffset) * last.R.col(2);
  // TCP = flange * TransZ(hand offset) * RotZ(hand yaw).
  const Scalar cy = Scalar(Model::kHandYawCos);
  const Scalar sy = Scalar(Model::kHandYawSin);
  data.tcp.R.col(0) = cy * last.R.col(0) + sy * last.R.col(1);
  data.tcp.R.col(1) = cy * last.R.col(1) - sy * last.R.col(0);
  data.tcp.R.col(2) = last.R.col(2);
  data.tcp.p = data.flange.p + Scalar(Model::kHandOffset) * last.R.col(2);
}

}  // namespace coop
