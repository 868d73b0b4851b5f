#include "peer_comparison.hpp"

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "bench_params.hpp"
#include "ceres_peer.hpp"
#include "group_problem.hpp"
#include "ipopt_peer.hpp"
#include "nlopt_peer.hpp"

#include <benchmark/benchmark.h>

namespace coop::bench {

namespace {

using PeerFn = PeerRun (*)(const PotentialProblem&, const JointVector<double>&, const PeerStop&);

struct PeerSpec {
  const char* label;
  const char* key;
  Kind kind;
  bool named_only;  ///< derivative-free: too slow for the random set
  PeerFn run;
};

PeerRun nloptLbfgs(const PotentialProblem& p, const JointVector<double>& q, const PeerStop& s) {
  return nloptMinimise(p, "LD_LBFGS", q, s);
}
PeerRun nloptSlsqp(const PotentialProblem& p, const JointVector<double>& q, const PeerStop& s) {
  return nloptMinimise(p, "LD_SLSQP", q, s);
}
PeerRun nloptBobyqa(const PotentialProblem& p, const JointVector<double>& q, const PeerStop& s) {
  return nloptMinimise(p, "LN_BOBYQA", q, s);
}
PeerRun nloptCobyla(const PotentialProblem& p, const JointVector<double>& q, const PeerStop& s) {
  return nloptMinimise(p, "LN_COBYLA", q, s);
}
PeerRun ceresBfgs(const PotentialProblem& p, const JointVector<double>& q, const PeerStop& s) {
  return ceresMinimise(p, CeresDirection::kBfgs, q, s);
}
PeerRun ceresLbfgs(const PotentialProblem& p, const JointVector<double>& q, const PeerStop& s) {
  return ceresMinimise(p, CeresDirection::kLbfgs, q, s);
}
PeerRun ipopt(const PotentialProblem& p, const JointVector<double>& q, const PeerStop& s) {
  static IpoptGroupPeer peer;  // one application for every solve, as a user would keep it
  return peer.solve(p, q, s);
}

const PeerSpec kPeers[] = {
    {"NLopt LD_LBFGS", "nlopt_lbfgs", Kind::kLocal, false, nloptLbfgs},
    {"NLopt LD_SLSQP", "nlopt_slsqp", Kind::kLocal, false, nloptSlsqp},
    {"Ceres BFGS", "ceres_bfgs", Kind::kLocal, false, ceresBfgs},
    {"Ceres LBFGS", "ceres_lbfgs", Kind::kLocal, false, ceresLbfgs},
    {"NLopt LN_BOBYQA", "nlopt_bobyqa", Kind::kLocal, true, nloptBobyqa},
    {"NLopt LN_COBYLA", "nlopt_cobyla", Kind::kLocal, true, nloptCobyla},
    {"Ipopt (L-BFGS Hessian)", "ipopt", Kind::kGroup, false, ipopt},
    {"NLopt LD_SLSQP, Eq. (11) as equalities", "nlopt_slsqp_group", Kind::kGroup, false,
     nloptGroupSlsqp},
};

double distance(const JointVector<double>& a, const JointVector<double>& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

/// coop's result and steps for `kind` with `params`; NaN where the call fails.
JointVector<double> runCoop(const Scenario<double>& s, const Params<double>& params, Kind kind,
                            PlannerWorkspace<double>& ws, double& last_qdot, int& steps) {
  Status st = Status::kOk;
  JointVector<double> q;
  Convergence<double> conv;
  if (kind == Kind::kLocal) {
    LocalResult<double> out;
    st = localOptim(s.robot, params, ws, s.q_now, s.w_T_goal, s.obstacles, out);
    q = out.q_d0;
    conv = out.convergence;
  } else {
    GroupResult<double> out;
    st = groupOptim(s.robot, params, ws, s.q_now, s.w_T_goal, s.obstacles, out);
    q = out.q_d;
    conv = out.convergence;
  }
  if (st != Status::kOk) q.setConstant(std::numeric_limits<double>::quiet_NaN());
  last_qdot = st == Status::kOk ? conv.last_qdot : std::numeric_limits<double>::infinity();
  steps = conv.steps;
  return q;
}

/// Whether Alg. 2's 6x6 inverse is damped at q (sigma_min(J_obj) < damping_sigma):
/// GroupResult::damped tells whether any step was, not whether the end point is.
bool dampedAt(const Scenario<double>& s, const JointVector<double>& q) {
  KinematicsData<double> kin;
  forwardKinematics(kin, q);
  Jacobian<double> J;
  objectJacobian(kin, s.robot.ee_T_obj, J);
  const Mat6<double> G = J * J.transpose();
  const double sigma0 = Params<double>().damping_sigma;
  return Eigen::SelfAdjointEigenSolver<Mat6<double>>(G, Eigen::EigenvaluesOnly).eigenvalues()(0) <
         sigma0 * sigma0;
}

Reference reference(const Scenario<double>& s, Kind kind) {
  PlannerWorkspace<double> ws;
  Reference r;
  int steps = 0;
  for (double h = 60.0; h <= 480.0; h *= 2.0) {
    r.q = runCoop(s, smoothParams(h), kind, ws, r.last_qdot, steps);
    r.horizon = h;
    r.damped = kind == Kind::kGroup && dampedAt(s, r.q);
    if (r.last_qdot < kStationaryQdot || r.damped) break;
  }
  return r;
}

PotentialProblem problemFor(const Scenario<double>& s, Kind kind) {
  const Params<double> p = smoothParams(5.0);
  return kind == Kind::kLocal ? makePotentialProblem(s.robot, p, s.w_T_goal, s.obstacles)
                              : makeGroupProblem(s.robot, p, s.w_T_goal, s.obstacles);
}

Row peerRow(const PeerSpec& spec, const Scenario<double>& s, const Reference& ref) {
  Row r;
  r.label = spec.label;
  r.key = spec.key;
  r.kind = spec.kind;
  const PotentialProblem problem = problemFor(s, spec.kind);
  PeerStop stop{&ref.q, kPeerTolerance, false};
  r.run = spec.run(problem, s.q_now, stop);
  r.own_distance = distance(r.run.q, ref.q);
  r.at_stop = r.own_distance;
  if (r.run.reached()) {
    stop.stop_at_hit = true;
    r.at_stop = distance(spec.run(problem, s.q_now, stop).q, ref.q);
  }
  return r;
}

Row coopRow(const char* label, const char* key, Kind kind, const Params<double>& params,
            const Scenario<double>& s, const Reference& ref) {
  Row r;
  r.label = label;
  r.key = key;
  r.kind = kind;
  r.coop = true;
  r.params = params;
  PlannerWorkspace<double> ws;
  double last_qdot = 0;
  r.at_stop = distance(runCoop(s, params, kind, ws, last_qdot, r.steps), ref.q);
  r.own_distance = r.at_stop;
  return r;
}

double constraintFdError(const Scenario<double>& s, const JointVector<double>& q) {
  const PotentialProblem problem = problemFor(s, Kind::kGroup);
  Jacobian<double> J;
  (void)poseConstraint(problem, q, &J);
  return (poseConstraintFd(problem, q) - J).cwiseAbs().maxCoeff() /
         std::max(1.0, J.cwiseAbs().maxCoeff());
}

ScenarioComparison compare(const Scenario<double>& s, bool random) {
  ScenarioComparison c;
  c.scenario = s;
  c.random = random;
  c.local = reference(s, Kind::kLocal);
  c.group = reference(s, Kind::kGroup);
  c.constraint_fd_error = std::max(constraintFdError(s, s.q_now), constraintFdError(s, c.group.q));
  for (const Kind kind : {Kind::kLocal, Kind::kGroup}) {
    const Reference& ref = kind == Kind::kLocal ? c.local : c.group;
    if (!ref.usable()) continue;
    const bool local = kind == Kind::kLocal;
    c.rows.push_back(coopRow("coop paper preset (paperParams(): 500 Euler steps)",
                             local ? "coop_paper_local" : "coop_paper_group", kind,
                             paperParams<double>(), s, ref));
    c.rows.push_back(coopRow("coop default (Params{}: smooth law, fast solver)",
                             local ? "coop_fast_local" : "coop_fast_group", kind, fastParams(), s,
                             ref));
    c.rows.push_back(coopRow("coop default, early exit (early_exit_qdot = 1e-7)",
                             local ? "coop_fastexit_local" : "coop_fastexit_group", kind,
                             fastEarlyExitParams(), s, ref));
    for (const PeerSpec& spec : kPeers) {
      if (spec.kind == kind && !(random && spec.named_only))
        c.rows.push_back(peerRow(spec, s, ref));
    }
  }
  return c;
}

const PeerSpec& specFor(const std::string& key) {
  for (const PeerSpec& spec : kPeers) {
    if (key == spec.key) return spec;
  }
  return kPeers[0];  // unreachable: every peer row's key comes from kPeers
}

}  // namespace

bool comparePeers(const std::vector<Scenario<double>>& named,
                  const std::vector<Scenario<double>>& random,
                  std::vector<ScenarioComparison>& out) {
  bool ok = true;
  for (const auto& s : named) out.push_back(compare(s, false));
  for (const auto& s : random) out.push_back(compare(s, true));
  for (const auto& c : out) ok = ok && c.constraint_fd_error < 1e-6;
  return ok;
}

void printPeerComparison(const std::vector<ScenarioComparison>& all) {
  for (const auto& c : all) {
    std::printf(
        "peers on %s: reference local %.0f s |qdot| %.1e, group %.0f s |qdot| %.1e%s; "
        "|dc/dq - FD| rel %.1e\n",
        c.scenario.name.c_str(), c.local.horizon, c.local.last_qdot, c.group.horizon,
        c.group.last_qdot, c.group.damped ? " (damped)" : "", c.constraint_fd_error);
    for (const Row& r : c.rows) {
      std::printf(
          "  %-5s %-40s %6d evals to %.0e%s, at stop %.1e, own end %.1e, beyond limits %.1e\n",
          r.kind == Kind::kLocal ? "local" : "group", r.label.c_str(),
          r.coop ? r.steps : r.run.hit_evaluations, kPeerTolerance,
          r.coop || r.run.reached() ? "" : " (NOT reached)", r.at_stop, r.own_distance,
          r.run.limit_excess);
    }
  }
}

void registerPeerBenchmarks(const std::vector<ScenarioComparison>& all) {
  for (const auto& c : all) {
    const Scenario<double>& s = c.scenario;
    for (const Row& r : c.rows) {
      const std::string name = "peers/" + r.key + "/" + s.name;
      if (r.coop) {
        const Params<double> p = r.params;
        const Kind kind = r.kind;
        benchmark::RegisterBenchmark(name.c_str(), [s, p, kind](benchmark::State& st) {
          PlannerWorkspace<double> ws;
          double last_qdot = 0;
          int steps = 0;
          for (auto _ : st) {
            benchmark::DoNotOptimize(runCoop(s, p, kind, ws, last_qdot, steps));
          }
        });
        continue;
      }
      const PeerFn run = specFor(r.key).run;
      const PotentialProblem problem = problemFor(s, r.kind);
      const JointVector<double> ref = r.kind == Kind::kLocal ? c.local.q : c.group.q;
      const bool stop_at_hit = r.run.reached();
      benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& st) {
        const PeerStop stop{&ref, kPeerTolerance, stop_at_hit};
        for (auto _ : st) benchmark::DoNotOptimize(run(problem, s.q_now, stop));
      });
    }
  }
}

nlohmann::json peerReport(const std::vector<ScenarioComparison>& all) {
  nlohmann::json j;
  for (const auto& c : all) {
    nlohmann::json s = {{"random", c.random},
                        {"constraint_fd_error", c.constraint_fd_error},
                        {"local_reference",
                         {{"horizon", c.local.horizon},
                          {"last_qdot", c.local.last_qdot},
                          {"usable", c.local.usable()}}},
                        {"group_reference",
                         {{"horizon", c.group.horizon},
                          {"last_qdot", c.group.last_qdot},
                          {"damped", c.group.damped},
                          {"usable", c.group.usable()}}}};
    s["rows"] = nlohmann::json::array();
    for (const Row& r : c.rows) {
      s["rows"].push_back({{"label", r.label},
                           {"key", r.key},
                           {"kind", r.kind == Kind::kLocal ? "local" : "group"},
                           {"coop", r.coop},
                           {"evaluations", r.coop ? r.steps : r.run.hit_evaluations},
                           {"total_evaluations", r.run.evaluations},
                           {"reached", r.coop ? r.at_stop < kPeerTolerance : r.run.reached()},
                           {"closest", r.coop ? r.at_stop : r.run.closest},
                           {"limit_excess", r.run.limit_excess},
                           {"at_stop", r.at_stop},
                           {"own_distance", r.own_distance},
                           {"status", r.run.status}});
    }
    j[c.scenario.name] = s;
  }
  return j;
}

}  // namespace coop::bench
