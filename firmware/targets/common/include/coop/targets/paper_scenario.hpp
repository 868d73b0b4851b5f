#pragma once
// The paper's two-arm set-up (Sec. 5), shared by the target test images, the
// host tool that computes their reference values and the tests that compare
// them: robot 1 at the world origin, robot 2 at (0.956, 0, 0) turned 180 deg
// about z, both at the ready pose, the object frame midway between the two
// TCPs with robot 1's TCP orientation. Heap-free; Scalar is float or double.

#include <array>
#include <cstddef>

#include "coop/kinematics.hpp"

namespace coop::targets {

/// Distance of robot 2's base from robot 1's along world x [m].
inline constexpr double kRobot2BaseX = 0.956;
inline constexpr int kRobotCount = 2;

/// w_T_b of robot r (0 or 1). The 180 deg turn is written exactly (no sin(pi)).
template <typename Scalar>
Transform<Scalar> robotBase(int robot) {
  Transform<Scalar> w_T_b;
  if (robot == 1) {
    w_T_b.R.diagonal() << Scalar(-1), Scalar(-1), Scalar(1);
    w_T_b.p = Vec3<Scalar>(Scalar(kRobot2BaseX), Scalar(0), Scalar(0));
  }
  return w_T_b;
}

/// The ready pose q_ready = q_mpb [rad].
template <typename Scalar, typename Model = PandaModel>
JointVector<Scalar, Model> readyPose() {
  JointVector<Scalar, Model> q;
  for (int i = 0; i < Model::kDof; ++i) q(i) = Scalar(Model::kQReady[static_cast<std::size_t>(i)]);
  return q;
}

/// w_T_ee of robot r at joint positions q.
template <typename Scalar, typename Model = PandaModel>
Transform<Scalar> worldTcp(int robot, const JointVector<Scalar, Model>& q) {
  KinematicsData<Scalar, Model> data;
  forwardKinematics(data, q);
  return robotBase<Scalar>(robot) * data.tcp;
}

/// w_T_obj at the start: midway between the TCPs at the ready pose, oriented
/// as robot 1's TCP. It is also the paper's transport goal (a constant pose
/// equal to the object's initial tension-free pose).
template <typename Scalar, typename Model = PandaModel>
Transform<Scalar> initialObjectPose() {
  const JointVector<Scalar, Model> q = readyPose<Scalar, Model>();
  const Transform<Scalar> ee1 = worldTcp<Scalar, Model>(0, q);
  const Transform<Scalar> ee2 = worldTcp<Scalar, Model>(1, q);
  Transform<Scalar> w_T_obj;
  w_T_obj.R = ee1.R;
  w_T_obj.p = Scalar(0.5) * (ee1.p + ee2.p);
  return w_T_obj;
}

/// ee_T_obj of robot r: the grasp that holds the object at initialObjectPose.
template <typename Scalar, typename Model = PandaModel>
Transform<Scalar> grasp(int robot) {
  return worldTcp<Scalar, Model>(robot, readyPose<Scalar, Model>()).inverse() *
         initialObjectPose<Scalar, Model>();
}

/// Robot 1's kinematics at the ready pose: what the first target image checks.
template <typename Scalar, typename Model = PandaModel>
struct KinematicsSample {
  Transform<Scalar> b_T_ee;                  ///< TCP pose in the base
  std::array<Vec3<Scalar>, kPoiCount> pois;  ///< base-frame POI positions [m]
  Jacobian<Scalar, Model> J_obj;             ///< 6 x kDof object Jacobian
  static constexpr std::size_t kValueCount = 12 + 3 * kPoiCount + 6 * Model::kDof;
};

template <typename Scalar, typename Model = PandaModel>
void computeKinematicsSample(KinematicsSample<Scalar, Model>& out) {
  KinematicsData<Scalar, Model> data;
  forwardKinematics(data, readyPose<Scalar, Model>());
  const Transform<Scalar> ee_T_obj = grasp<Scalar, Model>(0);
  out.b_T_ee = data.tcp;
  for (std::size_t i = 0; i < kAllPois.size(); ++i) {
    out.pois[i] = poiPosition(data, ee_T_obj, kAllPois[i]);
  }
  objectJacobian(data, ee_T_obj, out.J_obj);
}

/// Flattens a sample (position, row-major rotation, POIs, row-major J_obj)
/// into values[0 .. kValueCount).
template <typename Scalar, typename Model, typename Out>
void flatten(const KinematicsSample<Scalar, Model>& s, Out* values) {
  std::size_t k = 0;
  for (int i = 0; i < 3; ++i) values[k++] = Out(s.b_T_ee.p(i));
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) values[k++] = Out(s.b_T_ee.R(r, c));
  for (const auto& p : s.pois)
    for (int i = 0; i < 3; ++i) values[k++] = Out(p(i));
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < Model::kDof; ++c) values[k++] = Out(s.J_obj(r, c));
}

}  // namespace coop::targets
