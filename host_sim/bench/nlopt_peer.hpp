#pragma once
// The position-level problem solved directly with NLopt: minimise the
// potential of potential.hpp with the joint limits as bounds, from q_now.

#include <string>

#include "potential.hpp"

namespace coop::bench {

struct NloptRun {
  JointVector<double> q = JointVector<double>::Zero();
  int evaluations = 0;
  int result = 0;  ///< nlopt::result (negative: failure; roundoff counts as success here)
};

/// algorithm: "LD_SLSQP", "LD_LBFGS", "LN_BOBYQA" or "LN_COBYLA"; stops when
/// a step changes every joint by less than xtol_abs [rad].
NloptRun nloptMinimise(const PotentialProblem& problem, const std::string& algorithm,
                       const JointVector<double>& q_now, double xtol_abs);

}  // namespace coop::bench
