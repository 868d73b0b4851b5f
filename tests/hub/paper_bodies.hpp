#pragma once
// The paper's two robots at the ready pose as the hub's laser sees them: each
// robot's world POI chain base, elbow, wrist, gripper, object, computed with
// the real kinematics (the same numbers coop-robot puts into its proposals).

#include <array>
#include <vector>

#include "coop/kinematics/forward_kinematics.hpp"
#include "coop/kinematics/points_of_interest.hpp"
#include "coop/laser/scene.hpp"
#include "coop/planner/paper_setup.hpp"

namespace coop::test {

inline std::vector<laser::RobotBody> paperBodies() {
  std::array<RobotSetup<double>, kMaxRobots> team{};
  Transform<double> w_T_obj;
  paperTeam<double>(2, team, w_T_obj);
  JointVector<double> q;
  for (int i = 0; i < PandaModel::kDof; ++i)
    q(i) = PandaModel::kQReady[static_cast<std::size_t>(i)];
  KinematicsData<double> kin;
  forwardKinematics(kin, q);
  std::vector<laser::RobotBody> out;
  for (int r = 0; r < 2; ++r) {
    const RobotSetup<double>& s = team[static_cast<std::size_t>(r)];
    laser::RobotBody b;
    b.pois.push_back(s.w_T_b.p);
    for (Poi poi : {Poi::kElbow, Poi::kWrist, Poi::kGripper, Poi::kObject})
      b.pois.push_back(s.w_T_b.act(poiPosition(kin, s.ee_T_obj, poi)));
    out.push_back(b);
  }
  return out;
}

}  // namespace coop::test
