#pragma once
// NLopt on coop's problems: LocalOptim's potential (potential.hpp) with the
// joint limits as bounds, and GroupOptim's NLP (group_problem.hpp) with
// LD_SLSQP and Eq. (11) as 6 equality constraints. Both from q_now, with
// tight tolerances (xtol_abs 1e-12, the evaluation cap of kNloptMaxEvaluations),
// tracked and stopped by the accuracy protocol of peer_run.hpp.

#include <string>

#include "peer_run.hpp"
#include "potential.hpp"

namespace coop::bench {

inline constexpr int kNloptMaxEvaluations = 100000;

/// algorithm: "LD_SLSQP", "LD_LBFGS", "LN_BOBYQA" or "LN_COBYLA".
PeerRun nloptMinimise(const PotentialProblem& problem, const std::string& algorithm,
                      const JointVector<double>& q_now, const PeerStop& stop);

/// LD_SLSQP on GroupOptim's NLP; `problem` from makeGroupProblem.
PeerRun nloptGroupSlsqp(const PotentialProblem& problem, const JointVector<double>& q_now,
                        const PeerStop& stop);

}  // namespace coop::bench
