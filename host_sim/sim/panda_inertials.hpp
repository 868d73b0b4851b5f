#pragma once
// The Panda's identified dynamic parameters (Gaz, Cognetti, Oliva, Robuffo
// Giordano, De Luca, RA-L 2019; the numbers of franka_ros and MuJoCo
// Menagerie), as listed in shared/panda_inertials.md. Link k is DH frame k.

#include <array>

#include "link_inertial.hpp"

namespace coop::sim {

/// Links 1..7 (index 0 is link 1).
inline constexpr std::array<LinkInertial, 7> kPandaLinks{{
    {4.970684,
     {0.003875, 0.002081, -0.04762},
     {0.70337, 0.70661, 0.009117, -1.39e-4, 6.772e-3, 0.019169}},
    {0.646926,
     {-0.003141, -0.02872, 0.003495},
     {7.962e-3, 0.02811, 0.025995, -3.925e-3, 0.010254, 7.04e-4}},
    {3.228604,
     {0.027518, 0.039252, -0.066502},
     {0.037242, 0.036155, 0.01083, -4.761e-3, -0.011396, -0.012805}},
    {3.587895,
     {-0.05317, 0.104419, 0.027454},
     {0.025853, 0.019552, 0.028323, 7.796e-3, -1.332e-3, 8.641e-3}},
    {1.225946,
     {-0.011953, 0.041065, -0.038437},
     {0.035549, 0.029474, 8.627e-3, -2.117e-3, -4.037e-3, 2.29e-4}},
    {1.666555,
     {0.060149, -0.014117, -0.010517},
     {1.964e-3, 4.354e-3, 5.433e-3, 1.09e-4, -1.158e-3, 3.41e-4}},
    {0.735522,
     {0.010517, -0.004252, 0.061597},
     {0.012516, 0.010027, 4.815e-3, -4.28e-4, -1.196e-3, -7.41e-4}},
}};

/// Franka Hand (fingers included: 0.73 + 2 x 0.015 kg), COM and inertia in the flange frame.
inline constexpr LinkInertial kPandaHand{
    0.76, {-0.01, 0.0, 0.03}, {0.001, 0.0025, 0.0017, 0, 0, 0}};

/// Joint damping and rotor armature of a simulation without friction
/// (shared/panda_inertials.md, as MuJoCo Menagerie's Panda).
inline constexpr double kJointDamping = 1.0;   ///< [Nm s/rad]
inline constexpr double kJointArmature = 0.1;  ///< [kg m^2]

}  // namespace coop::sim
