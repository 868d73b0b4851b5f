#pragma once
// Ceres (GradientProblemSolver, line search) on LocalOptim's potential
// (potential.hpp) with coop's analytic gradient, from q_now. A GradientProblem
// has no bounds: the potential's limit term (quadratic beyond the margin,
// growing on past the limit) is the only thing that keeps the iterates in;
// PeerRun::limit_excess reports how far any evaluated point went beyond a
// limit, and the returned point is not clamped. Ceres headers stay in
// ceres_peer.cpp (they are heavy).

#include "peer_run.hpp"
#include "potential.hpp"

namespace coop::bench {

enum class CeresDirection { kBfgs, kLbfgs };

/// Tight tolerances (gradient, parameter 1e-14, function 0, 10000 iterations),
/// Wolfe line search, tracked and stopped by the protocol of peer_run.hpp.
PeerRun ceresMinimise(const PotentialProblem& problem, CeresDirection direction,
                      const JointVector<double>& q_now, const PeerStop& stop);

}  // namespace coop::bench
