#pragma once
// The node's Planner policy on the paper's planner: propose() is LocalOptim
// (Algorithm 1) plus the world-frame POIs at the measured q (for the hub's
// laser self-filter), follow() is GroupOptim (Algorithm 2) under the agreed
// object pose, its self-motion rate-limited against the previous cycle's
// reference (self_motion_limit.hpp). Heap-free: the workspace and results
// live in the object.

#include <array>
#include <cstdint>

#include "coop/kinematics/points_of_interest.hpp"
#include "coop/planner.hpp"
#include "coop/planner/self_motion_limit.hpp"
#include "coop/wire/messages.hpp"

namespace coop::node {

template <typename ScalarT, typename Model = PandaModel>
class CoopPlanner {
 public:
  using Scalar = ScalarT;
  using Joints = JointVector<Scalar, Model>;

  CoopPlanner(const RobotSetup<Scalar>& robot, const Params<Scalar, Model>& params)
      : robot_(robot), params_(params) {}

  Status propose(const Joints& q_now, const Transform<Scalar>& w_T_goal,
                 const ObstacleSet<Scalar, kMaxObstacles>& w_obstacles,
                 Transform<Scalar>& w_T_obj_d0, std::array<Vec3<Scalar>, 4>& w_poi,
                 std::uint8_t& flags) {
    // A new cycle: the previous reference is the one follow() gave in the
    // last cycle, or the measured q the node sent when it did not follow.
    has_previous_ = followed_this_cycle_;
    followed_this_cycle_ = false;
    const Status s = localOptim(robot_, params_, ws_, q_now, w_T_goal, w_obstacles, local_);
    if (s != Status::kOk) return s;
    w_T_obj_d0 = local_.w_T_obj_d0;
    forwardKinematics(kin_, q_now);
    for (std::size_t i = 0; i < kAllPois.size(); ++i)
      w_poi[i] = robot_.w_T_b.act(poiPosition(kin_, robot_.ee_T_obj, kAllPois[i]));
    flags = local_.limit_active ? wire::proposal_flags::kLimitActive : std::uint8_t{0};
    return Status::kOk;
  }

  Status follow(const Joints& q_now, const Transform<Scalar>& w_T_obj_d,
                const ObstacleSet<Scalar, kMaxObstacles>& w_obstacles, Joints& q_ref) {
    const Status s = groupOptim(robot_, params_, ws_, q_now, w_T_obj_d, w_obstacles, group_);
    if (s != Status::kOk) return s;
    q_ref = group_.q_d;
    const Joints q_prev = has_previous_ ? previous_ : q_now.cwiseMax(ws_.q_lo).cwiseMin(ws_.q_hi);
    self_motion_ = limitSelfMotion(robot_, params_, ws_, q_prev, q_ref);
    previous_ = q_ref;
    followed_this_cycle_ = true;
    return Status::kOk;
  }

  const LocalResult<Scalar, Model>& lastLocal() const { return local_; }
  const GroupResult<Scalar, Model>& lastGroup() const { return group_; }
  /// What the self-motion limit did to the last reference.
  const SelfMotionLimit<Scalar>& lastSelfMotion() const { return self_motion_; }
  Params<Scalar, Model>& params() { return params_; }

 private:
  RobotSetup<Scalar> robot_;
  Params<Scalar, Model> params_;
  PlannerWorkspace<Scalar, Model> ws_;
  KinematicsData<Scalar, Model> kin_;
  LocalResult<Scalar, Model> local_;
  GroupResult<Scalar, Model> group_;
  SelfMotionLimit<Scalar> self_motion_;
  Joints previous_ = Joints::Zero();  ///< the last reference follow() returned
  bool has_previous_ = false;         ///< follow() succeeded in the previous cycle
  bool followed_this_cycle_ = false;
};

}  // namespace coop::node
