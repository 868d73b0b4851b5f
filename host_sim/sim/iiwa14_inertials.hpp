#pragma once
// The KUKA LBR iiwa 14 R820's dynamic parameters: a documented estimate.
// KUKA publishes no identified inertials. The links are those of the
// iiwa_stack URDF (IFL-CAMP/iiwa_stack, iiwa_description/urdf/iiwa14.xacro,
// said to come from KUKA's CAD data): masses 4, 4, 3, 2.7, 1.7, 1.8, 0.3 kg,
// COM and principal moments as listed there, moved from the URDF's link
// frames into this project's DH frames (link k = DH frame k of Iiwa14Model;
// at q = 0 the URDF's link frame k and our frame k share their z axis, their
// origins differ by an offset along it and, for links 2 and 5, their x and y
// axes by a half turn about it). The arm's weight and its gravity torques are
// checked against a hand computation in tests/sim/test_sim_model.cpp.
//
// The gripper: a Robotiq 2F-85 (0.925 kg, Robotiq's data sheet), COM 0.06 m
// beyond the media flange, inertia of a solid cylinder of radius 0.04 m and
// height 0.12 m (an estimate).

#include <array>

#include "link_inertial.hpp"

namespace coop::sim {

/// Links 1..7 (index 0 is link 1), in the DH frames of Iiwa14Model.
inline constexpr std::array<LinkInertial, 7> kIiwa14Links{{
    {4.0, {0.0, -0.03, -0.0825}, {0.1, 0.09, 0.02, 0, 0, 0}},
    {4.0, {-0.0003, -0.059, 0.042}, {0.05, 0.018, 0.044, 0, 0, 0}},
    {3.0, {0.0, 0.03, -0.0855}, {0.08, 0.075, 0.01, 0, 0, 0}},
    {2.7, {0.0, 0.067, 0.034}, {0.03, 0.01, 0.029, 0, 0, 0}},
    {1.7, {-0.0001, -0.021, -0.1395}, {0.02, 0.018, 0.005, 0, 0, 0}},
    {1.8, {0.0, -0.0006, 0.0004}, {0.005, 0.0036, 0.0047, 0, 0, 0}},
    {0.3, {0.0, 0.0, 0.101}, {0.001, 0.001, 0.001, 0, 0, 0}},
}};

/// The gripper, COM and inertia in the media flange frame.
inline constexpr LinkInertial kIiwa14Gripper{
    0.925, {0.0, 0.0, 0.06}, {0.00148, 0.00148, 0.00074, 0, 0, 0}};

}  // namespace coop::sim
