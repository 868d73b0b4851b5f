#pragma once
// Random two-Panda scenarios of the paper's set-up, one generator for the
// tools and tests that compare the planner's solvers on them (coop-convergence,
// CONVERGENCE.md; tests/planner/test_newton_accuracy.cpp): the same seed gives
// the same scenarios everywhere.

#include <algorithm>
#include <array>
#include <random>
#include <vector>

#include "coop/planner.hpp"

namespace coop::tools {

/// Two Pandas at the paper's bases (paperTeam(2)) and one point obstacle.
struct TeamScenario {
  std::array<RobotSetup<double>, kMaxRobots> robots{};
  Transform<double> goal;     ///< LocalOptim's goal (world)
  JointVector<double> q0[2];  ///< each robot's start
  Vec3<double> obstacle;      ///< a point obstacle (world)

  ObstacleSet<double> obstacleSet() const {
    ObstacleSet<double> set;
    (void)set.push(Obstacle<double>::point(obstacle));  // one of kMaxObstacles: cannot fail
    return set;
  }
};

/// World position of robot r's POI at its start q0[r].
inline Vec3<double> startPoi(const TeamScenario& s, int r, Poi poi) {
  KinematicsData<double> kin;
  forwardKinematics(kin, s.q0[r]);
  const RobotSetup<double>& robot = s.robots[static_cast<std::size_t>(r)];
  return robot.w_T_b.act(poiPosition(kin, robot.ee_T_obj, poi));
}

/// `count` scenarios from `seed`: starts within +-0.1 rad of the ready pose
/// per joint, the goal moved by up to 5 cm and 0.1 rad per axis, the obstacle
/// 0.12-0.27 m from a random POI (gripper, wrist or elbow) of a random robot.
inline std::vector<TeamScenario> randomTeamScenarios(int count, unsigned seed) {
  std::vector<TeamScenario> out;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  static const Poi pois[] = {Poi::kGripper, Poi::kWrist, Poi::kElbow};
  for (int n = 0; n < count; ++n) {
    TeamScenario s;
    paperTeam<double>(2, s.robots, s.goal);
    s.goal.p += Vec3<double>(0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng));
    s.goal.R = expSO3(Vec3<double>(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng))) * s.goal.R;
    for (int r = 0; r < 2; ++r) {
      s.q0[r] = Params<double>::readyPose();
      for (int i = 0; i < 7; ++i) s.q0[r](i) += 0.1 * u(rng);
    }
    const int robot = u(rng) > 0 ? 1 : 0;
    const Poi poi = pois[static_cast<std::size_t>(std::min(2.0, 1.5 * (u(rng) + 1.0)))];
    Vec3<double> dir(u(rng), u(rng), u(rng));
    dir.normalize();
    s.obstacle = startPoi(s, robot, poi) + (0.12 + 0.15 * (u(rng) + 1.0) / 2.0) * dir;
    out.push_back(s);
  }
  return out;
}

/// Where "the Euler loop from the same start settles": the default (smooth
/// law) with the Euler solver run for up to 200 s, stopping at |qdot| <
/// 1e-10. Its result counts as settled when its last |qdot| < kSettled, and
/// a fast result lands there when within kLanded rad (max over joints).
inline Params<double> longEulerParams() {
  Params<double> p;
  p.solver = Solver::kEuler;
  p.T_itr = 200.0;
  p.early_exit_qdot = 1e-10;
  return p;
}
inline constexpr double kSettled = 1e-9;
inline constexpr double kLanded = 1e-8;

}  // namespace coop::tools
