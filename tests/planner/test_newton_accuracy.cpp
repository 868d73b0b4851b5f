// The fast solver lands where the Euler loop from the same start settles, not
// on just any stationary point: on 100 random two-arm scenarios (the paper's
// team, starts within +-0.1 rad of the ready pose, the goal moved by up to
// 5 cm and 0.1 rad, one point obstacle 0.12-0.27 m from a random POI), wherever
// a long Euler run (up to 200 s, early exit at |qdot| < 1e-10) has converged
// (|qdot| < 1e-9), LocalOptim and GroupOptim agree with it to 1e-8 rad. Prints
// the iteration counts the caps are chosen from (CONVERGENCE.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "coop/planner.hpp"
#include "random_team_scenarios.hpp"

namespace coop {
namespace {

using tools::TeamScenario;

// The long Euler run and the two thresholds are the generator's
// (tools::longEulerParams, kSettled, kLanded), shared with coop-convergence.
constexpr double kConverged = tools::kSettled;
constexpr double kAgreement = tools::kLanded;

void printCounts(const char* what, std::vector<int> counts) {
  std::sort(counts.begin(), counts.end());
  if (counts.empty()) return;
  std::printf(
      "%s iterations until stationary: median %d, 99th percentile %d, max %d (%zu robots)\n", what,
      counts[counts.size() / 2], counts[counts.size() * 99 / 100], counts.back(), counts.size());
}

TEST(NewtonAccuracy, LocalAndGroupOptimLandWhereTheLongEulerRunSettles) {
  const std::vector<TeamScenario> scenarios = tools::randomTeamScenarios(100, 1);
  const Params<double> fast;  // the default: the smooth law, the fast solver
  const Params<double> euler = tools::longEulerParams();
  PlannerWorkspace<double> ws;
  int local_compared = 0;
  int local_off = 0;
  int group_compared = 0;
  double local_worst = 0.0;
  double group_worst = 0.0;
  std::vector<int> local_counts;
  std::vector<int> group_counts;
  int n = 0;
  for (const TeamScenario& s : scenarios) {
    const ObstacleSet<double> obstacles = s.obstacleSet();
    PoseSet<double, kMaxRobots> proposals;
    std::array<LocalResult<double>, 2> e;
    for (int r = 0; r < 2; ++r) {
      const auto k = std::size_t(r);
      SCOPED_TRACE("scenario " + std::to_string(n) + " robot " + std::to_string(r + 1));
      LocalResult<double> f;
      ASSERT_EQ(localOptim(s.robots[k], fast, ws, s.q0[r], s.goal, obstacles, f), Status::kOk);
      ASSERT_EQ(localOptim(s.robots[k], euler, ws, s.q0[r], s.goal, obstacles, e[k]), Status::kOk);
      local_counts.push_back(f.convergence.steps);
      if (e[k].convergence.last_qdot < kConverged) {
        const double d = (f.q_d0 - e[k].q_d0).cwiseAbs().maxCoeff();
        if (d >= kAgreement) {
          // Another stationary point (or none reached): reported, and counted.
          std::printf(
              "LocalOptim scenario %d robot %d: %.3g rad from the Euler point "
              "(fast: last |qdot| %.3g, %d iterations)\n",
              n, r + 1, d, f.convergence.last_qdot, f.convergence.steps);
          ++local_off;
        }
        local_worst = std::max(local_worst, d);
        ++local_compared;
      }
      ASSERT_EQ(proposals.push(e[k].w_T_obj_d0), Status::kOk);
    }
    Transform<double> agreed;
    ASSERT_EQ(agreeOnObjectPose(proposals, agreed), Status::kOk);
    for (int r = 0; r < 2; ++r) {
      const auto k = std::size_t(r);
      SCOPED_TRACE("scenario " + std::to_string(n) + " robot " + std::to_string(r + 1));
      GroupResult<double> f;
      GroupResult<double> g;
      ASSERT_EQ(groupOptim(s.robots[k], fast, ws, s.q0[r], agreed, obstacles, f), Status::kOk);
      ASSERT_EQ(groupOptim(s.robots[k], euler, ws, s.q0[r], agreed, obstacles, g), Status::kOk);
      group_counts.push_back(f.convergence.steps);
      if (g.convergence.last_qdot < kConverged) {
        const double d = (f.q_d - g.q_d).cwiseAbs().maxCoeff();
        EXPECT_LT(d, kAgreement) << "fast: last |qdot| " << f.convergence.last_qdot << ", "
                                 << f.convergence.steps << " iterations";
        group_worst = std::max(group_worst, d);
        ++group_compared;
      }
    }
    ++n;
  }
  std::printf("LocalOptim: %d of 200 long Euler runs converged, worst distance %.3g rad\n",
              local_compared, local_worst);
  std::printf("GroupOptim: %d of 200 long Euler runs converged, worst distance %.3g rad\n",
              group_compared, group_worst);
  printCounts("LocalOptim", local_counts);
  printCounts("GroupOptim", group_counts);
  EXPECT_GE(local_compared, 150);
  // Every one (measured: 200 of 200 within 3.6e-10 rad). Until the fast
  // solver took the Gauss-Newton step where H is not positive definite,
  // scenario 18 robot 1 reached a neighbouring stationary point 0.50 rad away.
  EXPECT_EQ(local_off, 0);
  EXPECT_GE(group_compared, 150);
}

}  // namespace
}  // namespace coop
