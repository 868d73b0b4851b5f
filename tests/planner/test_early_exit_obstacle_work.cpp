// A call that may stop early (early_exit_qdot > 0) skips the obstacle work
// that adds exact zeros: the empty slots, and the POIs no obstacle reaches
// (PlannerWorkspace::fixed_work). These tests hold it to "the same numbers":
// every obstacle term bit for bit against the fixed-work evaluation, with
// obstacles in reach, in the band, out of reach and none at all; and the
// early exit's LocalOptim follows the fixed-work path's iterates bit for
// bit up to its last step.
#include <gtest/gtest.h>

#include <random>

#include "coop/planner.hpp"
#include "coop/planner/potential_hessian.hpp"
#include "support/paper_scenario.hpp"
#include "support/random_joints.hpp"

namespace coop {
namespace {

using MatJ = JointMatrix<double>;

Params<double> fastParams(bool early_exit) {
  Params<double> p;  // the default: the smooth law, the fast solver
  p.early_exit_qdot = early_exit ? 1e-7 : 0.0;
  return p;
}

/// `count` obstacles around the arm at q: the first near a POI (inside the
/// band or the core), the others far or near at random, points and lines.
ObstacleSet<double> obstaclesAround(const test::PaperScenario<>& s, int robot,
                                    const JointVector<double>& q, int count, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> near(0.05, 0.3);
  std::uniform_int_distribution<int> poi(0, kPoiCount - 1);
  ObstacleSet<double> set;
  for (int k = 0; k < count; ++k) {
    Vec3<double> n(normal(rng), normal(rng), normal(rng));
    n.normalize();
    const double r = k == 0 || rng() % 2 == 0 ? near(rng) : 1.5;
    const Vec3<double> at = s.poiWorld(robot, q, kAllPois[std::size_t(poi(rng))]) + r * n;
    const Obstacle<double> o = rng() % 2 == 0 ? Obstacle<double>::point(at)
                                              : Obstacle<double>::line(at, n.unitOrthogonal());
    EXPECT_EQ(set.push(o), Status::kOk);
  }
  return set;
}

/// Every obstacle-touching term at q, with parameters p (gain-weighted).
struct Terms {
  double P_local = 0, P_group = 0;
  MatJ A_local, A_group, H_local, H_group;
  JointVector<double> b_local, b_group;
  int switches = 0;
};

Terms termsAt(const RobotSetup<double>& robot, const Params<double>& p,
              const ObstacleSet<double>& obstacles, const JointVector<double>& q,
              const Transform<double>& b_T_goal) {
  PlannerWorkspace<double> ws;
  detail::prepare(p, robot, obstacles, ws);
  Terms t;
  t.P_local = detail::potential(robot, p, ws, q, b_T_goal, 0, true);
  t.P_group = detail::potential(robot, p, ws, q, b_T_goal, kGroupFirstPoi, false);
  (void)detail::localSystem(robot, p, ws, q, b_T_goal, t.switches);
  t.A_local = ws.A.triangularView<Eigen::Lower>();
  t.b_local = ws.b;
  detail::localHessian(p, ws, q, t.H_local);
  (void)detail::groupSystem(robot, p, p, ws, q, b_T_goal, t.switches);
  t.A_group = ws.A.triangularView<Eigen::Lower>();
  t.b_group = ws.b;
  detail::groupHessian(p, ws, q, t.H_group);
  return t;
}

TEST(EarlyExitObstacleWork, EveryObstacleTermIsBitIdenticalToTheFixedWork) {
  test::PaperScenario<> s;
  const Params<double> fixed = detail::gainWeightedParams(fastParams(false));
  const Params<double> early = detail::gainWeightedParams(fastParams(true));
  std::mt19937 rng(41);
  int skipped_pois = 0;
  for (int n = 0; n < 60; ++n) {
    const int r = n % 2;
    const RobotSetup<double>& robot = s.robots[std::size_t(r)];
    const JointVector<double> q = test::randomJoints(rng, 0.05);
    const int count = n % (int(kMaxObstacles) + 1);  // 0 .. 8 obstacles
    const ObstacleSet<double> obstacles = obstaclesAround(s, r, q, count, rng);
    const Transform<double> b_T_goal = robot.w_T_b.inverse() * s.w_T_obj;

    PlannerWorkspace<double> ws;
    detail::prepare(early, robot, obstacles, ws);
    ASSERT_FALSE(ws.fixed_work);
    ASSERT_EQ(ws.visited_slots, count);
    detail::prepare(fixed, robot, obstacles, ws);
    ASSERT_TRUE(ws.fixed_work);
    ASSERT_EQ(ws.visited_slots, PlannerWorkspace<double>::kSlots);
    // How many POIs are out of every obstacle's reach (the skipped ones).
    (void)detail::potential(robot, fixed, ws, q, b_T_goal, 0, true);
    for (int j = 0; j < kPoiCount; ++j) {
      bool reached = false;
      for (std::size_t k = 0; k < obstacles.size; ++k) {
        const Obstacle<double> o = obstacles.items[k].transformed(robot.w_T_b.inverse());
        const Vec3<double> x = detail::poiAt(ws, j);
        reached = reached || (x - o.closestPoint(x)).norm() < fixed.r_obs;
      }
      skipped_pois += reached ? 0 : 1;
    }

    const Terms a = termsAt(robot, fixed, obstacles, q, b_T_goal);
    const Terms b = termsAt(robot, early, obstacles, q, b_T_goal);
    EXPECT_EQ(a.P_local, b.P_local) << "case " << n;
    EXPECT_EQ(a.P_group, b.P_group) << "case " << n;
    EXPECT_EQ(a.switches, b.switches) << "case " << n;
    // == on every entry (0.0 == -0.0: a skipped product of zeros may carry
    // either sign, which no later operation sees).
    EXPECT_TRUE((a.A_local.array() == b.A_local.array()).all()) << "case " << n;
    EXPECT_TRUE((a.b_local.array() == b.b_local.array()).all()) << "case " << n;
    EXPECT_TRUE((a.H_local.array() == b.H_local.array()).all()) << "case " << n;
    EXPECT_TRUE((a.A_group.array() == b.A_group.array()).all()) << "case " << n;
    EXPECT_TRUE((a.b_group.array() == b.b_group.array()).all()) << "case " << n;
    EXPECT_TRUE((a.H_group.array() == b.H_group.array()).all()) << "case " << n;
  }
  // The cases exercise the skip: many POIs out of reach, and some in reach.
  EXPECT_GT(skipped_pois, 40);
  EXPECT_LT(skipped_pois, 4 * 60 - 40);
}

TEST(EarlyExitObstacleWork, LocalOptimFollowsTheFixedWorkPath) {
  test::PaperScenario<> s;
  std::mt19937 rng(43);
  int chord_exits = 0;
  for (int n = 0; n < 12; ++n) {
    const int r = n % 2;
    const RobotSetup<double>& robot = s.robots[std::size_t(r)];
    const JointVector<double> q_now = test::randomJoints(rng, 0.3);
    const ObstacleSet<double> obstacles = obstaclesAround(s, r, q_now, n % 4, rng);
    PlannerWorkspace<double> ws;
    LocalResult<double> early;
    const Params<double> early_params = fastParams(true);
    ASSERT_EQ(localOptim(robot, early_params, ws, q_now, s.w_T_obj, obstacles, early), Status::kOk);
    // Capped at k iterations, the early exit is the fixed-work path's k-th
    // iterate bit for bit, up to the cap at which it returns its own end.
    // That end is the path's iterate bit for bit, or (the chord exit: its
    // last step solved with the previous iteration's H) within
    // early_exit_qdot [rad] of it.
    int ends_at = 0;
    for (int k = 1; k <= kMaxFastIterations && ends_at == 0; ++k) {
      Params<double> p = fastParams(false);
      p.fast_iterations = k;
      LocalResult<double> fixed;
      ASSERT_EQ(localOptim(robot, p, ws, q_now, s.w_T_obj, obstacles, fixed), Status::kOk);
      Params<double> e = early_params;
      e.fast_iterations = k;
      LocalResult<double> capped;
      ASSERT_EQ(localOptim(robot, e, ws, q_now, s.w_T_obj, obstacles, capped), Status::kOk);
      if ((capped.q_d0.array() == early.q_d0.array()).all()) {
        ends_at = k;
        const bool same = (fixed.q_d0.array() == early.q_d0.array()).all();
        chord_exits += same ? 0 : 1;
        EXPECT_LT((fixed.q_d0 - early.q_d0).cwiseAbs().maxCoeff(), early_params.early_exit_qdot)
            << "case " << n << ", iteration " << k;
      } else {
        EXPECT_TRUE((capped.q_d0.array() == fixed.q_d0.array()).all())
            << "case " << n << ": the early exit left the fixed-work path at iteration " << k;
      }
    }
    EXPECT_GT(ends_at, 0) << "case " << n << ": the early exit ran past the cap";
  }
  // The chord exit ends some of the cases.
  EXPECT_GT(chord_exits, 0);
}

}  // namespace
}  // namespace coop
