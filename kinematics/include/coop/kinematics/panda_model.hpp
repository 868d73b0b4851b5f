#pragma once
// The Franka Emika Panda as a compile-time model: modified (Craig) DH table,
// flange and TCP (Franka Hand) transforms, joint limits, frames of the points
// of interest. All values are those pinned in DESIGN.md. An algorithm takes
// the model as a template parameter, so another arm is another such struct.

#include <array>

#include "coop/kinematics/dh_row.hpp"

namespace coop {

struct PandaModel {
  /// The name scenarios, flags and team files use for this model.
  static constexpr const char* kName = "panda";
  static constexpr int kDof = 7;
  static constexpr double kPi = 3.14159265358979323846;

  static constexpr std::array<DhRow, kDof> kDh{{
      dhQuarterTurns(0.0, 0.333, 0),
      dhQuarterTurns(0.0, 0.0, -1),
      dhQuarterTurns(0.0, 0.316, 1),
      dhQuarterTurns(0.0825, 0.0, 1),
      dhQuarterTurns(-0.0825, 0.384, -1),
      dhQuarterTurns(0.0, 0.0, 1),
      dhQuarterTurns(0.088, 0.0, 1),
  }};

  /// Flange = frame 7 * TransZ(kFlangeOffset) [m].
  static constexpr double kFlangeOffset = 0.107;
  /// TCP = flange * TransZ(kHandOffset) * RotZ(kHandYaw) (Franka Hand).
  static constexpr double kHandOffset = 0.1034;
  static constexpr double kHandYaw = -kPi / 4.0;
  static constexpr double kHandYawCos = 0.70710678118654752440;   ///< cos(kHandYaw)
  static constexpr double kHandYawSin = -0.70710678118654752440;  ///< sin(kHandYaw)

  /// Joint position limits [rad] and velocity limits [rad/s].
  static constexpr std::array<double, kDof> kQMin{-2.8973, -1.7628, -2.8973, -3.0718,
                                                  -2.8973, -0.0175, -2.8973};
  static constexpr std::array<double, kDof> kQMax{2.8973, 1.7628, 2.8973, -0.0698,
                                                  2.8973, 3.7525, 2.8973};
  static constexpr std::array<double, kDof> kQdotMax{2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61};
  /// Acceleration limits [rad/s^2] (Franka's published figures).
  static constexpr std::array<double, kDof> kQddotMax{15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0};
  /// Joint torque limits [Nm] (Franka's data sheet): what an outgoing torque
  /// command is saturated to (jointPdTorque).
  static constexpr std::array<double, kDof> kTauMax{87, 87, 87, 87, 12, 12, 12};

  /// The ready pose of Franka's examples; the paper's q_mpb.
  static constexpr std::array<double, kDof> kQReady{0.0, -kPi / 4.0, 0.0,      -3.0 * kPi / 4.0,
                                                    0.0, kPi / 2.0,  kPi / 4.0};

  /// DH frames whose origins are the elbow and wrist points of interest.
  static constexpr int kElbowFrame = 4;
  static constexpr int kWristFrame = 7;
};

}  // namespace coop
