#pragma once
// The benchmark scenarios: robot 1 of the paper's two-arm set-up (paperTeam(2)),
// starting at the ready pose, asked to carry the object 0.1 m / 0.2 rad away,
// without and with obstacles next to the elbow and the wrist; plus the harder
// inputs of the instruction-count test (obstacles at every POI, near the joint
// limits, near a singularity). All poses and obstacles in the world frame.

#include <cstdint>
#include <string>
#include <vector>

#include "coop/planner.hpp"

namespace coop::bench {

template <typename Scalar>
struct Scenario {
  std::string name;
  RobotSetup<Scalar> robot;
  JointVector<Scalar> q_now;
  Transform<Scalar> w_T_goal;  ///< LocalOptim's goal and GroupOptim's agreed pose
  ObstacleSet<Scalar, kMaxObstacles> obstacles;
};

/// Converts a double scenario to another scalar type.
template <typename Scalar>
Scenario<Scalar> castScenario(const Scenario<double>& s) {
  Scenario<Scalar> c;
  c.name = s.name;
  c.robot.w_T_b = {s.robot.w_T_b.R.cast<Scalar>(), s.robot.w_T_b.p.cast<Scalar>()};
  c.robot.ee_T_obj = {s.robot.ee_T_obj.R.cast<Scalar>(), s.robot.ee_T_obj.p.cast<Scalar>()};
  c.q_now = s.q_now.cast<Scalar>();
  c.w_T_goal = {s.w_T_goal.R.cast<Scalar>(), s.w_T_goal.p.cast<Scalar>()};
  for (std::size_t k = 0; k < s.obstacles.size; ++k) {
    const Obstacle<double>& o = s.obstacles.items[k];
    c.obstacles.items[k] = Obstacle<Scalar>{o.kind, o.p.cast<Scalar>(), o.dir.cast<Scalar>()};
  }
  c.obstacles.size = s.obstacles.size;
  return c;
}

/// World position of a POI of `robot` at q.
Vec3<double> poiWorld(const RobotSetup<double>& robot, const JointVector<double>& q, Poi poi);

/// "paper" (no obstacle) and "paper_obstacles" (a point next to the elbow, a
/// vertical line next to the wrist): the timed and compared scenarios.
std::vector<Scenario<double>> paperScenarios();

/// paperScenarios() plus "obstacles_everywhere" (eight obstacles, two per POI),
/// "near_limits" and "near_singularity": inputs as different as possible for
/// the constant-instruction-count check.
std::vector<Scenario<double>> icountScenarios();

/// Random valid inputs named random_<n>: q inside the limits, a goal within
/// 0.1 m / 0.3 rad of the object at q, 0 to 8 point or line obstacles within
/// 0.4 m of the POIs.
std::vector<Scenario<double>> randomInputs(std::size_t count, std::uint32_t seed);

}  // namespace coop::bench
