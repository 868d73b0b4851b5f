#pragma once
// Turns the planner's reference (updated at the planner rate) into a 1 kHz
// set-point that respects the joint velocity and acceleration limits and the
// position limits, and reaches the reference. Per joint, every tick:
//   v_k = clamp(v_want, v_{k-1} - a dt, v_{k-1} + a dt),
//   v_want = sign(e) min(v_max, v_brake(|e|), |e| / dt),
// where v_brake(e) is the largest speed from which braking at a (in discrete
// steps of a dt) stops within e: dt a n (n + 1) / 2 <= e with v = n a dt.
//
// Timed targets (setTarget(q, duration)) are reached instead in a fixed
// duration: every robot of a team given the same duration (the planner
// period) arrives at the same time, so references that agree on the object
// pose keep agreeing while the arms move (DESIGN.md, "The simulator"). Each
// segment is a cubic Hermite curve from the current set-point and velocity to
// the target, arriving with the segment's mean velocity (q_ref - q) / T, so
// the set-point velocity is continuous from one segment to the next (a
// velocity step at every cycle would kick the arms through the PD law's
// damping term). A target given at rest is reached on the straight line. The
// velocity and acceleration limits still cap each joint (a target too far
// for the duration arrives late: a safety net that the planner's small steps
// between cycles do not reach).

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
    timed_ = false;
    return Status::kOk;
  }

  /// The next reference from the planner; rejected (target kept) unless finite
  /// and inside the position limits.
  Status setTarget(const Joints& q_ref) {
    if (!q_ref.allFinite()) return Status::kNonFinite;
    if ((q_ref - q_ref.cwiseMax(q_lo_).cwiseMin(q_hi_)).cwiseAbs().maxCoeff() > Scalar(0)) {
      return Status::kOutOfRange;
    }
    target_ = q_ref;
    timed_ = false;
    return Status::kOk;
  }

  /// The next reference, to be reached duration_s [s] from now (rounded up to
  /// whole ticks, at least one); rejected as setTarget(q_ref) is, and
  /// kInvalidArgument for a non-positive or non-finite duration.
  Status setTarget(const Joints& q_ref, Scalar duration_s) {
    if (!(duration_s > Scalar(0)) || !std::isfinite(duration_s)) return Status::kInvalidArgument;
    const Status s = setTarget(q_ref);
    if (s != Status::kOk) return s;
    const Scalar ticks = std::max(Scalar(1), std::ceil(duration_s / dt_ - Scalar(1e-6)));
    seg_q0_ = q_;
    seg_v0_ = v_;
    seg_T_ = ticks * dt_;
    seg_v1_ = (target_ - q_) / seg_T_;
    seg_ticks_ = static_cast<int>(ticks);
    seg_tick_ = 0;
    timed_ = true;
    return Status::kOk;
  }

  /// Advances one tick and returns the updated set-point.
  const Joints& step() {
    if (timed_) return timedStep();
    for (int i = 0; i < Model::kDof; ++i) move(i, limitedStep(i));
    return q_;
  }

  const Joints& position() const { return q_; }  ///< current set-point [rad]
  const Joints& velocity() const { return v_; }  ///< set-point velocity [rad/s]
  const Joints& target() const { return target_; }
  const Joints& velocityLimit() const { return v_max_; }
  const Joints& accelerationLimit() const { return a_max_; }

 private:
  /// Joint i's next position toward the target at the limits (braking in time).
  Scalar limitedStep(int i) const {
    const Scalar e = target_(i) - q_(i);
    const Scalar dv = a_max_(i) * dt_;
    const Scalar dist = std::abs(e);
    const Scalar n = (std::sqrt(Scalar(1) + Scalar(8) * dist / (dt_ * dv)) - Scalar(1)) / Scalar(2);
    const Scalar want = std::copysign(std::min({v_max_(i), n * dv, dist / dt_}), e);
    const Scalar v = std::min(std::max(want, v_(i) - dv), v_(i) + dv);
    return q_(i) + v * dt_;
  }

  void move(int i, Scalar next) {
    next = std::min(std::max(next, q_lo_(i)), q_hi_(i));
    v_(i) = (next - q_(i)) / dt_;
    q_(i) = next;
  }

  const Joints& timedStep() {
    if (seg_tick_ < seg_ticks_) ++seg_tick_;
    const Scalar s = Scalar(seg_tick_) / Scalar(seg_ticks_);
    const Scalar h00 = (Scalar(1) + Scalar(2) * s) * (Scalar(1) - s) * (Scalar(1) - s);
    const Scalar h10 = s * (Scalar(1) - s) * (Scalar(1) - s);
    const Scalar h01 = s * s * (Scalar(3) - Scalar(2) * s);
    const Scalar h11 = s * s * (s - Scalar(1));
    for (int i = 0; i < Model::kDof; ++i) {
      // The curve (the target itself once the duration is over) when that
      // keeps the joint within its velocity and acceleration limits; the
      // limit-based step toward the target otherwise.
      const Scalar want = seg_tick_ == seg_ticks_
                              ? target_(i)
                              : h00 * seg_q0_(i) + h10 * seg_T_ * seg_v0_(i) + h01 * target_(i) +
                                    h11 * seg_T_ * seg_v1_(i);
      const Scalar v = (want - q_(i)) / dt_;
      const Scalar dv = a_max_(i) * dt_;
      const bool feasible = std::abs(v) <= v_max_(i) && std::abs(v - v_(i)) <= dv;
      move(i, feasible ? want : limitedStep(i));
    }
    return q_;
  }

  Scalar dt_;
  Joints v_max_;
  Joints a_max_;
  Joints q_lo_;
  Joints q_hi_;
  Joints q_;
  Joints v_;
  Joints target_;
  // The timed segment: start, start velocity, end velocity, duration, ticks.
  Joints seg_q0_ = Joints::Zero();
  Joints seg_v0_ = Joints::Zero();
  Joints seg_v1_ = Joints::Zero();
  Scalar seg_T_ = Scalar(0);
  int seg_ticks_ = 1;
  int seg_tick_ = 0;
  bool timed_ = false;
};

}  // namespace coop
