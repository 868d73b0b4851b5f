#pragma once
// The planner parameter sets the bench compares, shared by its parts.

#include "coop/planner.hpp"

namespace coop::bench {

/// The smooth obstacle law (a potential exists: potential.hpp) with the Euler
/// loop over `horizon` seconds.
inline Params<double> smoothParams(double horizon) {
  Params<double> p = paperParams<double>();
  p.obstacle_law = ObstacleLaw::kSmooth;
  p.T_itr = horizon;
  return p;
}

/// The default preset: the smooth law with the fast solver (its default
/// iteration cap).
inline Params<double> fastParams() { return Params<double>{}; }

/// The fast solver stopping once its residual (|b|, or the KKT residual of
/// GroupOptim's Newton phase) is below kFastEarlyExit, LocalOptim also after
/// a full Newton step shorter than kFastExitStepRatio times it: how a user
/// who wants the peers' accuracy (1e-6 rad) and no more runs it.
inline constexpr double kFastEarlyExit = 1e-7;
inline Params<double> fastEarlyExitParams() {
  Params<double> p = fastParams();
  p.early_exit_qdot = kFastEarlyExit;
  return p;
}

}  // namespace coop::bench
