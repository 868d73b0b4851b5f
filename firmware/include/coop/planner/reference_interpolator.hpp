#pragma once
// Turns the planner's reference (updated at the planner rate) into a 1 kHz
// set-point that respects the joint velocity and acceleration limits and the
// position limits, and reaches the reference. Per joint, every tick:
//   v_k = clamp(v_want, v_{k-1} - a dt, v_{k-1} + a dt),
//   v_want = sign(e) min(v_max, v_brake(|e|), |e| / dt),
// where v_brake(e) is the largest speed from which braking at a (in discrete
// steps of a dt) stops within e: dt a n (n + 1) / 2 <= e with v = n a dt.

#include <algorithm>
#include <cmath>

#include "coop/kinematics/forward_kinematics.hpp"
#include "coop/kinematics/status.hpp"

namespace coop {

template <typename Scalar, typename Model = PandaModel>
class ReferenceInterpolator {
 public:
  using Joints = JointVector<Scalar, Model>;

  /// dt: set-point period [s] (0.001 for 1 kHz). The limits used are the
  /// model's, scaled by `limit_scale` (in (0, 1]) to keep a margin.
  explicit ReferenceInterpolator(Scalar dt = Scalar(0.001), Scalar limit_scale = Scalar(0.95))
      : dt_(dt) {
    for (int i = 0; i < Model::kDof; ++i) {
      const auto k = static_cast<std::size_t>(i);
      v_max_(i) = limit_scale * Scalar(Model::kQdotMax[k]);
      a_max_(i) = limit_scale * Scalar(Model::kQddotMax[k]);
      q_lo_(i) = Scalar(Model::kQMin[k]);
      q_hi_(i) = Scalar(Model::kQMax[k]);
    }
    q_.setZero();
    v_.setZero();
    target_.setZero();
  }

  /// Starts at the measured position, at rest. kNonFinite / kOutOfRange on bad q.
  Status reset(const Joints& q_measured) {
    if (!q_measured.allFinite()) return Status::kNonFinite;
    if ((q_measured - q_measured.cwiseMax(q_lo_).cwiseMin(q_hi_)).cwiseAbs().maxCoeff() >
        Scalar(0.01)) {
      return Status::kOutOfRange;
    }
    q_ = q_measured.cwiseMax(q_lo_).cwiseMin(q_hi_);
    v_.setZero();
    target_ = q_;
    return Status::kOk;
  }

  /// A new reference from the planner; rejected (target kept) unless finite
  /// and inside the position limits.
  Status setTarget(const Joints& q_ref) {
    if (!q_ref.allFinite()) return Status::kNonFinite;
    if ((q_ref - q_ref.cwiseMax(q_lo_).cwiseMin(q_hi_)).cwiseAbs().maxCoeff() > Scalar(0)) {
      return Status::kOutOfRange;
    }
    target_ = q_ref;
    return Status::kOk;
  }

  /// Advances one tick and returns the new set-point.
  const Joints& step() {
    for (int i = 0; i < Model::kDof; ++i) {
      const Scalar e = target_(i) - q_(i);
      const Scalar dv = a_max_(i) * dt_;
      const Scalar dist = std::abs(e);
      const Scalar n =
          (std::sqrt(Scalar(1) + Scalar(8) * dist / (dt_ * dv)) - Scalar(1)) / Scalar(2);
      const Scalar want = std::copysign(std::min({v_max_(i), n * dv, dist / dt_}), e);
      const Scalar v = std::min(std::max(want, v_(i) - dv), v_(i) + dv);
      const Scalar next = std::min(std::max(q_(i) + v * dt_, q_lo_(i)), q_hi_(i));
      v_(i) = (next - q_(i)) / dt_;
      q_(i) = next;
    }
    return q_;
  }

  const Joints& position() const { return q_; }  ///< current set-point [rad]
  const Joints& velocity() const { return v_; }  ///< set-point velocity [rad/s]
  const Joints& target() const { return target_; }
  const Joints& velocityLimit() const { return v_max_; }
  const Joints& accelerationLimit() const { return a_max_; }

 private:
  Scalar dt_;
  Joints v_max_;
  Joints a_max_;
  Joints q_lo_;
  Joints q_hi_;
  Joints q_;
  Joints v_;
  Joints target_;
};

}  // namespace coop
