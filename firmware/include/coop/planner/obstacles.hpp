#pragma once
// Obstacles the planner avoids: points, and infinite lines (a stick crossing
// the 2D laser plane is a line perpendicular to it). Fixed capacity, no heap.

#include <array>
#include <cstddef>
#include <cstdint>

#include "coop/kinematics/status.hpp"
#include "coop/kinematics/transform.hpp"

namespace coop {

enum class ObstacleKind : std::uint8_t { kPoint = 0, kLine = 1 };

template <typename Scalar>
struct Obstacle {
  ObstacleKind kind = ObstacleKind::kPoint;
  Vec3<Scalar> p = Vec3<Scalar>::Zero();     ///< a point of the obstacle [m]
  Vec3<Scalar> dir = Vec3<Scalar>::UnitZ();  ///< unit direction (lines only)

  static Obstacle point(const Vec3<Scalar>& at) {
    return Obstacle{ObstacleKind::kPoint, at, Vec3<Scalar>::UnitZ()};
  }
  static Obstacle line(const Vec3<Scalar>& through, const Vec3<Scalar>& direction) {
    return Obstacle{ObstacleKind::kLine, through, direction.normalized()};
  }

  /// The obstacle point closest to x: p for a point, p + ((x - p).u) u for a line.
  Vec3<Scalar> closestPoint(const Vec3<Scalar>& x) const {
    if (kind == ObstacleKind::kPoint) return p;
    return p + (x - p).dot(dir) * dir;
  }

  /// The same obstacle expressed in another frame: returns A_T_B * this (this in B).
  Obstacle transformed(const Transform<Scalar>& A_T_B) const {
    return Obstacle{kind, A_T_B.act(p), A_T_B.R * dir};
  }

  /// Finite coordinates and, for a line, a unit direction (to 1e-3).
  bool isValid() const {
    if (!p.allFinite() || !dir.allFinite()) return false;
    if (kind == ObstacleKind::kLine) {
      const Scalar n = dir.norm();
      return n > Scalar(0.999) && n < Scalar(1.001);
    }
    return kind == ObstacleKind::kPoint;
  }
};

/// At most kCapacity obstacles.
template <typename Scalar, std::size_t kCapacity = 8>
struct ObstacleSet {
  std::array<Obstacle<Scalar>, kCapacity> items{};
  std::size_t size = 0;

  static constexpr std::size_t capacity() { return kCapacity; }

  Status push(const Obstacle<Scalar>& o) {
    if (size >= kCapacity) return Status::kCapacityExceeded;
    items[size++] = o;
    return Status::kOk;
  }
  void clear() { size = 0; }
};

inline constexpr std::size_t kMaxObstacles = 8;

}  // namespace coop
