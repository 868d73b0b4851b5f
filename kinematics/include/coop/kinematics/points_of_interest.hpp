#pragma once
// The points of interest (POIs) of DESIGN.md: object = origin of the object
// frame; gripper = TCP origin; wrist = origin of frame 7; elbow = origin of
// frame 4 (for the Panda; the model names the frames).

#include <array>
#include <cstdint>

#include "coop/kinematics/jacobian.hpp"

namespace coop {

enum class Poi : std::uint8_t { kObject = 0, kGripper = 1, kWrist = 2, kElbow = 3 };
inline constexpr int kPoiCount = 4;
inline constexpr std::array<Poi, kPoiCount> kAllPois{Poi::kObject, Poi::kGripper, Poi::kWrist,
                                                     Poi::kElbow};

constexpr const char* toString(Poi poi) {
  switch (poi) {
    case Poi::kObject:
      return "object";
    case Poi::kGripper:
      return "gripper";
    case Poi::kWrist:
      return "wrist";
    case Poi::kElbow:
      return "elbow";
  }
  return "unknown";
}

/// The last joint that moves a POI (its Jacobian columns after it are zero).
template <typename Model = PandaModel>
constexpr int poiLastJoint(Poi poi) {
  switch (poi) {
    case Poi::kObject:
    case Poi::kGripper:
      return Model::kDof;
    case Poi::kWrist:
      return Model::kWristFrame;
    case Poi::kElbow:
      return Model::kElbowFrame;
  }
  return Model::kDof;
}

/// Base-frame position of a POI. Precondition: forwardKinematics was called.
template <typename Scalar, typename Model>
Vec3<Scalar> poiPosition(const KinematicsData<Scalar, Model>& data,
                         const Transform<Scalar>& ee_T_obj, Poi poi) {
  switch (poi) {
    case Poi::kObject:
      return objectPose(data, ee_T_obj).p;
    case Poi::kGripper:
      return data.tcp.p;
    case Poi::kWrist:
      return data.frames[static_cast<std::size_t>(Model::kWristFrame)].p;
    case Poi::kElbow:
      return data.frames[static_cast<std::size_t>(Model::kElbowFrame)].p;
  }
  return data.tcp.p;
}

/// 3 x kDof translational Jacobian J_v of a POI.
template <typename Scalar, typename Model>
void poiLinearJacobian(const KinematicsData<Scalar, Model>& data, const Transform<Scalar>& ee_T_obj,
                       Poi poi, LinearJacobian<Scalar, Model>& Jv) {
  pointLinearJacobian(data, poiLastJoint<Model>(poi), poiPosition(data, ee_T_obj, poi), Jv);
}

}  // namespace coop
