#pragma once
// What a coordinated cycle's results must satisfy whatever the arm, for
// images of a model without host reference values: finite joints inside the
// model's position limits, and how closely GroupOptim holds the agreed pose.

#include <cmath>
#include <cstddef>

#include "coop/targets/coordinated_cycle.hpp"

namespace coop::targets {

/// LocalOptim's q_d0 and GroupOptim's q_d are finite and inside
/// [Model::kQMin, Model::kQMax] as the planner holds them: in its Scalar (a
/// float limit is the double one rounded, up to 1.2e-7 rad beyond it).
template <typename Scalar, typename Model>
bool jointsInsideLimits(const CycleState<Scalar, Model>& s) {
  for (int i = 0; i < Model::kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double lo = double(Scalar(Model::kQMin[k]));
    const double hi = double(Scalar(Model::kQMax[k]));
    for (const double q : {double(s.local.q_d0(i)), double(s.group.q_d(i))}) {
      if (!std::isfinite(q) || q < lo || q > hi) return false;
    }
  }
  return true;
}

/// |p(object at q_d) - p(agreed object pose)| [m] after GroupOptim.
template <typename Scalar, typename Model>
double heldPoseError(const CycleState<Scalar, Model>& s) {
  return double((s.group.w_T_obj.p - s.w_T_obj_d.p).norm());
}

}  // namespace coop::targets
