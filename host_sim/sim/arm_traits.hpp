#pragma once
// What the simulator needs of an arm beyond its kinematics (the model type):
// inertials, joint torque limits, the joint impedance gains its controller
// runs with, and the capsules that draw it. One specialisation per model.

#include <array>

#include "coop/kinematics/iiwa14_model.hpp"
#include "coop/kinematics/panda_model.hpp"
#include "coop/planner/joint_pd.hpp"
#include "iiwa14_inertials.hpp"
#include "panda_inertials.hpp"

namespace coop::sim {

template <typename Model>
struct ArmTraits;

template <>
struct ArmTraits<PandaModel> {
  static constexpr const std::array<LinkInertial, 7>& kLinks = kPandaLinks;
  static constexpr const LinkInertial& kHand = kPandaHand;  ///< in the flange frame
  /// Franka's data sheet [Nm] (the firmware's kPandaTauMax).
  static constexpr const std::array<double, 7>& kTauMax = kPandaTauMax;
  /// Franka's joint impedance example (the firmware's frankaExampleGains).
  static constexpr std::array<double, 7> kKp{600, 600, 600, 600, 250, 150, 50};
  static constexpr std::array<double, 7> kKd{50, 50, 50, 50, 30, 25, 15};
  /// The capsules' radii relative to TeamLayout's (0.06 m upper arm, 0.85 of
  /// it from link 5 on).
  static constexpr double kLinkRadiusScale = 1.0;
};

template <>
struct ArmTraits<Iiwa14Model> {
  static constexpr const std::array<LinkInertial, 7>& kLinks = kIiwa14Links;
  static constexpr const LinkInertial& kHand = kIiwa14Gripper;
  /// KUKA's data sheet, LBR iiwa 14 R820, maximum torques A1..A7 [Nm].
  static constexpr std::array<double, 7> kTauMax{320, 320, 176, 176, 110, 40, 40};
  /// KUKA's joint impedance is set by the user (up to 5000 Nm/rad per axis).
  /// Our first choice: the Panda's example gains, scaled up for the iiwa's
  /// heavier links (checked by the step and hold tests in
  /// tests/sim/test_sim_control.cpp).
  static constexpr std::array<double, 7> kKp{1500, 1500, 1500, 1500, 500, 300, 100};
  static constexpr std::array<double, 7> kKd{125, 125, 125, 125, 60, 50, 30};
  static constexpr double kLinkRadiusScale = 7.0 / 6.0;  ///< 0.07 m upper arm
};

}  // namespace coop::sim
