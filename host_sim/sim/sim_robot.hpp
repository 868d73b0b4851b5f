#pragma once
// One simulated robot: its firmware (the real RobotNode running the real
// planner, in Scalar) and its 1 kHz joint controller (the firmware's
// ReferenceInterpolator and joint PD law (15), plus the compensation of its
// own links' gravity and Coriolis forces, as Franka's controller adds them).
//
// Coordination off: the robot follows its own LocalOptim result q_d0 (the
// paper's first experiment); the node still talks to the hub, which brings
// the obstacles. On: GroupOptim under the agreed object pose.
//
// Each new reference is approached on a timed segment of the same duration
// for every robot of the team (ReferenceInterpolator's timed targets, 100 ms
// by default): the robots' set-points are then the same linear filter of
// their reference histories, so references that agree on the object pose
// keep agreeing while the arms move (to first order in the step). A segment
// of one planner period (10 ms) is consistent too, but it moves the arms in
// 10 ms bursts each time the laser's obstacles step (40 Hz), and the two
// arms' different dynamic lags then load the object (measured on the short
// routine: coordinated peak tension 51 N at 10 ms, 8.9 N at 50 ms, 3.0 N at
// 100 ms; host_sim/sim/README.md). While the node has no pose yet (waiting) or its planner fails,
// the set-point is held where it is (a reference of the measured q would
// let the arm sink under the object's weight cycle by cycle).

#include <array>
#include <cstdint>

// robot_node.hpp before planner_adapter.hpp: the other order makes GCC's
// -Wshadow take wire::DropReason's enumerators for shadows of wire constants.
#include "coop/node/robot_node.hpp"

#include "coop/node/planner_adapter.hpp"
#include "coop/planner.hpp"
#include "coop/planner/joint_pd.hpp"
#include "coop/planner/reference_interpolator.hpp"

namespace coop::sim {

/// The node's planner policy: CoopPlanner, with follow() switched by coordination.
template <typename ScalarT>
class SimPlanner {
 public:
  using Scalar = ScalarT;
  using Joints = JointVector<Scalar>;

  SimPlanner(const RobotSetup<Scalar>& robot, const Params<Scalar>& params, bool coordinated)
      : inner_(robot, params), coordinated_(coordinated) {}

  Status propose(const Joints& q_now, const Transform<Scalar>& w_T_goal,
                 const ObstacleSet<Scalar, kMaxObstacles>& w_obstacles,
                 Transform<Scalar>& w_T_obj_d0, std::array<Vec3<Scalar>, 4>& w_poi,
                 std::uint8_t& flags) {
    return inner_.propose(q_now, w_T_goal, w_obstacles, w_T_obj_d0, w_poi, flags);
  }

  Status follow(const Joints& q_now, const Transform<Scalar>& w_T_obj_d,
                const ObstacleSet<Scalar, kMaxObstacles>& w_obstacles, Joints& q_ref) {
    if (coordinated_) return inner_.follow(q_now, w_T_obj_d, w_obstacles, q_ref);
    q_ref = inner_.lastLocal().q_d0;
    return Status::kOk;
  }

  /// The integrated costs of the plan that gave the last reference (g0's
  /// terms of LocalOptim uncoordinated, g's of GroupOptim coordinated).
  PlanCosts<Scalar> lastCosts() const {
    return coordinated_ ? inner_.lastGroup().cost : inner_.lastLocal().cost;
  }
  const LocalResult<Scalar>& lastLocal() const { return inner_.lastLocal(); }
  bool coordinated() const { return coordinated_; }

 private:
  node::CoopPlanner<Scalar> inner_;
  bool coordinated_;
};

template <typename Scalar>
class SimRobot {
 public:
  using Joints = JointVector<Scalar>;

  SimRobot(const node::NodeConfig& config, const wire::Authenticator& auth,
           const RobotSetup<double>& setup, const Params<Scalar>& params, bool coordinated,
           const JointVector<double>& q_start, double physics_dt)
      : setup_(setup),
        planner_(RobotSetup<Scalar>{setup.w_T_b.cast<Scalar>(), setup.ee_T_obj.cast<Scalar>()},
                 params, coordinated),
        node_(config, auth, planner_),
        interp_(Scalar(physics_dt)),
        gains_(frankaExampleGains<Scalar>()) {
    (void)interp_.reset(q_start.cast<Scalar>());
  }

  node::RobotNode<SimPlanner<Scalar>>& node() { return node_; }
  SimPlanner<Scalar>& planner() { return planner_; }
  const RobotSetup<double>& setup() const { return setup_; }

  /// A cycle's outcome: the reference it asks for (when it moves the arm).
  void applyReference(const node::CycleReport<Scalar>& report, const Joints& q_ref,
                      double duration_s) {
    if (report.mode == node::CycleMode::kWaiting || report.mode == node::CycleMode::kPlannerError)
      return;  // hold the set-point
    (void)interp_.setTarget(q_ref, Scalar(duration_s));
  }

  /// One 1 kHz tick: the joint torque for the measured state and the arm's
  /// own bias forces; saturated reports a torque limit clipping it.
  JointVector<double> torque(const JointVector<double>& q, const JointVector<double>& qdot,
                             const JointVector<double>& bias, bool& saturated) {
    const Joints q_d = interp_.step();
    Joints tau = Joints::Zero();
    saturated = false;
    if (jointPdTorque(gains_, q_d, interp_.velocity(), Joints(q.cast<Scalar>()),
                      Joints(qdot.cast<Scalar>()), tau, saturated) != Status::kOk)
      tau.setZero();
    return tau.template cast<double>() + bias;
  }


 private:
  RobotSetup<double> setup_;
  SimPlanner<Scalar> planner_;
  node::RobotNode<SimPlanner<Scalar>> node_;
  ReferenceInterpolator<Scalar> interp_;
  JointPdGains<Scalar, PandaModel> gains_;
};

}  // namespace coop::sim
