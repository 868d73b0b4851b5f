#pragma once
// One robot of a simulated team as the team run sees it, whatever its model:
// the firmware node's three steps, the plan's costs and the 1 kHz joint
// controller. Every model has 7 joints, so the joint vectors are one type.
// Host code: the robots live on the heap behind this interface (the firmware
// itself stays heap-free and static in its model).

#include <cstdint>

#include "arm_model.hpp"
#include "coop/kinematics/forward_kinematics.hpp"
#include "coop/node/robot_node.hpp"
#include "coop/planner/results.hpp"
#include "coop/planner/robot_setup.hpp"

namespace coop::sim {

template <typename Scalar>
class SimArm {
 public:
  using Joints = JointVector<Scalar>;

  virtual ~SimArm() = default;

  /// RobotNode::beginCycle, onDatagram, agreedThisCycle, finishCycle, config.
  virtual node::CycleReport<Scalar> beginCycle(const Joints& q_now,
                                               const Transform<Scalar>& w_T_goal, std::uint8_t* out,
                                               std::size_t capacity, std::size_t& written) = 0;
  virtual wire::DropReason onDatagram(const std::uint8_t* data, std::size_t size,
                                      std::int64_t now_ns) = 0;
  virtual bool agreedThisCycle() const = 0;
  virtual void finishCycle(const Joints& q_now, std::int64_t now_ns, Joints& q_ref,
                           node::CycleReport<Scalar>& report) = 0;
  virtual const node::NodeConfig& config() const = 0;

  /// The integrated costs of the plan that gave the last reference.
  virtual PlanCosts<Scalar> lastCosts() const = 0;
  virtual const RobotSetup<double>& setup() const = 0;

  /// The controller: a cycle's reference, and one tick's joint torque.
  virtual void applyReference(const node::CycleReport<Scalar>& report, const Joints& q_ref,
                              double duration_s) = 0;
  virtual JointVector<double> torque(const JointVector<double>& q, const JointVector<double>& qdot,
                                     const JointVector<double>& bias, bool& saturated) = 0;

 protected:
  SimArm() = default;
  SimArm(const SimArm&) = default;
  SimArm& operator=(const SimArm&) = default;
};

}  // namespace coop::sim
