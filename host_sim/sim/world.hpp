#pragma once
// The MuJoCo world of a team (model and data of team_model.hpp's MJCF): arm
// states and torques, the stick, the grasp wrenches, contacts and rays.
// One physics step is split as MuJoCo's mj_step1 / mj_step2 so that the
// controllers read the state (and the arm's own bias forces) of this step
// before they set its torques.

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

#include "coop/kinematics/forward_kinematics.hpp"
#include "coop/kinematics/points_of_interest.hpp"
#include "team_model.hpp"

namespace coop::sim {

/// A wrench [N, Nm] in the world frame, the moment about `at`.
struct Wrench {
  Vec3<double> force = Vec3<double>::Zero();
  Vec3<double> moment = Vec3<double>::Zero();
  Vec3<double> at = Vec3<double>::Zero();
};

class World {
 public:
  /// Loads the MJCF file written from `layout`; throws SimError with
  /// MuJoCo's message when the model is refused. Arm r starts at layout.q_start[r].
  World(const std::string& mjcf_path, const TeamLayout& layout);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  int robotCount() const { return static_cast<int>(arms_.size()); }
  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }

  /// Places robot r's arm at q at rest and recomputes the kinematics
  /// (positions and sites; no physics step): for model checks.
  void placeArm(int robot, const JointVector<double>& q);

  JointVector<double> q(int robot) const;
  JointVector<double> qdot(int robot) const;
  /// The arm's own bias forces (gravity and Coriolis of its links and hand)
  /// at this step's state: valid after stepBegin(). The object is a separate
  /// body held by the welds, so its weight is not in it.
  JointVector<double> armBias(int robot) const;

  void stepBegin();  ///< mj_step1: positions, velocities, bias forces
  void setTorque(int robot, const JointVector<double>& tau);
  void stepEnd();  ///< mj_step2: forces, constraints, integration

  /// Moves the (kinematic) stick's axis to cross the XZ plane at p.
  void setStick(const Vec3<double>& p);
  Vec3<double> stick() const;
  double stickRadius() const { return stick_radius_; }

  /// A POI of robot r in the world, from the simulated bodies (sites).
  Vec3<double> poi(int robot, Poi poi) const;
  Transform<double> tcp(int robot) const;
  /// The object's root body frame (the stud; the tube's first segment;
  /// identity when nothing is held).
  Transform<double> objectRoot() const;
  /// The wrench robot r's hand applies to the object at its grasp (TCP), from
  /// the weld's constraint forces of the last step (exact: J^T f of that
  /// weld's rows on the object's free-joint coordinates).
  Wrench graspWrench(int robot) const;
  /// Contacts between the stick and any robot or object geometry now.
  int stickContacts() const;
  /// The tube's node positions (segment origins) in the world; empty for the stud.
  std::vector<Vec3<double>> tubeNodes() const;

  /// Distance along the unit direction dir from p to the first geometry hit
  /// (the floor included) [m]; +inf when nothing is hit.
  double castRay(const Vec3<double>& p, const Vec3<double>& dir) const;

  const mjModel* model() const { return model_; }
  const mjData* data() const { return data_; }

 private:
  struct Arm {
    std::array<int, 7> qpos{};  ///< qpos addresses of joints 1..7
    std::array<int, 7> dof{};   ///< dof addresses
    int site_elbow = -1, site_wrist = -1, site_tcp = -1, site_object = -1;
    int weld = -1;
  };
  int id(int type, const std::string& name) const;

  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  std::vector<Arm> arms_;
  int object_body_ = -1;
  int object_dof_ = -1;
  int stick_mocap_ = -1;
  int stick_geom_ = -1;
  double stick_radius_ = 0.0;
  std::vector<int> tube_sites_;
};

}  // namespace coop::sim
