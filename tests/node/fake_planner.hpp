#pragma once
// A planner stand-in with the node's Planner policy, whose outputs reveal what
// it was given: propose() returns the goal shifted by the robot's offset, and
// follow() writes the object pose it ran under into q_ref (x, y, z in q[0..2]).

#include <Eigen/Core>
#include <array>

#include "coop/kinematics/transform.hpp"
#include "coop/planner/obstacles.hpp"

namespace coop::test {

struct FakePlanner {
  using Scalar = double;
  using Joints = Eigen::Matrix<double, 7, 1>;

  Vec3<double> offset = Vec3<double>::Zero();
  bool fail_local = false;
  bool fail_group = false;
  int follows = 0;
  std::size_t last_obstacles = 0;

  Status propose(const Joints& /*q_now*/, const Transform<double>& w_T_goal,
                 const ObstacleSet<double, kMaxObstacles>& obstacles, Transform<double>& w_T_obj_d0,
                 std::array<Vec3<double>, 4>& w_poi, std::uint8_t& flags) {
    if (fail_local) return Status::kNonFinite;
    last_obstacles = obstacles.size;
    w_T_obj_d0 = w_T_goal;
    w_T_obj_d0.p += offset;
    for (auto& p : w_poi) p = w_T_obj_d0.p;
    flags = 0;
    return Status::kOk;
  }
  Status follow(const Joints& q_now, const Transform<double>& w_T_obj_d,
                const ObstacleSet<double, kMaxObstacles>& /*obstacles*/, Joints& q_ref) {
    if (fail_group) return Status::kIllConditioned;
    ++follows;
    q_ref = q_now;
    q_ref.head<3>() = w_T_obj_d.p;
    return Status::kOk;
  }
};

}  // namespace coop::test
