#pragma once
// The KUKA LBR iiwa 14 R820 as a compile-time model, the same kind of struct
// as PandaModel: another arm for the same templates.
//
// Geometry: KUKA's data sheet "LBR iiwa 7 R800, LBR iiwa 14 R820" (2016),
// dimension drawing of the iiwa 14: base to shoulder (axis A2) 360 mm,
// shoulder to elbow (A4) 420 mm, elbow to wrist (A6) 400 mm, wrist to the
// media flange 126 mm; all axes intersect pairwise (every DH a is 0). The
// table is in modified (Craig) DH, the convention of PandaModel, with q = 0
// the arm stretched upright and each joint turning the way KUKA's positive
// axis direction does: A1, A3, A5, A7 about the base's z when stretched,
// A2 and A6 about +y, A4 about -y.
//
// Limits: the same data sheet (position: A1, A3, A5 +-170 deg, A2, A4, A6
// +-120 deg, A7 +-175 deg; speed: 85, 85, 100, 75, 130, 135, 135 deg/s).
// KUKA publishes no acceleration limits: kQddotMax is our estimate, used
// only by the reference interpolator: of the Panda's order (10, 7.5, 10,
// 7.5, 15, 16, 16 rad/s^2) and far below what the torque limits allow
// against the arm's own inertia (tau_max / M_jj at q_mpb is 105 rad/s^2 or
// more on every joint, gravity included within the margin). A third of the
// Panda's (the first estimate) made the iiwa late on the paper routine's
// fastest turn, and a team whose arms reach a reference at different times
// loads the object.
//
// Tool: a parallel gripper of the Robotiq 2F-85 class on the media flange,
// TCP 0.15 m beyond the flange on its z axis, no yaw (our choice; a real
// cell states its own).

#include <array>

#include "coop/kinematics/dh_row.hpp"

namespace coop {

struct Iiwa14Model {
  /// The name scenarios, flags and team files use for this model.
  static constexpr const char* kName = "iiwa14";
  static constexpr int kDof = 7;
  static constexpr double kPi = 3.14159265358979323846;
  static constexpr double kDeg = kPi / 180.0;

  static constexpr std::array<DhRow, kDof> kDh{{
      dhQuarterTurns(0.0, 0.360, 0),   // A1, frame 1 at the shoulder
      dhQuarterTurns(0.0, 0.0, -1),    // A2 about +y when stretched
      dhQuarterTurns(0.0, 0.420, 1),   // A3, frame 3 at the elbow
      dhQuarterTurns(0.0, 0.0, 1),     // A4 about -y when stretched
      dhQuarterTurns(0.0, 0.400, -1),  // A5, frame 5 at the wrist centre
      dhQuarterTurns(0.0, 0.0, -1),    // A6 about +y when stretched
      dhQuarterTurns(0.0, 0.0, 1),     // A7
  }};

  /// Flange = frame 7 * TransZ(kFlangeOffset) [m] (the media flange).
  static constexpr double kFlangeOffset = 0.126;
  /// TCP = flange * TransZ(kHandOffset) * RotZ(kHandYaw) (the gripper).
  static constexpr double kHandOffset = 0.150;
  static constexpr double kHandYaw = 0.0;
  static constexpr double kHandYawCos = 1.0;  ///< cos(kHandYaw)
  static constexpr double kHandYawSin = 0.0;  ///< sin(kHandYaw)

  /// Joint position limits [rad] and velocity limits [rad/s].
  static constexpr std::array<double, kDof> kQMin{
      -170 * kDeg, -120 * kDeg, -170 * kDeg, -120 * kDeg, -170 * kDeg, -120 * kDeg, -175 * kDeg};
  static constexpr std::array<double, kDof> kQMax{170 * kDeg, 120 * kDeg, 170 * kDeg, 120 * kDeg,
                                                  170 * kDeg, 120 * kDeg, 175 * kDeg};
  static constexpr std::array<double, kDof> kQdotMax{85 * kDeg,  85 * kDeg,  100 * kDeg, 75 * kDeg,
                                                     130 * kDeg, 135 * kDeg, 135 * kDeg};
  /// Acceleration limits [rad/s^2]: an estimate (see the file comment).
  static constexpr std::array<double, kDof> kQddotMax{10.0, 7.5, 10.0, 7.5, 15.0, 16.0, 16.0};
  /// Maximum joint torques A1..A7 [Nm] (KUKA's data sheet, LBR iiwa 14 R820).
  static constexpr std::array<double, kDof> kTauMax{320, 320, 176, 176, 110, 40, 40};

  /// q_mpb: the pose of largest manipulability sqrt(det(J J^T)) of the TCP
  /// Jacobian among the in-plane poses (A1 = A3 = A5 = A7 = 0) whose gripper
  /// points straight down with the TCP at the Panda's ready-pose height
  /// (0.487 m), so that both arms can hold one object level from the same
  /// floor (a grid search over A2 and A4, A6 = pi - A2 + A4 keeping the
  /// gripper vertical; sqrt(det) = 0.110 there, TCP 0.556 m in front of the
  /// base).
  static constexpr std::array<double, kDof> kQReady{0.0, 0.38, 0.0, -1.16, 0.0, kPi - 0.38 - 1.16,
                                                    0.0};

  /// DH frames whose origins are the elbow (A4's axis meets A3's) and wrist
  /// (the wrist centre, where A5, A6 and A7 meet) points of interest.
  static constexpr int kElbowFrame = 4;
  static constexpr int kWristFrame = 6;
};

}  // namespace coop
