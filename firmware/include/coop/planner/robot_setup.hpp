#pragma once
// The constant geometry of one robot in the team: where its base stands and
// how it holds the object. Each robot plans in its own base frame; goals,
// agreements and obstacles arrive in the world frame and are moved into it.

#include "coop/kinematics/transform.hpp"

namespace coop {

template <typename Scalar>
struct RobotSetup {
  Transform<Scalar> w_T_b;     ///< the robot's base in the world
  Transform<Scalar> ee_T_obj;  ///< the object frame in the TCP frame (grasp)
};

}  // namespace coop
