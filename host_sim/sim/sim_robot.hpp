#pragma once
// One simulated robot: its firmware (the real RobotNode running the real
// planner, in Scalar, for its Model) and its 1 kHz joint controller (the
// firmware's ReferenceInterpolator and joint PD law (15) with the arm's gains
// and torque limits (arm_traits.hpp), plus the compensation of its own links'
// gravity and Coriolis forces, as Franka's and KUKA's controllers add them).
// The team holds its robots as SimArm<Scalar> (sim_arm.hpp), whatever their
// models: makeSimArm picks the model at run time.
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
#include <memory>
#include <type_traits>

// robot_node.hpp before planner_adapter.hpp: the other order makes GCC's
// -Wshadow take wire::DropReason's enumerators for shadows of wire constants.
#include "coop/node/robot_node.hpp"

#include "arm_pd.hpp"
#include "coop/node/planner_adapter.hpp"
#include "coop/planner.hpp"
#include "coop/planner/reference_interpolator.hpp"
#include "sim_arm.hpp"
#include "sim_error.hpp"

namespace coop::sim {

/// The node's planner policy: CoopPlanner, with follow() switched by coordination.
template <typename ScalarT, typename Model = PandaModel>
class SimPlanner {
 public:
  using Scalar = ScalarT;
  using Joints = JointVector<Scalar, Model>;

  SimPlanner(const RobotSetup<Scalar>& robot, const Params<Scalar, Model>& params, bool coordinated)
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
  const LocalResult<Scalar, Model>& lastLocal() const { return inner_.lastLocal(); }
  bool coordinated() const { return coordinated_; }

 private:
  node::CoopPlanner<Scalar, Model> inner_;
  bool coordinated_;
};

template <typename Scalar, typename Model = PandaModel>
class SimRobot final : public SimArm<Scalar> {
 public:
  using Joints = JointVector<Scalar, Model>;

  SimRobot(const node::NodeConfig& config, const wire::Authenticator& auth,
           const RobotSetup<double>& setup, const Params<Scalar, Model>& params, bool coordinated,
           const JointVector<double>& q_start, double physics_dt)
      : setup_(setup),
        planner_(RobotSetup<Scalar>{setup.w_T_b.cast<Scalar>(), setup.ee_T_obj.cast<Scalar>()},
                 params, coordinated),
        node_(config, auth, planner_),
        interp_(Scalar(physics_dt), Scalar(ArmTraits<Model>::kInterpolatorLimitScale)),
        gains_(armGains<Model, Scalar>()) {
    (void)interp_.reset(q_start.cast<Scalar>());
  }

  node::RobotNode<SimPlanner<Scalar, Model>>& node() { return node_; }
  SimPlanner<Scalar, Model>& planner() { return planner_; }
  const RobotSetup<double>& setup() const override { return setup_; }

  node::CycleReport<Scalar> beginCycle(const Joints& q_now, const Transform<Scalar>& w_T_goal,
                                       std::uint8_t* out, std::size_t capacity,
                                       std::size_t& written) override {
    return node_.beginCycle(q_now, w_T_goal, out, capacity, written);
  }
  wire::DropReason onDatagram(const std::uint8_t* data, std::size_t size,
                              std::int64_t now_ns) override {
    return node_.onDatagram(data, size, now_ns);
  }
  bool agreedThisCycle() const override { return node_.agreedThisCycle(); }
  void finishCycle(const Joints& q_now, std::int64_t now_ns, Joints& q_ref,
                   node::CycleReport<Scalar>& report) override {
    node_.finishCycle(q_now, now_ns, q_ref, report);
  }
  const node::NodeConfig& config() const override { return node_.config(); }
  PlanCosts<Scalar> lastCosts() const override { return planner_.lastCosts(); }

  /// A cycle's outcome: the reference it asks for (when it moves the arm).
  void applyReference(const node::CycleReport<Scalar>& report, const Joints& q_ref,
                      double duration_s) override {
    if (report.mode == node::CycleMode::kWaiting || report.mode == node::CycleMode::kPlannerError)
      return;  // hold the set-point
    (void)interp_.setTarget(q_ref, Scalar(duration_s));
  }

  /// One 1 kHz tick: the joint torque for the measured state and the arm's
  /// own bias forces; saturated reports a torque limit clipping it.
  JointVector<double> torque(const JointVector<double>& q, const JointVector<double>& qdot,
                             const JointVector<double>& bias, bool& saturated) override {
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
  SimPlanner<Scalar, Model> planner_;
  node::RobotNode<SimPlanner<Scalar, Model>> node_;
  ReferenceInterpolator<Scalar, Model> interp_;
  JointPdGains<Scalar, Model> gains_;
};

/// A robot of this model with the planner parameters the experiment uses
/// for every robot (`configure` edits them; q_mpb is the model's own). The
/// iiwa's planner is precompiled in double only (coop/planner/instances.hpp):
/// a float iiwa is refused (SimError) rather than compiled here for minutes.
template <typename Scalar, typename Configure>
std::unique_ptr<SimArm<Scalar>> makeSimArm(ArmModel model, const node::NodeConfig& config,
                                           const wire::Authenticator& auth,
                                           const RobotSetup<double>& setup, bool coordinated,
                                           const JointVector<double>& q_start, double physics_dt,
                                           Configure configure) {
  if (model == ArmModel::kPanda) {
    Params<Scalar, PandaModel> params;
    configure(params);
    return std::make_unique<SimRobot<Scalar, PandaModel>>(config, auth, setup, params, coordinated,
                                                          q_start, physics_dt);
  }
  if constexpr (std::is_same_v<Scalar, double>) {
    Params<Scalar, Iiwa14Model> params;
    configure(params);
    return std::make_unique<SimRobot<Scalar, Iiwa14Model>>(config, auth, setup, params, coordinated,
                                                           q_start, physics_dt);
  } else {
    throw SimError("the float firmware is built for the Panda only (an iiwa14 runs in double)");
  }
}

}  // namespace coop::sim
