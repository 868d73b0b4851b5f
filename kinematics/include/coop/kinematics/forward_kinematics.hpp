#pragma once
// Forward kinematics of a DH model: all frames 1..kDof, the flange and the TCP
// in one pass, with sin/cos of each joint evaluated once (branch-free sinCos).

#include <array>
#include <cmath>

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

/// Computes data.frames, data.flange and data.tcp for joint positions q [rad].
/// Precondition: q finite (not checked here; the planner validates its inputs).
template <typename Scalar, typename Model>
void forwardKinematics(KinematicsData<Scalar, Model>& data, const JointVector<Scalar, Model>& q) {
  data.frames[0] = Transform<Scalar>::identity();
  for (int i = 0; i < Model::kDof; ++i) {
    const DhRow& dh = Model::kDh[static_cast<std::size_t>(i)];
    Scalar st;
    Scalar ct;
    sinCos(q(i), st, ct);
    const Scalar ca = Scalar(dh.cos_alpha);
    const Scalar sa = Scalar(dh.sin_alpha);
    const Scalar d = Scalar(dh.d);
    // Local transform RotX(alpha) TransX(a) RotZ(theta) TransZ(d).
    Mat3<Scalar> r;
    r << ct, -st, Scalar(0), st * ca, ct * ca, -sa, st * sa, ct * sa, ca;
    const Vec3<Scalar> t(Scalar(dh.a), -sa * d, ca * d);
    const Transform<Scalar>& prev = data.frames[static_cast<std::size_t>(i)];
    Transform<Scalar>& next = data.frames[static_cast<std::size_t>(i + 1)];
    next.R.noalias() = prev.R * r;
    next.p.noalias() = prev.R * t;
    next.p += prev.p;
  }
  const Transform<Scalar>& last = data.frames[static_cast<std::size_t>(Model::kDof)];
  data.flange.R = last.R;
  data.flange.p = last.p + Scalar(Model::kFlangeOffset) * last.R.col(2);
  data.tcp = last * lastFrameToTcp<Scalar, Model>();
}

}  // namespace coop
