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
  /// Franka's joint impedance example (the firmware's frankaExampleGains).
  static constexpr std::array<double, 7> kKp{600, 600, 600, 600, 250, 150, 50};
  static constexpr std::array<double, 7> kKd{50, 50, 50, 50, 30, 25, 15};
  /// The share of the speed and acceleration limits the reference
  /// interpolator may use (ReferenceInterpolator's default).
  static constexpr double kInterpolatorLimitScale = 0.95;
  /// The capsules' radii relative to TeamLayout's (0.06 m upper arm, 0.85 of
  /// it from link 5 on).
  static constexpr double kLinkRadiusScale = 1.0;
};

template <>
struct ArmTraits<Iiwa14Model> {
  static constexpr const std::array<LinkInertial, 7>& kLinks = kIiwa14Links;
  static constexpr const LinkInertial& kHand = kIiwa14Gripper;
  /// KUKA's joint impedance (stiffness, damping) is set by the user.
  /// Our choice: the Panda's example gains scaled by the ratio of the two
  /// arms' joint-space inertias at their q_mpb (the diagonal of MuJoCo's
  /// mass matrix of the generated models, armature included: Panda 0.63,
  /// 1.65, 1.09, 1.06, 0.144, 0.154, 0.107; iiwa 1.65, 3.03, 0.74, 0.80,
  /// 0.148, 0.142, 0.102 kg m^2), stiffness and damping alike, so that both
  /// arms track with the same bandwidth sqrt(k/I) and damping ratio (a team's
  /// arms must lag their references alike): A1 x2.5, A2 x1.8; A3..A7 within
  /// 30 % of the Panda's inertias keep the Panda's gains (the step and hold
  /// tests in tests/sim/test_sim_control.cpp).
  static constexpr std::array<double, 7> kKp{1500, 1100, 600, 600, 250, 150, 50};
  static constexpr std::array<double, 7> kKd{125, 90, 50, 50, 30, 25, 15};
  /// With these gains the tracked A4 overshoots a fast reference by up to
  /// 11 % of its speed limit where the other joints decelerate (the step test,
  /// tests/sim/test_sim_control.cpp): its references keep that margin.
  static constexpr double kInterpolatorLimitScale = 0.85;
  static constexpr double kLinkRadiusScale = 7.0 / 6.0;  ///< 0.07 m upper arm
};

}  // namespace coop::sim
