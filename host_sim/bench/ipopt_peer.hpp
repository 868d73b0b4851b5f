#pragma once
// Ipopt on GroupOptim's NLP (group_problem.hpp): the objective's exact
// gradient, Eq. (11) as 6 equality constraints with their exact Jacobian
// (dense 6 x 7), the joint limits as bounds; the Hessian of the Lagrangian
// by Ipopt's limited-memory quasi-Newton (L-BFGS), not exact. Tight
// tolerance (tol 1e-12, 3000 iterations), tracked and stopped by the protocol
// of peer_run.hpp. The application (options, MUMPS) is made once and reused
// for every solve, as a user would; Ipopt headers stay in ipopt_peer.cpp.

#include <memory>

#include "peer_run.hpp"
#include "potential.hpp"

namespace coop::bench {

class IpoptGroupPeer {
 public:
  IpoptGroupPeer();
  ~IpoptGroupPeer();
  IpoptGroupPeer(const IpoptGroupPeer&) = delete;
  IpoptGroupPeer& operator=(const IpoptGroupPeer&) = delete;

  /// `problem` from makeGroupProblem.
  PeerRun solve(const PotentialProblem& problem, const JointVector<double>& q_now,
                const PeerStop& stop);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace coop::bench
