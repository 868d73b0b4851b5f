#pragma once
// The dynamic parameters of one rigid link, as the arms' inertial headers
// (panda_inertials.hpp, iiwa14_inertials.hpp) list them.

#include <array>

namespace coop::sim {

struct LinkInertial {
  double mass;                    ///< [kg]
  std::array<double, 3> com;      ///< centre of mass in the link frame [m]
  std::array<double, 6> inertia;  ///< about the COM, link frame: Ixx Iyy Izz Ixy Ixz Iyz [kg m^2]
};

}  // namespace coop::sim
