#pragma once
// The paper's two-arm set-up (Sec. 5; coop/planner/paper_setup.hpp), as the
// target test images, the host tool that computes their reference values and
// the tests that compare them use it: robot 1 at the world origin, robot 2 at
// (0.956, 0, 0) turned 180 deg about z, both at the ready pose, the object
// frame world-aligned midway between the two TCPs. Heap-free; Scalar is float
// or double.

#include <array>
#include <cstddef>

#include "coop/kinematics.hpp"
#include "coop/planner/paper_setup.hpp"

namespace coop::targets {

inline constexpr int kRobotCount = 2;

/// w_T_b of robot r (0 or 1): the planner's paperBase for a team of two.
template <typename Scalar>
Transform<Scalar> robotBase(int robot) {
  return paperBase<Scalar>(robot, kRobotCount);
}

/// The ready pose q_ready = q_mpb [rad].
template <typename Scalar, typename Model = PandaModel>
JointVector<Scalar, Model> readyPose() {
  JointVector<Scalar, Model> q;
  for (int i = 0; i < Model::kDof; ++i) q(i) = Scalar(Model::kQReady[static_cast<std::size_t>(i)]);
  return q;
}

/// w_T_obj at the start (the planner's paperTeam: world-aligned, midway
/// between the TCPs at the ready pose). It is also the paper's transport goal
/// (a constant pose equal to the object's initial tension-free pose).
template <typename Scalar, typename Model = PandaModel>
Transform<Scalar> initialObjectPose() {
  std::array<RobotSetup<Scalar>, kRobotCount> robots;
  Transform<Scalar> w_T_obj;
  paperTeam<Scalar, Model>(kRobotCount, robots, w_T_obj);
  return w_T_obj;
}

/// ee_T_obj of robot r: the grasp that holds the object at initialObjectPose.
template <typename Scalar, typename Model = PandaModel>
Transform<Scalar> grasp(int robot) {
  std::array<RobotSetup<Scalar>, kRobotCount> robots;
  Transform<Scalar> w_T_obj;
  paperTeam<Scalar, Model>(kRobotCount, robots, w_T_obj);
  return robots[static_cast<std::size_t>(robot)].ee_T_obj;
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
