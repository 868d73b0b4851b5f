#pragma once
// The paper's experimental set-up (Section 5.1): robot 1 at the world origin,
// robot 2 at (0.956, 0, 0) facing it (rotated pi about z), both at the ready
// pose, holding one object whose frame is world-aligned and centred between
// the two TCPs. Used by tests, examples, benchmarks and the target images.

#include <array>

#include "coop/kinematics/forward_kinematics.hpp"
#include "coop/kinematics/sincos.hpp"
#include "coop/planner/robot_setup.hpp"

namespace coop {

inline constexpr double kPaperRobot2X = 0.956;  ///< [m]

/// Robot r's base in the world for a team of `count` robots standing on a
/// circle around the object (count = 2 gives the paper's set-up exactly).
template <typename Scalar>
Transform<Scalar> paperBase(int robot, int count) {
  constexpr double kPi = 3.14159265358979323846;
  const double centre = kPaperRobot2X / 2.0;
  const double angle = kPi + 2.0 * kPi * robot / count;  // robot 0 at angle pi: the origin
  // coop's own sin/cos (sincos.hpp), not libm's: libm's double sin/cos would
  // add 4.5 KB to a float Cortex-M4F image that needs them nowhere else.
  double sin_angle = 0.0;
  double cos_angle = 1.0;
  sinCos(angle, sin_angle, cos_angle);
  Transform<Scalar> w_T_b;
  w_T_b.p =
      Vec3<Scalar>(Scalar(centre + centre * cos_angle), Scalar(centre * sin_angle), Scalar(0));
  // Each base faces the centre: its x axis points at (centre, 0, 0).
  w_T_b.R = rotZ<Scalar>(Scalar(angle + kPi));
  if (robot == 0) w_T_b = Transform<Scalar>::identity();  // exact origin for robot 1
  if (count == 2 && robot == 1) {
    w_T_b.p = Vec3<Scalar>(Scalar(kPaperRobot2X), Scalar(0), Scalar(0));
  }
  return w_T_b;
}

/// b_T_ee of a Model at its ready pose q_mpb (Model::kQReady).
template <typename Scalar, typename Model = PandaModel>
Transform<Scalar> readyTcp() {
  JointVector<Scalar, Model> q;
  for (int i = 0; i < Model::kDof; ++i) q(i) = Scalar(Model::kQReady[static_cast<std::size_t>(i)]);
  KinematicsData<Scalar, Model> kin;
  forwardKinematics(kin, q);
  return kin.tcp;
}

/// The paper's set-up (count = 2), or `count` robots on a circle, for a team
/// of any models: robot r's TCP at its ready pose is b_T_ee[r] in its base
/// (readyTcp of its model). Each grasps the object at the centroid of the
/// TCPs; w_T_obj is the object's world pose at the ready poses.
template <typename Scalar, std::size_t kMax, std::size_t kMaxTcps>
void paperTeamOfTcps(int count, const std::array<Transform<Scalar>, kMaxTcps>& b_T_ee,
                     std::array<RobotSetup<Scalar>, kMax>& robots, Transform<Scalar>& w_T_obj) {
  w_T_obj = Transform<Scalar>::identity();
  for (int r = 0; r < count; ++r) {
    const auto k = static_cast<std::size_t>(r);
    robots[k].w_T_b = paperBase<Scalar>(r, count);
    w_T_obj.p += robots[k].w_T_b.act(b_T_ee[k].p) / Scalar(count);
  }
  for (int r = 0; r < count; ++r) {
    const auto k = static_cast<std::size_t>(r);
    RobotSetup<Scalar>& robot = robots[k];
    const Transform<Scalar> w_T_ee = robot.w_T_b * b_T_ee[k];
    robot.ee_T_obj = w_T_ee.inverse() * w_T_obj;
  }
}

/// The team of the paper's set-up (count = 2), or `count` robots on a circle,
/// every robot a Model at its ready pose and grasping the object at the
/// centroid of the TCPs. Writes the object's world pose at the ready pose to
/// w_T_obj.
template <typename Scalar, typename Model = PandaModel, std::size_t kMax>
void paperTeam(int count, std::array<RobotSetup<Scalar>, kMax>& robots,
               Transform<Scalar>& w_T_obj) {
  // paperTeamOfTcps with one TCP for all, written out: as a call it changed
  // GCC's inlining in the whole M7 image and added 1.5 % to its cycle.
  const Transform<Scalar> b_T_ee = readyTcp<Scalar, Model>();
  w_T_obj = Transform<Scalar>::identity();
  for (int r = 0; r < count; ++r) {
    robots[static_cast<std::size_t>(r)].w_T_b = paperBase<Scalar>(r, count);
    w_T_obj.p += robots[static_cast<std::size_t>(r)].w_T_b.act(b_T_ee.p) / Scalar(count);
  }
  for (int r = 0; r < count; ++r) {
    RobotSetup<Scalar>& robot = robots[static_cast<std::size_t>(r)];
    const Transform<Scalar> w_T_ee = robot.w_T_b * b_T_ee;
    robot.ee_T_obj = w_T_ee.inverse() * w_T_obj;
  }
}

}  // namespace coop
