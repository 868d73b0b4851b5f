#pragma once
// The planner parameter sets the bench compares, shared by its parts.

#include "coop/planner.hpp"

namespace coop::bench {

/// The smooth obstacle law (a potential exists: potential.hpp) with the Euler
/// loop over `horizon` seconds.
inline Params<double> smoothParams(double horizon) {
  Params<double> p;
  p.obstacle_law = ObstacleLaw::kSmooth;
  p.T_itr = horizon;
  return p;
}

/// The smooth law with the fast solver (its default iteration cap).
inline Params<double> fastParams() {
  Params<double> p = smoothParams(5.0);
  p.solver = Solver::kFast;
  return p;
}

}  // namespace coop::bench
