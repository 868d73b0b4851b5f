#pragma once
// The object frame the kinematics tests put off the TCP: rotated and offset
// about every axis, so that no term of a Jacobian or its derivatives
// vanishes by symmetry.

#include "coop/kinematics/so3.hpp"
#include "coop/kinematics/transform.hpp"

namespace coop::test {

inline Transform<double> testGrasp() {
  Transform<double> ee_T_obj;
  ee_T_obj.R = expSO3(Vec3<double>(0.3, -0.2, 0.5));
  ee_T_obj.p = Vec3<double>(0.17, 0.02, -0.05);
  return ee_T_obj;
}

}  // namespace coop::test
