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

#include "coop/kinematics/transform.hpp"
#include "world.hpp"

namespace coop::sim {

struct InternalLoad {
  double tension = 0.0;                        ///< [N], along the grasp line
  Vec3<double> moment = Vec3<double>::Zero();  ///< m_int in the object frame [Nm]
};

/// w_R_obj: the object frame's orientation in the world.
InternalLoad internalLoad(const Wrench& hand1, const Wrench& hand2, const Mat3<double>& w_R_obj);

}  // namespace coop::sim
