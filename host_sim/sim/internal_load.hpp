#pragma once
// Internal load on an object held by two grasps, by the virtual linkage
// model (Williams and Khatib 1993, the paper's Fig. 5/6). With f_i, m_i the
// force and the moment (about its grasp point p_i) that hand i applies to the
// object, and e = (p_2 - p_1) / |p_2 - p_1|:
//   tension          t     = (f_2 - f_1) . e / 2   (positive pulls the object apart)
//   internal moment  m_int = (m_1 - m_2) / 2
// both reported in the object frame (the paper plots t along X and m_int
// about Y). The rest of the two wrenches carries the object (its weight and
// acceleration) and loads nothing.
//
// Three or more grasps (our extension, which gives the two formulas above
// for two): a virtual link between every pair of grasps, tension t_ij
// pulling grasp j along +e_ij and grasp i along -e_ij; the tensions are the
// least-squares fit of f_i - F/N (F the grasps' resultant force) by the
// links' forces, and the internal moment of grasp i is m_i - mean(m). The
// load reports the tension of largest magnitude and the internal moment of
// largest norm.

#include <vector>

#include "coop/kinematics/transform.hpp"
#include "world.hpp"

namespace coop::sim {

struct InternalLoad {
  double tension = 0.0;                        ///< [N], along the grasp line
  Vec3<double> moment = Vec3<double>::Zero();  ///< m_int in the object frame [Nm]
};

/// w_R_obj: the object frame's orientation in the world.
InternalLoad internalLoad(const Wrench& hand1, const Wrench& hand2, const Mat3<double>& w_R_obj);

/// Any number (>= 2) of grasps; two give internalLoad(hands[0], hands[1], ...).
InternalLoad internalLoad(const std::vector<Wrench>& hands, const Mat3<double>& w_R_obj);

}  // namespace coop::sim
