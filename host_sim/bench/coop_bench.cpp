// coop-bench: coop's LocalOptim and GroupOptim against the peers a user would
// pick instead, side by side in one run (issue 7, issue 3 "Benchmark"):
//   coop (fixed size, double and float, default 500 steps and the coarse preset),
//   the same algorithms with KDL + dynamic-size Eigen (must match to 1e-9),
//   and, at equal accuracy (1e-6 rad from coop's converged Euler run), NLopt,
//   Ceres and Ipopt on the position-level problems (peer_comparison.hpp).
// Before timing, every peer's result is checked; a mismatch exits with 1.
//
// Own options (coop::cli; --benchmark_* go to Google Benchmark):
//   --report=FILE       write the accuracy figures and latency statistics as JSON
//   --calls=N           per-call latency (median, max) over N calls per scenario (default 200)
//   --worst-case=N      N planner calls on random valid inputs (default 2000; >= 100000 documented)
//   --realtime          mlockall + SCHED_FIFO for the latency runs, when permitted
//   --random=N          random scenarios of the peer comparison (default 20)
#include <benchmark/benchmark.h>
#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "bench_params.hpp"
#include "coop/cli/cli.hpp"
#include "kdl_planner.hpp"
#include "peer_comparison.hpp"
#include "potential.hpp"
#include "scenarios.hpp"

namespace coop::bench {
namespace {

constexpr double kMatchTolerance = 1e-9;     // KDL peer vs coop [rad]
constexpr double kOptimumTolerance = 1e-4;   // "same optimum" [rad]
constexpr double kFixedPointHorizon = 50.0;  // [s] the fully converged fixed point

double maxAbs(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

template <typename Scalar>
JointVector<Scalar> runLocal(const Scenario<Scalar>& s, const Params<Scalar>& params,
                             PlannerWorkspace<Scalar>& ws, Status& status) {
  LocalResult<Scalar> out;
  status = localOptim(s.robot, params, ws, s.q_now, s.w_T_goal, s.obstacles, out);
  return out.q_d0;
}

template <typename Scalar>
JointVector<Scalar> runGroup(const Scenario<Scalar>& s, const Params<Scalar>& params,
                             PlannerWorkspace<Scalar>& ws, Status& status) {
  GroupResult<Scalar> out;
  status = groupOptim(s.robot, params, ws, s.q_now, s.w_T_goal, s.obstacles, out);
  return out.q_d;
}

/// Everything checked and measured before the timing runs, per scenario.
struct Accuracy {
  std::string scenario;
  double kdl_local = 0, kdl_group = 0;                // |q_kdl - q_coop|_inf [rad]
  double kdl_smooth_local = 0, kdl_smooth_group = 0;  // the same on the smooth law
  double coarse_local = 0, coarse_group = 0;          // |q_coarse - q_default|_inf [rad]
  double float_local = 0, float_group = 0;            // |q_float - q_double|_inf [rad]
  double coop5_to_fixed = 0;          // coop 5 s (smooth law) to the fixed point [rad]
  double fast_to_fixed = 0;           // coop's fast solver to the fixed point [rad]
  double coop_horizon_needed = 0;     // [s] for 1e-4
  double grad_fd_error = 0;           // max |grad_fd P + b| over test points
  double b_at_fixed_point = 0;        // |b(q*)|_inf
  double grad_fd_at_fixed_point = 0;  // |grad_fd P(q*)|_inf
  JointVector<double> fixed_point;
};

bool checkScenario(const Scenario<double>& s, Accuracy& acc) {
  bool ok = true;
  acc.scenario = s.name;
  PlannerWorkspace<double> ws;
  Status st = Status::kOk;
  const Params<double> params = paperParams<double>();
  const JointVector<double> q_local = runLocal(s, params, ws, st);
  ok = ok && st == Status::kOk;
  const JointVector<double> q_group = runGroup(s, params, ws, st);
  ok = ok && st == Status::kOk;

  KdlPlanner kdl(s.robot, params);
  acc.kdl_local = maxAbs(kdl.localOptim(s.q_now, s.w_T_goal, s.obstacles), q_local);
  acc.kdl_group = maxAbs(kdl.groupOptim(s.q_now, s.w_T_goal, s.obstacles), q_group);
  ok = ok && acc.kdl_local < kMatchTolerance && acc.kdl_group < kMatchTolerance;
  // The same on the smooth law, where the position-level optimum is well defined.
  const Params<double> smooth = smoothParams(5.0);
  KdlPlanner kdl_smooth(s.robot, smooth);
  acc.kdl_smooth_local =
      maxAbs(kdl_smooth.localOptim(s.q_now, s.w_T_goal, s.obstacles), runLocal(s, smooth, ws, st));
  ok = ok && st == Status::kOk;
  acc.kdl_smooth_group =
      maxAbs(kdl_smooth.groupOptim(s.q_now, s.w_T_goal, s.obstacles), runGroup(s, smooth, ws, st));
  ok = ok && st == Status::kOk;
  ok = ok && acc.kdl_smooth_local < kMatchTolerance && acc.kdl_smooth_group < kMatchTolerance;

  const Params<double> coarse = coarseStepParams<double>();
  acc.coarse_local = maxAbs(runLocal(s, coarse, ws, st), q_local);
  acc.coarse_group = maxAbs(runGroup(s, coarse, ws, st), q_group);

  const Scenario<float> sf = castScenario<float>(s);
  PlannerWorkspace<float> wsf;
  const Params<float> pf = paperParams<float>();
  acc.float_local = maxAbs(runLocal(sf, pf, wsf, st).cast<double>(), q_local);
  acc.float_group = maxAbs(runGroup(sf, pf, wsf, st).cast<double>(), q_group);

  // The fixed point of Algorithm 1 under the smooth law, and the potential's check.
  const JointVector<double> q_star = runLocal(s, smoothParams(kFixedPointHorizon), ws, st);
  acc.fixed_point = q_star;
  const PotentialProblem problem =
      makePotentialProblem(s.robot, smoothParams(5.0), s.w_T_goal, s.obstacles);
  JointVector<double> grad;
  potential(problem, q_star, &grad);
  acc.b_at_fixed_point = grad.cwiseAbs().maxCoeff();
  acc.grad_fd_at_fixed_point = potentialGradientFd(problem, q_star).cwiseAbs().maxCoeff();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (int n = 0; n < 20; ++n) {
    JointVector<double> q = s.q_now;
    for (int i = 0; i < PandaModel::kDof; ++i) q(i) += jitter(rng);
    q = q.cwiseMax(Eigen::Map<const JointVector<double>>(PandaModel::kQMin.data()))
            .cwiseMin(Eigen::Map<const JointVector<double>>(PandaModel::kQMax.data()));
    potential(problem, q, &grad);
    const double scale = std::max(1.0, grad.cwiseAbs().maxCoeff());
    acc.grad_fd_error = std::max(
        acc.grad_fd_error, (potentialGradientFd(problem, q) - grad).cwiseAbs().maxCoeff() / scale);
  }
  ok = ok && acc.grad_fd_error < 1e-6 && acc.grad_fd_at_fixed_point < 1e-6;

  acc.coop5_to_fixed = maxAbs(runLocal(s, smoothParams(5.0), ws, st), q_star);
  acc.fast_to_fixed = maxAbs(runLocal(s, fastParams(), ws, st), q_star);
  ok = ok && st == Status::kOk && acc.fast_to_fixed < kOptimumTolerance;
  for (double horizon = 5.0; horizon <= kFixedPointHorizon; horizon += 1.0) {
    if (maxAbs(runLocal(s, smoothParams(horizon), ws, st), q_star) < kOptimumTolerance) {
      acc.coop_horizon_needed = horizon;
      break;
    }
  }
  return ok;
}

void printAccuracy(const Accuracy& a) {
  std::printf("scenario %s\n", a.scenario.c_str());
  std::printf("  KDL peer vs coop: local %.2e rad, group %.2e rad (limit %.0e)\n", a.kdl_local,
              a.kdl_group, kMatchTolerance);
  std::printf("  KDL peer vs coop, smooth law: local %.2e rad, group %.2e rad\n",
              a.kdl_smooth_local, a.kdl_smooth_group);
  std::printf("  coarse preset vs default: local %.2e rad, group %.2e rad\n", a.coarse_local,
              a.coarse_group);
  std::printf("  float vs double: local %.2e rad, group %.2e rad\n", a.float_local, a.float_group);
  std::printf("  potential: |grad_fd P + b| rel %.2e, |b(q*)| %.2e, |grad_fd P(q*)| %.2e\n",
              a.grad_fd_error, a.b_at_fixed_point, a.grad_fd_at_fixed_point);
  std::printf(
      "  coop 5 s (smooth law) to the 50 s fixed point: %.2e rad; within 1e-4 after %.0f s\n",
      a.coop5_to_fixed, a.coop_horizon_needed);
  std::printf("  coop fast solver to the fixed point: %.2e rad\n", a.fast_to_fixed);
}

// ---- Timing runs (Google Benchmark) ----

template <typename Scalar, bool kGroup>
void registerCoop(const std::string& name, const Scenario<double>& s0, const Params<Scalar>& p) {
  const Scenario<Scalar> s = castScenario<Scalar>(s0);
  benchmark::RegisterBenchmark(name.c_str(), [s, p](benchmark::State& state) {
    PlannerWorkspace<Scalar> ws;
    Status st = Status::kOk;
    for (auto _ : state) {
      JointVector<Scalar> q = kGroup ? runGroup(s, p, ws, st) : runLocal(s, p, ws, st);
      benchmark::DoNotOptimize(q);
    }
    if (st != Status::kOk) state.SkipWithError("planner failed");
  });
}

void registerAll(const std::vector<Scenario<double>>& scenarios,
                 const std::vector<Accuracy>& accuracy) {
  for (std::size_t k = 0; k < scenarios.size(); ++k) {
    const Scenario<double>& s = scenarios[k];
    const std::string tail = "/" + s.name;
    registerCoop<double, false>("coop_local/double" + tail, s, paperParams<double>());
    registerCoop<float, false>("coop_local/float" + tail, s, paperParams<float>());
    registerCoop<double, false>("coop_local/coarse" + tail, s, coarseStepParams<double>());
    registerCoop<double, true>("coop_group/double" + tail, s, paperParams<double>());
    registerCoop<float, true>("coop_group/float" + tail, s, paperParams<float>());
    registerCoop<double, true>("coop_group/coarse" + tail, s, coarseStepParams<double>());
    registerCoop<double, false>("coop_local/smooth" + tail, s, smoothParams(5.0));
    registerCoop<double, true>("coop_group/smooth" + tail, s, smoothParams(5.0));
    registerCoop<double, false>("coop_local/fast" + tail, s, fastParams());
    registerCoop<double, true>("coop_group/fast" + tail, s, fastParams());
    for (const bool smooth : {false, true}) {
      const Params<double> p = smooth ? smoothParams(5.0) : paperParams<double>();
      const std::string law = smooth ? "/smooth" : "/double";
      benchmark::RegisterBenchmark(
          ("kdl_local" + law + tail).c_str(), [s, p](benchmark::State& st) {
            KdlPlanner kdl(s.robot, p);
            for (auto _ : st) {
              benchmark::DoNotOptimize(kdl.localOptim(s.q_now, s.w_T_goal, s.obstacles));
            }
          });
      benchmark::RegisterBenchmark(
          ("kdl_group" + law + tail).c_str(), [s, p](benchmark::State& st) {
            KdlPlanner kdl(s.robot, p);
            for (auto _ : st) {
              benchmark::DoNotOptimize(kdl.groupOptim(s.q_now, s.w_T_goal, s.obstacles));
            }
          });
    }
    // The position-level comparison: coop (smooth law) with its 5 s horizon and
    // with the horizon that reaches the fixed point within 1e-4, against NLopt.
    const Accuracy& a = accuracy[k];
    registerCoop<double, false>("optimum_coop5s/double" + tail, s, smoothParams(5.0));
    if (a.coop_horizon_needed > 0) {
      registerCoop<double, false>("optimum_coop_1e-4/double" + tail, s,
                                  smoothParams(a.coop_horizon_needed));
    }
  }
}

// ---- Latency statistics (median, p99.9, max per call) ----

struct Latency {
  std::string name;
  std::size_t calls = 0;
  double median_us = 0, p999_us = 0, max_us = 0;
};

template <typename F>
Latency measure(const std::string& name, std::size_t calls, F&& call) {
  std::vector<double> t(calls);
  for (std::size_t i = 0; i < calls; ++i) {
    const auto a = std::chrono::steady_clock::now();
    call(i);
    const auto b = std::chrono::steady_clock::now();
    t[i] = std::chrono::duration<double, std::micro>(b - a).count();
  }
  std::vector<double> sorted = t;
  std::sort(sorted.begin(), sorted.end());
  Latency l{name, calls};
  l.median_us = sorted[calls / 2];
  l.p999_us = sorted[std::min(calls - 1, static_cast<std::size_t>(0.999 * double(calls)))];
  l.max_us = sorted.back();
  return l;
}

std::vector<Latency> latencyRuns(const std::vector<Scenario<double>>& scenarios, std::size_t calls,
                                 std::size_t worst_calls) {
  std::vector<Latency> out;
  PlannerWorkspace<double> ws;
  const Params<double> params = paperParams<double>();
  Status st = Status::kOk;
  for (const Scenario<double>& s : scenarios) {
    out.push_back(measure("coop_local/double/" + s.name, calls, [&](std::size_t) {
      benchmark::DoNotOptimize(runLocal(s, params, ws, st));
    }));
    out.push_back(measure("coop_group/double/" + s.name, calls, [&](std::size_t) {
      benchmark::DoNotOptimize(runGroup(s, params, ws, st));
    }));
  }
  if (worst_calls > 0) {
    // Inputs generated beforehand (one RNG stream), the calls alternate local/group.
    const std::vector<Scenario<double>> inputs =
        randomInputs(std::min<std::size_t>(worst_calls, 4096), 7);
    std::size_t failures = 0;
    out.push_back(measure("random_inputs/local", worst_calls / 2, [&](std::size_t i) {
      const Scenario<double>& s = inputs[i % inputs.size()];
      benchmark::DoNotOptimize(runLocal(s, params, ws, st));
      failures += st != Status::kOk;
    }));
    out.push_back(measure("random_inputs/group", worst_calls - worst_calls / 2, [&](std::size_t i) {
      const Scenario<double>& s = inputs[i % inputs.size()];
      benchmark::DoNotOptimize(runGroup(s, params, ws, st));
      failures += st != Status::kOk;
    }));
    if (failures > 0) std::printf("random inputs: %zu calls returned an error\n", failures);
  }
  return out;
}

bool startsWith(const char* arg, const char* prefix) {
  return std::strncmp(arg, prefix, std::strlen(prefix)) == 0;
}

}  // namespace
}  // namespace coop::bench

int main(int argc, char** argv) {
  using namespace coop::bench;
  std::string report;
  long calls_arg = 200;
  long worst_arg = 2000;
  long random_arg = 20;
  bool realtime = false;
  // Google Benchmark's own options (--benchmark_*) go to it; the rest are ours.
  std::vector<char*> rest{argv[0]};
  std::vector<const char*> ours{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (startsWith(argv[i], "--benchmark_"))
      rest.push_back(argv[i]);
    else
      ours.push_back(argv[i]);
  }
  coop::cli::App app("coop-bench",
                     "coop's planner against KDL + dynamic Eigen and NLopt, side by side\n"
                     "(host_sim/bench/RESULTS.md). Checks every peer's result first (exit 1 on\n"
                     "a mismatch).");
  app.option("--report", report, "write the accuracy figures and latency statistics as JSON")
      .file();
  app.option("--calls", calls_arg,
             "per-call latency (median, max) over N calls per scenario (default 200)")
      .range(1, 1e9);
  app.option("--worst-case", worst_arg,
             "N planner calls on random valid inputs (default 2000; >= 100000 documented)")
      .range(0, 1e9);
  app.option("--random", random_arg, "random scenarios of the peer comparison (default 20)")
      .range(0, 1e6);
  app.flag("--realtime", realtime, "mlockall + SCHED_FIFO for the latency runs, when permitted");
  app.footer(
      "Google Benchmark's own options (--benchmark_filter=..., --benchmark_min_time=...)\n"
      "are passed to it.");
  if (const auto rc = app.parse(static_cast<int>(ours.size()), ours.data())) return *rc;
  const auto calls = static_cast<std::size_t>(calls_arg);
  const auto worst_calls = static_cast<std::size_t>(worst_arg);
  int bench_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&bench_argc, rest.data());
  if (benchmark::ReportUnrecognizedArguments(bench_argc, rest.data())) return 2;

  const std::vector<Scenario<double>> scenarios = paperScenarios();
  std::vector<Accuracy> accuracy;
  bool ok = true;
  for (const Scenario<double>& s : scenarios) {
    Accuracy a;
    ok = checkScenario(s, a) && ok;
    printAccuracy(a);
    accuracy.push_back(a);
  }
  // The equal-accuracy comparison (issue 18); its random scenarios come from
  // their own stream, not the latency runs'.
  std::vector<ScenarioComparison> peers;
  ok = comparePeers(scenarios, randomInputs(static_cast<std::size_t>(random_arg), 23), peers) && ok;
  printPeerComparison(peers);
  if (!ok) {
    std::fprintf(stderr, "coop-bench: a peer's result does not match coop's (see above)\n");
    return 1;
  }

  bool rt_granted = false;
  if (realtime) {
    sched_param sp{};
    sp.sched_priority = 10;
    rt_granted =
        mlockall(MCL_CURRENT | MCL_FUTURE) == 0 && sched_setscheduler(0, SCHED_FIFO, &sp) == 0;
    std::printf("realtime (mlockall + SCHED_FIFO): %s\n", rt_granted ? "granted" : "not permitted");
  }
  const std::vector<Latency> latency = latencyRuns(scenarios, calls, worst_calls);
  if (realtime && rt_granted) {
    sched_param sp{};
    sched_setscheduler(0, SCHED_OTHER, &sp);
  }
  for (const Latency& l : latency) {
    std::printf("latency %-36s %7zu calls: median %8.1f us, p99.9 %8.1f us, max %8.1f us\n",
                l.name.c_str(), l.calls, l.median_us, l.p999_us, l.max_us);
  }

  if (!report.empty()) {
    nlohmann::json j;
    for (const Accuracy& a : accuracy) {
      nlohmann::json s = {{"kdl_local", a.kdl_local},
                          {"kdl_group", a.kdl_group},
                          {"kdl_smooth_local", a.kdl_smooth_local},
                          {"kdl_smooth_group", a.kdl_smooth_group},
                          {"fast_to_fixed", a.fast_to_fixed},
                          {"coarse_local", a.coarse_local},
                          {"coarse_group", a.coarse_group},
                          {"float_local", a.float_local},
                          {"float_group", a.float_group},
                          {"coop5_to_fixed", a.coop5_to_fixed},
                          {"coop_horizon_needed", a.coop_horizon_needed},
                          {"grad_fd_error", a.grad_fd_error},
                          {"b_at_fixed_point", a.b_at_fixed_point},
                          {"grad_fd_at_fixed_point", a.grad_fd_at_fixed_point}};
      j["accuracy"][a.scenario] = s;
    }
    for (const Latency& l : latency) {
      j["latency"][l.name] = {{"calls", l.calls},
                              {"median_us", l.median_us},
                              {"p999_us", l.p999_us},
                              {"max_us", l.max_us}};
    }
    j["peers"] = peerReport(peers);
    j["realtime"] = rt_granted;
    std::ofstream(report) << j.dump(2) << "\n";
  }

  registerAll(scenarios, accuracy);
  registerPeerBenchmarks(peers);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
