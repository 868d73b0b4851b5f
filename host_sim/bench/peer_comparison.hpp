#pragma once
// The equal-accuracy comparison of issue 18: coop and its peers on
// LocalOptim's potential and GroupOptim's constrained problem, every one from
// the scenario's q_now, every peer counted to the first point within 1e-6 rad
// of the reference (peer_run.hpp), on the named scenarios and random ones.
//
// The reference is coop's own Euler loop under the smooth law, run for 60 s
// (doubled up to 480 s until |qdot| < 1e-9 at its end); a scenario whose
// reference never gets there, or whose GroupOptim reference is damped (off
// the constraint: group_problem.hpp), is reported and left out of that kind's
// peer runs.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "peer_run.hpp"
#include "scenarios.hpp"

namespace coop::bench {

inline constexpr double kPeerTolerance = 1e-6;   ///< [rad] max-abs over the joints
inline constexpr double kStationaryQdot = 1e-9;  ///< [rad/s] the reference's |qdot|

enum class Kind { kLocal, kGroup };

struct Reference {
  JointVector<double> q = JointVector<double>::Zero();
  double horizon = 0;    ///< [s] of the Euler run
  double last_qdot = 0;  ///< |qdot| at its end [rad/s]
  bool damped = false;   ///< GroupOptim only
  bool usable() const { return last_qdot < kStationaryQdot && !damped; }
};

/// One solver on one scenario.
struct Row {
  std::string label;  ///< e.g. "Ceres BFGS"
  std::string key;    ///< benchmark name: peers/<key>/<scenario>
  Kind kind = Kind::kLocal;
  bool coop = false;
  PeerRun run;              ///< peers: the tight run (its own tolerances, tracked)
  double at_stop = 0;       ///< [rad] the timed run's result to the reference
  double own_distance = 0;  ///< [rad] the tight run's result to the reference
  int steps = 0;            ///< coop: convergence.steps
  Params<double> params;    ///< coop: the planner's parameters
};

struct ScenarioComparison {
  Scenario<double> scenario;
  bool random = false;
  Reference local, group;
  std::vector<Row> rows;
  double constraint_fd_error = 0;  ///< relative |dc/dq - central differences|, q_now and reference
};

/// The references and every solver's accuracy runs; false when a check of
/// the derivatives fails (the constraint Jacobian against central differences).
bool comparePeers(const std::vector<Scenario<double>>& named,
                  const std::vector<Scenario<double>>& random,
                  std::vector<ScenarioComparison>& out);

void printPeerComparison(const std::vector<ScenarioComparison>& all);

/// Google Benchmark runs peers/<key>/<scenario>: peers stopped at the
/// tolerance where they reach it (else their own stop), coop as it is.
void registerPeerBenchmarks(const std::vector<ScenarioComparison>& all);

/// The "peers" section of coop-bench's --report JSON.
nlohmann::json peerReport(const std::vector<ScenarioComparison>& all);

}  // namespace coop::bench
