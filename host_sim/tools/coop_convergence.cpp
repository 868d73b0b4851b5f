// coop-convergence: the figures of firmware/include/coop/planner/CONVERGENCE.md.
// On the paper's set-up (two Pandas facing each other at the ready pose, one
// obstacle near a point of interest) and on random scenarios it measures
//  (a) the paper's law against the smooth law (Euler solver): the last step's
//      |qdot|, the change of the result between a 5 s and a 50 s horizon, and
//      how far the reference moves when the obstacle moves by 1 mm;
//  (b) the fast solver against the Euler loop (smooth law): iterations, time,
//      residual, and the distance of each result to the 50 s-horizon reference;
//  (i) on the random scenarios, how many fast results (default and early exit)
//      land within 1e-8 rad of where a 200 s Euler run settles, and for each
//      one that does not, how slowly the Euler flow moves on its way there
//      (a flow that nearly stops has passed close to a saddle, where the side
//      it leaves by is decided by small differences).
// Usage: coop-convergence [--random N] [--seed S] [--verbose 1]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "bench_params.hpp"
#include "coop/cli/cli.hpp"
#include "coop/planner.hpp"
#include "random_team_scenarios.hpp"

namespace {

using namespace coop;
using Clock = std::chrono::steady_clock;
bool verbose = false;

struct Scenario : tools::TeamScenario {
  const char* name = "";
};

struct Pipeline {
  LocalResult<double> local[2];
  GroupResult<double> group[2];
  Transform<double> agreed;
};

// LocalOptim per robot, the agreement (or `fixed_agreement` when given, so that
// GroupOptim results are compared under the same agreement), GroupOptim per robot.
Pipeline run(const Scenario& s, const Params<double>& p, const Vec3<double>& obstacle,
             const Transform<double>* fixed_agreement = nullptr) {
  Pipeline out;
  PlannerWorkspace<double> ws;
  ObstacleSet<double> obstacles;
  (void)obstacles.push(Obstacle<double>::point(obstacle));
  PoseSet<double, kMaxRobots> proposals;
  for (int r = 0; r < 2; ++r) {
    if (localOptim(s.robots[std::size_t(r)], p, ws, s.q0[r], s.goal, obstacles, out.local[r]) !=
        Status::kOk) {
      std::fprintf(stderr, "localOptim failed on %s\n", s.name);
      std::exit(1);
    }
    (void)proposals.push(out.local[r].w_T_obj_d0);
  }
  Transform<double> agreed;
  if (agreeOnObjectPose(proposals, agreed) != Status::kOk) std::exit(1);
  if (fixed_agreement != nullptr) agreed = *fixed_agreement;
  out.agreed = agreed;
  for (int r = 0; r < 2; ++r) {
    if (groupOptim(s.robots[std::size_t(r)], p, ws, s.q0[r], agreed, obstacles, out.group[r]) !=
        Status::kOk) {
      std::fprintf(stderr, "groupOptim failed on %s\n", s.name);
      std::exit(1);
    }
  }
  return out;
}

double maxAbs(const JointVector<double>& a, const JointVector<double>& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

std::vector<Scenario> paperScenarios() {
  std::vector<Scenario> out;
  const struct {
    const char* name;
    int robot;
    Poi poi;
    Vec3<double> offset;
  } cases[] = {
      {"elbow r1 +(0.10,0,0.15)", 0, Poi::kElbow, {0.10, 0.0, 0.15}},
      {"elbow r1 +(0,0.2,0.1)", 0, Poi::kElbow, {0.0, 0.2, 0.1}},
      {"wrist r1 +(0.05,0,0.10)", 0, Poi::kWrist, {0.05, 0.0, 0.10}},
      {"wrist r2 +(0,-0.25,0)", 1, Poi::kWrist, {0.0, -0.25, 0.0}},
      {"gripper r1 +(0,0.2,0.1)", 0, Poi::kGripper, {0.0, 0.2, 0.1}},
      {"gripper r2 +(0,0,0.25)", 1, Poi::kGripper, {0.0, 0.0, 0.25}},
  };
  for (const auto& c : cases) {
    Scenario s;
    s.name = c.name;
    paperTeam<double>(2, s.robots, s.goal);
    s.q0[0] = s.q0[1] = Params<double>::readyPose();
    s.obstacle = tools::startPoi(s, c.robot, c.poi) + c.offset;
    out.push_back(s);
  }
  return out;
}

std::vector<Scenario> randomScenarios(int count, unsigned seed) {
  std::vector<Scenario> out;
  for (const tools::TeamScenario& t : tools::randomTeamScenarios(count, seed)) {
    Scenario s;
    static_cast<tools::TeamScenario&>(s) = t;
    s.name = "random";
    out.push_back(s);
  }
  return out;
}

struct Stats {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  double median() {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  }
  double max() const { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }
};

void lawTable(const char* title, const std::vector<Scenario>& scenarios) {
  std::printf("\n## (a) %s: paper law vs smooth law (Euler, dt = 0.01 s)\n", title);
  std::printf("%-9s | %-26s | %-26s | %-22s | %-20s\n", "law", "last |qdot| local med/max",
              "last |qdot| group med/max", "5 s vs 50 s med/max", "1 mm move med/max");
  for (const ObstacleLaw law : {ObstacleLaw::kPaper, ObstacleLaw::kSmooth}) {
    Params<double> p5 = paperParams<double>();  // Euler; the law set below
    p5.obstacle_law = law;
    Params<double> p50 = p5;
    p50.T_itr = 50.0;
    Stats lq, gq, horizon, move;
    int switches = 0;
    for (const Scenario& s : scenarios) {
      const Pipeline a = run(s, p5, s.obstacle);
      const Pipeline b = run(s, p50, s.obstacle);
      const Pipeline c = run(s, p5, s.obstacle + Vec3<double>(0.001, 0.0, 0.0));
      if (verbose) {
        std::printf("  %-24s qdot %.2g %.2g  50s %.2g  1mm %.2g\n", s.name,
                    a.local[0].convergence.last_qdot, a.local[1].convergence.last_qdot,
                    std::max(maxAbs(a.group[0].q_d, b.group[0].q_d),
                             maxAbs(a.group[1].q_d, b.group[1].q_d)),
                    std::max(maxAbs(a.group[0].q_d, c.group[0].q_d),
                             maxAbs(a.group[1].q_d, c.group[1].q_d)));
      }
      for (int r = 0; r < 2; ++r) {
        lq.add(a.local[r].convergence.last_qdot);
        gq.add(a.group[r].convergence.last_qdot);
        horizon.add(maxAbs(a.group[r].q_d, b.group[r].q_d));
        move.add(maxAbs(a.group[r].q_d, c.group[r].q_d));
        switches += a.local[r].convergence.switches + a.group[r].convergence.switches;
      }
    }
    std::printf(
        "%-9s | %11.3g / %-12.3g | %11.3g / %-12.3g | %9.3g / %-10.3g | %8.3g / %-9.3g"
        "  (switches %d)\n",
        law == ObstacleLaw::kPaper ? "paper" : "smooth", lq.median(), lq.max(), gq.median(),
        gq.max(), horizon.median(), horizon.max(), move.median(), move.max(), switches);
  }
}

template <typename Fn>
double microseconds(Fn&& fn, int repeats) {
  std::vector<double> t;
  for (int i = 0; i < repeats; ++i) {
    const auto start = Clock::now();
    fn();
    t.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// Euler steps until |qdot| < 1e-8 (with early exit), as a count of iterations
// "to reach the stationary point"; capped at 50 s of horizon.
void solverTable(const char* title, const std::vector<Scenario>& scenarios) {
  std::printf("\n## (b) %s: fast solver vs Euler loop (smooth law)\n", title);
  Params<double> euler = paperParams<double>();  // Euler; the law set below
  euler.obstacle_law = ObstacleLaw::kSmooth;
  Params<double> euler50 = euler;
  euler50.T_itr = 50.0;
  Params<double> fast = euler;
  fast.solver = Solver::kFast;
  Params<double> euler_exit = euler50;
  euler_exit.early_exit_qdot = 1e-8;
  Stats l_iter_e, g_iter_e, l_iter_f, g_iter_f, l_time_e, g_time_e, l_time_f, g_time_f;
  Stats l_d5, g_d5, l_df, g_df, l_qd_f, g_qd_f, l_qd_e, g_qd_e;
  int unconverged = 0;
  for (const Scenario& s : scenarios) {
    const Pipeline ref = run(s, euler50, s.obstacle);
    const Pipeline e5 = run(s, euler, s.obstacle, &ref.agreed);
    const Pipeline f = run(s, fast, s.obstacle, &ref.agreed);
    const Pipeline ex = run(s, euler_exit, s.obstacle, &ref.agreed);
    if (verbose) {
      std::printf(
          "  %-24s local fast-ref %.2g %.2g (ref qdot %.2g %.2g)  group fast-ref %.2g %.2g "
          "(ref qdot %.2g %.2g, fast qdot %.2g %.2g)\n",
          s.name, maxAbs(f.local[0].q_d0, ref.local[0].q_d0),
          maxAbs(f.local[1].q_d0, ref.local[1].q_d0), ref.local[0].convergence.last_qdot,
          ref.local[1].convergence.last_qdot, maxAbs(f.group[0].q_d, ref.group[0].q_d),
          maxAbs(f.group[1].q_d, ref.group[1].q_d), ref.group[0].convergence.last_qdot,
          ref.group[1].convergence.last_qdot, f.group[0].convergence.last_qdot,
          f.group[1].convergence.last_qdot);
    }
    PlannerWorkspace<double> ws;
    ObstacleSet<double> obstacles;
    (void)obstacles.push(Obstacle<double>::point(s.obstacle));
    const Transform<double> agreed = ref.agreed;
    for (int r = 0; r < 2; ++r) {
      const auto k = std::size_t(r);
      // The 50 s reference is "converged" when its last step is tiny.
      const bool converged =
          ref.local[r].convergence.last_qdot < 1e-6 && ref.group[r].convergence.last_qdot < 1e-6;
      unconverged += converged ? 0 : 1;
      l_iter_e.add(ex.local[r].convergence.steps);
      g_iter_e.add(ex.group[r].convergence.steps);
      l_iter_f.add(f.local[r].convergence.steps);
      g_iter_f.add(f.group[r].convergence.steps);
      l_d5.add(maxAbs(e5.local[r].q_d0, ref.local[r].q_d0));
      g_d5.add(maxAbs(e5.group[r].q_d, ref.group[r].q_d));
      l_df.add(maxAbs(f.local[r].q_d0, ref.local[r].q_d0));
      g_df.add(maxAbs(f.group[r].q_d, ref.group[r].q_d));
      l_qd_f.add(f.local[r].convergence.last_qdot);
      g_qd_f.add(f.group[r].convergence.last_qdot);
      l_qd_e.add(e5.local[r].convergence.last_qdot);
      g_qd_e.add(e5.group[r].convergence.last_qdot);
      LocalResult<double> lo;
      GroupResult<double> go;
      l_time_e.add(microseconds(
          [&] { (void)localOptim(s.robots[k], euler, ws, s.q0[r], s.goal, obstacles, lo); }, 5));
      l_time_f.add(microseconds(
          [&] { (void)localOptim(s.robots[k], fast, ws, s.q0[r], s.goal, obstacles, lo); }, 5));
      g_time_e.add(microseconds(
          [&] { (void)groupOptim(s.robots[k], euler, ws, s.q0[r], agreed, obstacles, go); }, 5));
      g_time_f.add(microseconds(
          [&] { (void)groupOptim(s.robots[k], fast, ws, s.q0[r], agreed, obstacles, go); }, 5));
    }
  }
  std::printf("%-26s | %-17s | %-17s | %-17s | %-17s\n", "median / max", "Euler 5 s local",
              "fast local", "Euler 5 s group", "fast group");
  auto row = [](const char* name, Stats& a, Stats& b, Stats& c, Stats& d) {
    const double am = a.median(), bm = b.median(), cm = c.median(), dm = d.median();
    std::printf("%-26s | %7.3g / %-7.3g | %7.3g / %-7.3g | %7.3g / %-7.3g | %7.3g / %-7.3g\n", name,
                am, a.max(), bm, b.max(), cm, c.max(), dm, d.max());
  };
  row("iterations to |step|<1e-8", l_iter_e, l_iter_f, g_iter_e, g_iter_f);
  row("time per call [us]", l_time_e, l_time_f, g_time_e, g_time_f);
  row("last Euler |qdot| [rad/s]", l_qd_e, l_qd_f, g_qd_e, g_qd_f);
  row("max|q - q(50 s)| [rad]", l_d5, l_df, g_d5, g_df);
  std::printf(
      "(Euler iterations: steps of the 50 s loop with early exit at |qdot| < 1e-8;"
      " fast iterations: Newton steps whose start was not yet stationary, of %d run;"
      " robots whose 50 s reference has not converged: %d)\n",
      fast.fast_iterations, unconverged);
}

// |qdot| of the Euler flow from the same start after T seconds (`euler`'s law).
template <typename Solve>
void printFlowSpeeds(const Params<double>& euler, Solve&& solve) {
  const char* separator = "";
  std::printf("      Euler flow |qdot| at");
  for (const double T : {0.5, 1.0, 2.0, 3.0, 5.0, 10.0}) {
    Params<double> p = euler;
    p.T_itr = T;
    p.early_exit_qdot = 0.0;
    std::printf("%s %g s: %.2g", separator, T, solve(p));
    separator = ",";
  }
  std::printf("\n");
}

// The accuracy the bench's peers are held to [rad]: where the early exit
// (bench::fastEarlyExitParams) must land.
constexpr double kPeerAccuracy = 1e-6;

// Smaller iteration caps (Params::fast_iterations) than the default's, to
// show what the fixed work would need: the fixed worst case grows by one
// iteration's work per unit of cap (CONVERGENCE.md (j)).
constexpr int kSweptCaps[] = {2, 3, 4, 6, 8, 10, 12, 15, 20, 25};
constexpr int kSweptCapCount = int(sizeof(kSweptCaps) / sizeof(kSweptCaps[0]));

// How many of one problem's results land where the Euler run settles.
struct Landing {
  int compared = 0;
  int within = 0;
  int early_within = 0;
  /// The early exit's largest distance from the default's result, over the
  /// results where the default lands [rad].
  double early_largest_gap = 0.0;
  int within_at_cap[kSweptCapCount] = {};  ///< the default with kSweptCaps[i] iterations
};

// One robot's problem (`name`, solved by `solve(params, result)`) with the
// default, the early exit and the 200 s Euler run from the same start, into
// `tally`; the Euler result in `e`. A result that lands elsewhere is printed
// with the flow's speed along the way.
template <typename Result, typename Solve, typename Joints>
void tallyLanding(const char* name, int n, int r, const Params<double>& euler, Solve&& solve,
                  Joints&& joints, Landing& tally, Result& e) {
  Result f, x;
  if (solve(bench::fastParams(), f) != Status::kOk ||
      solve(bench::fastEarlyExitParams(), x) != Status::kOk || solve(euler, e) != Status::kOk) {
    std::fprintf(stderr, "%s failed on random scenario %d\n", name, n);
    std::exit(1);
  }
  if (e.convergence.last_qdot >= tools::kSettled) return;
  ++tally.compared;
  const double d = maxAbs(joints(f), joints(e));
  tally.within += d < tools::kLanded ? 1 : 0;
  tally.early_within += maxAbs(joints(x), joints(e)) < kPeerAccuracy ? 1 : 0;
  for (int i = 0; i < kSweptCapCount; ++i) {
    Params<double> capped = bench::fastParams();
    capped.fast_iterations = kSweptCaps[i];
    Result c;
    const bool landed =
        solve(capped, c) == Status::kOk && maxAbs(joints(c), joints(e)) < tools::kLanded;
    tally.within_at_cap[i] += landed ? 1 : 0;
  }
  if (d < tools::kLanded) {
    tally.early_largest_gap = std::max(tally.early_largest_gap, maxAbs(joints(x), joints(f)));
    return;
  }
  std::printf("  %s, scenario %d robot %d: %.3g rad off (fast: |qdot| %.2g, %d iterations)\n", name,
              n, r + 1, d, f.convergence.last_qdot, f.convergence.steps);
  printFlowSpeeds(euler, [&](const Params<double>& p) {
    Result t;
    (void)solve(p, t);
    return t.convergence.last_qdot;
  });
}

void basinTable(const char* title, const std::vector<Scenario>& scenarios) {
  const Params<double> euler = tools::longEulerParams();
  PlannerWorkspace<double> ws;
  Landing local;
  Landing group;
  std::printf(
      "\n## (i) %s: where the fast solver lands (200 s Euler run, converged to |qdot| < 1e-9)\n",
      title);
  int n = 0;
  for (const Scenario& s : scenarios) {
    const ObstacleSet<double> obstacles = s.obstacleSet();
    PoseSet<double, kMaxRobots> proposals;
    for (int r = 0; r < 2; ++r) {
      const RobotSetup<double>& robot = s.robots[std::size_t(r)];
      LocalResult<double> e;
      tallyLanding(
          "LocalOptim", n, r, euler,
          [&](const Params<double>& p, LocalResult<double>& out) {
            return localOptim(robot, p, ws, s.q0[r], s.goal, obstacles, out);
          },
          [](const LocalResult<double>& res) { return res.q_d0; }, local, e);
      (void)proposals.push(e.w_T_obj_d0);
    }
    Transform<double> agreed;
    if (agreeOnObjectPose(proposals, agreed) != Status::kOk) std::exit(1);
    for (int r = 0; r < 2; ++r) {
      const RobotSetup<double>& robot = s.robots[std::size_t(r)];
      GroupResult<double> e;
      tallyLanding(
          "GroupOptim", n, r, euler,
          [&](const Params<double>& p, GroupResult<double>& out) {
            return groupOptim(robot, p, ws, s.q0[r], agreed, obstacles, out);
          },
          [](const GroupResult<double>& res) { return res.q_d; }, group, e);
    }
    ++n;
  }
  const auto landing_row = [](const char* name, const Landing& tally) {
    std::printf(
        "%s: %d of %d within 1e-8 rad (early exit within 1e-6: %d; at most %.1e rad from the "
        "default's result where that lands)\n",
        name, tally.within, tally.compared, tally.early_within, tally.early_largest_gap);
  };
  landing_row("LocalOptim", local);
  landing_row("GroupOptim", group);
  std::printf("Within 1e-8 rad with a smaller iteration cap (fast_iterations; default %d):\n",
              bench::fastParams().fast_iterations);
  std::printf("%-10s", "cap");
  for (const int cap : kSweptCaps) std::printf(" | %5d", cap);
  std::printf("\n");
  const auto cap_row = [](const char* name, const Landing& tally) {
    std::printf("%-10s", name);
    for (const int count : tally.within_at_cap) std::printf(" | %5d", count);
    std::printf("   (of %d)\n", tally.compared);
  };
  cap_row("LocalOptim", local);
  cap_row("GroupOptim", group);
}

}  // namespace

int main(int argc, char** argv) {
  coop::cli::App app("coop-convergence",
                     "The planner's convergence tables (CONVERGENCE.md): the paper's law\n"
                     "against the smooth law, the fast solver against the Euler loop, on the\n"
                     "paper scenarios and random ones.");
  int random_count = 40;
  long seed = 1;
  int verbose_level = 0;
  app.option("--random", random_count, "number of random scenarios (default 40)").range(0, 100000);
  app.option("--seed", seed, "their seed (default 1)").range(0, 4294967295.0);
  app.option("--verbose", verbose_level, "1: print every robot's figures (default 0)").range(0, 1);
  if (const auto rc = app.parse(argc, argv)) return *rc;
  verbose = verbose_level != 0;
  const std::vector<Scenario> paper = paperScenarios();
  const std::vector<Scenario> random = randomScenarios(random_count, static_cast<unsigned>(seed));
  lawTable("paper scenarios (6 obstacles x 2 robots)", paper);
  lawTable("random scenarios", random);
  solverTable("paper scenarios", paper);
  solverTable("random scenarios", random);
  basinTable("random scenarios", random);
  return 0;
}
