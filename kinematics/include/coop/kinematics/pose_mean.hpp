#pragma once
// Weighted mean of up to kMaxPoses rigid poses: arithmetic mean of positions
// and Markley's quaternion average (the unit eigenvector of the largest
// eigenvalue of sum w q q^T), which does not depend on each quaternion's sign.

#include <array>
#include <cmath>
#include <cstddef>

#include <Eigen/Eigenvalues>

#include "coop/kinematics/so3.hpp"
#include "coop/kinematics/status.hpp"
#include "coop/kinematics/transform.hpp"

namespace coop {

/// A fixed-capacity set of weighted poses.
template <typename Scalar, std::size_t kMaxPoses>
struct PoseSet {
  static_assert(kMaxPoses > 0, "a pose set holds at least one pose");
  std::array<Transform<Scalar>, kMaxPoses> poses{};
  std::array<Scalar, kMaxPoses> weights{};
  std::size_t size = 0;

  static constexpr std::size_t capacity() { return kMaxPoses; }

  /// Appends a pose with a positive weight; kCapacityExceeded when full.
  Status push(const Transform<Scalar>& pose, Scalar weight = Scalar(1)) {
    if (size >= kMaxPoses) return Status::kCapacityExceeded;
    poses[size] = pose;
    weights[size] = weight;
    ++size;
    return Status::kOk;
  }
  void clear() { size = 0; }
};

/// Writes the weighted mean of `set` into `mean`.
/// Errors (mean untouched): kInvalidArgument for an empty set or a weight that
/// is not positive, kNonFinite for a non-finite pose or weight,
/// kIllConditioned when the rotations have no unique mean (e.g. two
/// rotations 180 degrees apart with equal weights).
template <typename Scalar, std::size_t kMaxPoses>
Status poseMean(const PoseSet<Scalar, kMaxPoses>& set, Transform<Scalar>& mean) {
  if (set.size == 0 || set.size > kMaxPoses) return Status::kInvalidArgument;
  Vec3<Scalar> position = Vec3<Scalar>::Zero();
  Mat4<Scalar> M = Mat4<Scalar>::Zero();
  Scalar total = Scalar(0);
  for (std::size_t i = 0; i < set.size; ++i) {
    const Scalar w = set.weights[i];
    if (!std::isfinite(w) || !set.poses[i].isFinite()) return Status::kNonFinite;
    if (!(w > Scalar(0))) return Status::kInvalidArgument;
    const Quat<Scalar> q = quaternionFromRotation(set.poses[i].R);
    const Vec4<Scalar> v(q.w(), q.x(), q.y(), q.z());
    M.noalias() += w * (v * v.transpose());
    position += w * set.poses[i].p;
    total += w;
  }
  Eigen::SelfAdjointEigenSolver<Mat4<Scalar>> eig(M);
  if (eig.info() != Eigen::Success) return Status::kIllConditioned;
  // Eigenvalues ascend; a (near) double top eigenvalue means no unique mean.
  const Scalar top = eig.eigenvalues()(3);
  const Scalar gap_tolerance = Scalar(64) * Eigen::NumTraits<Scalar>::epsilon() * total;
  if (top - eig.eigenvalues()(2) <= gap_tolerance) return Status::kIllConditioned;
  Vec4<Scalar> v = eig.eigenvectors().col(3);
  if (v(0) < Scalar(0)) v = -v;
  const Quat<Scalar> q(v(0), v(1), v(2), v(3));
  mean.R = rotationFromQuaternion(q);
  mean.p = position / total;
  return Status::kOk;
}

}  // namespace coop
