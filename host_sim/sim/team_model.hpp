#pragma once
// The simulator's MuJoCo model, generated as MJCF text from the kinematics
// library's constants (DH table, flange and TCP, limits: one source of truth)
// and each arm's inertials (arm_traits.hpp: panda_inertials.hpp,
// iiwa14_inertials.hpp). A team mixes models (a Panda beside an iiwa 14).
//
// Per robot r (1-based): bodies rR_link1..rR_link7 (body k = DH frame k: its
// pose in the parent is RotX(alpha) TransX(a) TransZ(d), the hinge turns about
// its z, since RotZ(theta) and TransZ(d) commute), rR_hand (frame = the TCP),
// joints rR_j1..rR_j7, sites rR_elbow and rR_wrist (the model's POI frames:
// the Panda's 4 and 7, the iiwa's 4 and 6), rR_tcp
// and rR_object (the object frame as this robot's grasp puts it). Capsules
// along the links are both the visual and the collision geometry.
//
// The object is a free body tree rooted at body "object": the rigid steel
// stud (one box; held by three or more robots, one bar of the stud's section
// from the centre to each grasp, rigidly joined), or the elastic tube (a chain of capsules joined
// by stiff, damped hinges and a slide, so it bends and stretches). Weld constraints "grasp1",
// "grasp2", ... tie each hand's TCP to it. A kinematic (mocap) stick crosses the XZ plane (its axis
// along world y).
//
// Contacts: only stick <-> robot or object (the arms, the hands and the
// object never collide with one another; the floor only stops laser rays).

#include <string>
#include <vector>

#include "arm_model.hpp"
#include "coop/kinematics/forward_kinematics.hpp"
#include "coop/planner/robot_setup.hpp"

namespace coop::sim {

/// kNone: the arms alone (nothing held), for the controller tests.
enum class ObjectKind { kStud, kTube, kNone };

const char* toString(ObjectKind kind);

/// The rigid stud: a steel box [m, kg].
struct StudSpec {
  double length = 0.44;
  double width = 0.02;
  double height = 0.04;
  double mass = 0.35;
};

/// The elastic tube between the two grasps.
struct TubeSpec {
  int segments = 8;
  double radius = 0.012;            ///< [m]
  double mass = 0.2;                ///< whole tube [kg]
  double bend_stiffness = 3.0;      ///< per joint [Nm/rad]
  double bend_damping = 0.05;       ///< [Nm s/rad]
  double stretch_stiffness = 1500;  ///< per joint [N/m]
  double stretch_damping = 5.0;     ///< [N s/m]
};

struct TeamLayout {
  std::vector<RobotSetup<double>> robots;    ///< base and grasp of each robot
  std::vector<ArmModel> models;              ///< each robot's arm
  std::vector<JointVector<double>> q_start;  ///< each robot's initial q (its q_mpb)
  Transform<double> w_T_obj;                 ///< the object frame at q_start
  ObjectKind object = ObjectKind::kStud;
  StudSpec stud;
  TubeSpec tube;
  double stick_radius = 0.02;     ///< [m]
  double stick_length = 0.6;      ///< [m], along world y
  double link_radius = 0.06;      ///< arm capsules [m]
  double hand_radius = 0.04;      ///< hand capsule [m]
  double weld_timeconst = 0.004;  ///< weld solref time constant [s] (>= 2 physics steps)
};

/// The paper's set-up (two Pandas, shared/DESIGN.md) holding `object`.
TeamLayout paperLayout(ObjectKind object);

/// A team of these arms around the object (robot 1 first): the bases stand
/// on the circle of paperTeam (the paper's line for two), and the object
/// where the all-Panda team of that size holds it; each robot grasps it at
/// the point a Panda would, its base moved along its own radius (and, by
/// the millimetre the TCP heights differ, in z) so that its TCP is there at
/// its own q_mpb. An all-Panda team is paperTeam's exactly (two Pandas:
/// paperLayout, bit for bit).
TeamLayout teamLayout(const std::vector<ArmModel>& team, ObjectKind object);

/// Robot r's TCP in its base frame at its start pose (its model's kinematics).
Transform<double> startTcp(const TeamLayout& layout, std::size_t robot);

/// MJCF text of the whole scene; throws std::invalid_argument for a layout
/// it cannot build (no robots, a tube not held by exactly two).
std::string teamMjcf(const TeamLayout& layout);

}  // namespace coop::sim
