#pragma once
// The paper's two-arm set-up as a test fixture, plus helpers to place obstacles.
// Model: the arm of every robot in the team (PandaModel: the paper's).

#include <array>

#include "coop/planner.hpp"

namespace coop::test {

template <typename Scalar = double, typename Model = PandaModel>
struct PaperScenario {
  std::array<RobotSetup<Scalar>, kMaxRobots> robots{};
  Transform<Scalar> w_T_obj;  ///< object at the ready pose (the transport goal)
  int count = 2;
  JointVector<Scalar, Model> q_ready = Params<Scalar, Model>::readyPose();

  explicit PaperScenario(int robot_count = 2) : count(robot_count) {
    paperTeam<Scalar, Model>(robot_count, robots, w_T_obj);
  }

  /// World position of robot r's POI at joint positions q.
  Vec3<Scalar> poiWorld(int r, const JointVector<Scalar, Model>& q, Poi poi) const {
    KinematicsData<Scalar, Model> kin;
    forwardKinematics(kin, q);
    const RobotSetup<Scalar>& robot = robots[static_cast<std::size_t>(r)];
    return robot.w_T_b.act(poiPosition(kin, robot.ee_T_obj, poi));
  }
};

}  // namespace coop::test
